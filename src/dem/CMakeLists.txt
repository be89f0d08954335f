pdamp_add_module(dem
    SOURCES contact_law.cpp hertz.cpp time_step.cpp binary_collision.cpp
            particles.cpp neighbour_list.cpp container.cpp fill.cpp world.cpp settle.cpp
    PUBLIC_DEPS pdamp::core pdamp::config
    PRIVATE_DEPS fmt::fmt)
