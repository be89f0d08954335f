pdamp_add_test(test_modal
    SOURCES test_sparse_cholesky.cpp test_eigensolver.cpp test_modal_basis.cpp
            test_offline_stage.cpp test_basis_enrichment.cpp test_rigid_attachment.cpp
            test_nonnegative_least_squares.cpp
    DEPS pdamp::modal)

# The plate against thin-plate theory and a mesh-convergence sequence: 10-30 s.
pdamp_add_test(test_modal_physics
    SOURCES test_plate_physics.cpp
    DEPS pdamp::modal
    LABELS slow)

# The enriched basis against the plain one on a coarse bare-plate impact: about a minute.
pdamp_add_test(test_modal_enrichment_convergence
    SOURCES test_enrichment_convergence.cpp
    DEPS pdamp::sim
    LABELS slow)
