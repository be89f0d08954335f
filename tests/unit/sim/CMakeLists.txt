pdamp_add_test(test_sim
    SOURCES test_case_checks.cpp test_case_estimates.cpp test_impact_contacts.cpp
            test_impact_tracker.cpp test_time_share.cpp
            test_time_step_choice.cpp
    DEPS pdamp::sim fmt::fmt)

# The coupled online stage on coarse meshes (seconds each).
pdamp_add_test(test_impact_run
    SOURCES test_impact_run.cpp
    DEPS pdamp::analysis pdamp::io pdamp::sim
    LABELS slow)

# The virtual shaker on small beds (a few seconds).
pdamp_add_test(test_shaker
    SOURCES test_shaker.cpp test_shake_run.cpp
    DEPS pdamp::analysis pdamp::sim)

# The surrogate model on a coarse fig8b: its table built by the shaker and cached, a riding bed
# as an added mass (some tens of seconds: the shaker's table).
pdamp_add_test(test_surrogate_run
    SOURCES test_surrogate_run.cpp
    DEPS pdamp::analysis pdamp::sim pdamp::config
    LABELS slow)
