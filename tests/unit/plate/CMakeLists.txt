pdamp_add_test(test_plate
    SOURCES test_rigid_plate.cpp test_rayleigh.cpp test_modal_plate.cpp test_surrogate_plate.cpp
    DEPS pdamp::plate)

# The full plate's Newmark integrator on a coarse plate: frequencies, energy, preload,
# sub-cycling, Woodbury, convergence and the modal plate as modes are added.
pdamp_add_test(test_full_plate
    SOURCES test_full_plate.cpp
    DEPS pdamp::plate)
