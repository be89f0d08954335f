pdamp_add_test(test_plate
    SOURCES test_rigid_plate.cpp test_modal_plate.cpp
    DEPS pdamp::plate)
