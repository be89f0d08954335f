pdamp_add_test(test_fem
    SOURCES test_element.cpp test_assembly.cpp test_interface_operators.cpp test_static_plate.cpp
            test_rigid_tie.cpp
    DEPS pdamp::fem)
