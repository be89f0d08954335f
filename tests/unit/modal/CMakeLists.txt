pdamp_add_test(test_modal
    SOURCES test_sparse_cholesky.cpp test_eigensolver.cpp test_modal_basis.cpp
            test_offline_stage.cpp
    DEPS pdamp::modal)

# The plate against thin-plate theory and a mesh-convergence sequence: 10-30 s.
pdamp_add_test(test_modal_physics
    SOURCES test_plate_physics.cpp
    DEPS pdamp::modal
    LABELS slow)
