pdamp_add_module(plate
    SOURCES coupling_points.cpp rigid_plate.cpp modal_plate.cpp full_plate.cpp
    PUBLIC_DEPS pdamp::dem pdamp::modal)
