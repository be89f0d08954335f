pdamp_add_test(test_dem
    SOURCES test_hertz.cpp
    DEPS pdamp::dem)
