pdamp_add_test(test_study
    SOURCES test_sweep_config.cpp test_sweep_design.cpp test_sweep_plan.cpp test_sweep_table.cpp
    DEPS pdamp::study)

# Tiny sweeps of the online stage on a coarse plate (seconds each).
pdamp_add_test(test_sweep_run
    SOURCES test_sweep_run.cpp
    DEPS pdamp::study
    LABELS slow)
