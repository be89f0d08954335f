pdamp_add_module(dem
    SOURCES contact_law.cpp hertz.cpp time_step.cpp
    PUBLIC_DEPS pdamp::core
    PRIVATE_DEPS fmt::fmt)
