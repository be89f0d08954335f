pdamp_add_module(analysis
    SOURCES decay_fit.cpp dominant_frequency.cpp envelope.cpp response_metrics.cpp
            signal_metrics.cpp
    PUBLIC_DEPS pdamp::core)
