pdamp_add_test(test_sim
    SOURCES test_case_estimates.cpp test_time_step_choice.cpp
    DEPS pdamp::sim fmt::fmt)
