pdamp_add_test(test_modal
    SOURCES test_sparse_cholesky.cpp test_eigensolver.cpp test_modal_basis.cpp
    DEPS pdamp::modal)
