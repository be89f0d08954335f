pdamp_add_module(analysis
    SOURCES decay_fit.cpp dominant_frequency.cpp envelope.cpp response_metrics.cpp
            run_comparison.cpp run_outputs.cpp signal_metrics.cpp
    PUBLIC_DEPS pdamp::core pdamp::io nlohmann_json::nlohmann_json
    PRIVATE_DEPS fmt::fmt)
