pdamp_add_test(test_dem
    SOURCES test_hertz.cpp test_contact_law.cpp test_binary_collision.cpp test_time_step.cpp
            test_neighbour_list.cpp test_pair_contacts.cpp test_container.cpp test_world.cpp test_rolling.cpp
    DEPS pdamp::dem)
