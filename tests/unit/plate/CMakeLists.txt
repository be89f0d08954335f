pdamp_add_test(test_plate
    SOURCES test_rigid_plate.cpp test_rayleigh.cpp test_modal_plate.cpp test_surrogate_plate.cpp
    DEPS pdamp::plate)

# The full plate's Newmark integrator on a coarse plate: frequencies, energy, preload,
# sub-cycling, Woodbury, convergence and the modal plate as modes are added.
pdamp_add_test(test_full_plate
    SOURCES test_full_plate.cpp
    DEPS pdamp::plate)

# The impact residual on the small plate: the modal plate's impact patch against the full
# model's under a held force, undamped and damped, and the kernel's static residual.
pdamp_add_test(test_impact_residual
    SOURCES test_impact_residual.cpp
    DEPS pdamp::plate)

# The reduced model on the study's bare plate against Zener's infinite-plate mobility under a
# held force (its own offline stage: slow).
pdamp_add_test(test_impact_limit
    SOURCES test_impact_limit.cpp
    DEPS pdamp::plate
    LABELS slow)
