pdamp_add_module(study
    SOURCES case_run.cpp point_comparison.cpp sweep_case.cpp sweep_config.cpp sweep_plan.cpp
            sweep_design.cpp sweep_pool.cpp sweep_results.cpp sweep_runner.cpp sweep_summary.cpp
            sweep_table.cpp
    PUBLIC_DEPS pdamp::config pdamp::sim pdamp::io pdamp::analysis
    PRIVATE_DEPS tomlplusplus::tomlplusplus fmt::fmt Threads::Threads)
