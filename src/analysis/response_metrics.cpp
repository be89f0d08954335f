#include "pdamp/analysis/response_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "pdamp/analysis/dominant_frequency.hpp"
#include "pdamp/analysis/signal_metrics.hpp"
#include "pdamp/core/error.hpp"

namespace pdamp {

ResponseMetrics analyse_response(std::span<const Real> t, std::span<const Real> w,
                                 const ResponseMetricsOptions& options) {
    if (t.size() != w.size() || t.size() < 8) {
        throw RunError("response metrics: need at least 8 samples of equal length in t and w");
    }
    ResponseMetrics metrics;
    const Real dt = (t.back() - t.front()) / static_cast<Real>(t.size() - 1);
    // The spectrum is taken over the ringing part of the record: up to the last sample where
    // |w| still reaches the window's end fraction of its largest value (a Hann window over a
    // record that has long decayed would weigh the silence).
    Real largest = 0.0;
    for (const Real value : w) {
        largest = std::max(largest, std::abs(value));
    }
    std::size_t ringing = w.size();
    while (ringing > 8 && std::abs(w[ringing - 1]) < options.window_end_fraction * largest) {
        --ringing;
    }
    metrics.dominant_frequency_hz =
        dominant_frequency(w.first(ringing), dt, options.min_frequency_hz);
    metrics.envelope =
        envelope_peaks(t, w, options.peak_separation_periods / metrics.dominant_frequency_hz);
    if (metrics.envelope.size() < 3) {
        throw RunError("response metrics: the record holds fewer than three half cycles");
    }
    for (const Real value : w) {
        metrics.peak_displacement_m = std::max(metrics.peak_displacement_m, std::abs(value));
    }
    const Peak& first = metrics.envelope.front();
    metrics.first_peak_m = first.value;
    metrics.first_peak_time_s = first.time_s;

    metrics.window_begin_s = first.time_s;
    metrics.window_end_s = std::min(t.back(), options.window_end_limit_s);
    for (const Peak& peak : metrics.envelope) {
        if (peak.time_s > metrics.window_end_s) {
            break;
        }
        if (peak.amplitude() < options.window_end_fraction * first.amplitude()) {
            metrics.window_end_s = peak.time_s;
            break;
        }
    }

    const DecayFit fit = fit_decay(metrics.envelope, metrics.window_begin_s, metrics.window_end_s,
                                   metrics.dominant_frequency_hz);
    metrics.equivalent_damping_ratio = fit.equivalent_damping_ratio;
    metrics.log_decrement = fit.log_decrement;
    metrics.settling_time_s = settling_time(t, w, first.amplitude(), options.settling_fraction);
    metrics.rms_displacement_m = rms(t, w, metrics.window_begin_s, metrics.window_end_s);
    metrics.cycles = damping_per_cycle(metrics.envelope);
    return metrics;
}

}  // namespace pdamp
