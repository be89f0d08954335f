pdamp_add_test(test_core
    SOURCES test_units.cpp test_atomic_file.cpp test_file_lock.cpp test_error.cpp
    DEPS pdamp::core)
