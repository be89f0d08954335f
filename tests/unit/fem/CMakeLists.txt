pdamp_add_test(test_fem
    SOURCES test_element.cpp test_assembly.cpp test_interface_operators.cpp
    DEPS pdamp::fem)
