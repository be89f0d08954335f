pdamp_add_test(test_core
    SOURCES test_units.cpp test_atomic_file.cpp
    DEPS pdamp::core)
