pdamp_add_module(analysis
    SOURCES amplitude_damping.cpp decay_fit.cpp dominant_frequency.cpp ensemble_difference.cpp
            envelope.cpp mean_difference.cpp response_metrics.cpp run_comparison.cpp
            run_outputs.cpp sample_statistics.cpp shake_outputs.cpp signal_metrics.cpp
            student_t.cpp
    PUBLIC_DEPS pdamp::core pdamp::config pdamp::sim pdamp::io nlohmann_json::nlohmann_json
    PRIVATE_DEPS fmt::fmt)
