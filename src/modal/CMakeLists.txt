pdamp_add_module(modal
    SOURCES sparse_cholesky.cpp shift_invert_operator.cpp eigensolver.cpp modal_basis.cpp
            plate_interface.cpp basis_enrichment.cpp equivalent_mass.cpp
            nonnegative_least_squares.cpp impact_modes.cpp impact_residual.cpp offline_stage.cpp
    PUBLIC_DEPS pdamp::core pdamp::config pdamp::mesh pdamp::fem
    PRIVATE_DEPS CHOLMOD::CHOLMOD PkgConfig::ARPACK ${CMAKE_DL_LIBS})
