pdamp_add_module(modal
    SOURCES sparse_cholesky.cpp shift_invert_operator.cpp eigensolver.cpp modal_basis.cpp
    PUBLIC_DEPS pdamp::core
    PRIVATE_DEPS CHOLMOD::CHOLMOD PkgConfig::ARPACK ${CMAKE_DL_LIBS})
