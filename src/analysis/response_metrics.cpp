#include "pdamp/analysis/response_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pdamp/analysis/dominant_frequency.hpp"
#include "pdamp/analysis/signal_metrics.hpp"
#include "pdamp/core/error.hpp"

namespace pdamp {

ResponseMetrics analyse_response(std::span<const Real> t, std::span<const Real> w,
                                 const ResponseMetricsOptions& options) {
    if (t.size() != w.size() || t.size() < 8) {
        throw RunError("response metrics: need at least 8 samples of equal length in t and w");
    }
    // Every metric is of the free decay: the record up to the ball's next impact, if any.
    const auto free_count = static_cast<std::size_t>(
        std::upper_bound(t.begin(), t.end(), options.window_end_limit_s) - t.begin());
    if (free_count < 8) {
        throw RunError("response metrics: fewer than 8 samples before the next impact");
    }
    t = t.first(free_count);
    w = w.first(free_count);

    ResponseMetrics metrics;
    const Real dt = (t.back() - t.front()) / static_cast<Real>(t.size() - 1);
    for (const Real value : w) {
        metrics.peak_displacement_m = std::max(metrics.peak_displacement_m, std::abs(value));
    }
    // The spectrum is taken over the ringing part of the record: up to the last sample where
    // |w| still reaches the window's end fraction of its largest value (a Hann window over a
    // record that has long decayed would weigh the silence).
    std::size_t ringing = w.size();
    while (ringing > 8 &&
           std::abs(w[ringing - 1]) < options.window_end_fraction * metrics.peak_displacement_m) {
        --ringing;
    }
    metrics.dominant_frequency_hz =
        dominant_frequency(w.first(ringing), dt, options.min_frequency_hz);
    metrics.envelope =
        envelope_peaks(t, w, options.peak_separation_periods / metrics.dominant_frequency_hz);
    if (metrics.envelope.empty()) {
        throw RunError("response metrics: the record holds no complete half cycle");
    }
    const Peak& first = metrics.envelope.front();
    metrics.first_peak_m = first.value;
    metrics.first_peak_time_s = first.time_s;
    metrics.settling_time_s = settling_time(t, w, first.amplitude(), options.settling_fraction);

    metrics.window_begin_s = first.time_s;
    metrics.window_end_s = t.back();
    for (const Peak& peak : metrics.envelope) {
        if (peak.amplitude() < options.window_end_fraction * first.amplitude()) {
            metrics.window_end_s = peak.time_s;
            break;
        }
    }
    metrics.rms_displacement_m = rms(t, w, metrics.window_begin_s, metrics.window_end_s);
    metrics.cycles = damping_per_cycle(metrics.envelope);
    // A decay too short to fit (the ball back within a cycle or two) leaves the damping
    // unknown, not the rest.
    try {
        std::vector<Real> centres;
        for (const Peak& peak : metrics.envelope) {
            if (peak.time_s >= metrics.window_begin_s && peak.time_s <= metrics.window_end_s) {
                centres.push_back(peak.time_s);
            }
        }
        metrics.cycle_amplitudes =
            cycle_amplitudes(t, w, centres, 1.0 / metrics.dominant_frequency_hz);
        const DecayFit fit = fit_decay(metrics.cycle_amplitudes, metrics.window_begin_s,
                                       metrics.window_end_s, metrics.dominant_frequency_hz);
        metrics.equivalent_damping_ratio = fit.equivalent_damping_ratio;
        metrics.log_decrement = fit.log_decrement;
    } catch (const RunError& error) {
        metrics.equivalent_damping_ratio = std::numeric_limits<Real>::quiet_NaN();
        metrics.log_decrement = std::numeric_limits<Real>::quiet_NaN();
        metrics.fit_unavailable = error.what();
    }
    return metrics;
}

}  // namespace pdamp
