pdamp_add_module(sim
    SOURCES bed_phase.cpp case_checks.cpp case_estimates.cpp effective_field_cache.cpp
            impact_contacts.cpp impact_run.cpp impact_tracker.cpp settled_bed.cpp shake_run.cpp
            shaker.cpp time_share.cpp time_step_choice.cpp
    PUBLIC_DEPS pdamp::config pdamp::dem pdamp::modal pdamp::plate
    PRIVATE_DEPS fmt::fmt)
