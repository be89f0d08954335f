#include "pdamp/analysis/decay_fit.hpp"

#include <cmath>
#include <string>

#include "pdamp/analysis/signal_metrics.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"

namespace pdamp {

DecayFit fit_decay(std::span<const Peak> peaks, Real begin_s, Real end_s,
                   Real damped_frequency_hz) {
    Real sum_t = 0.0, sum_y = 0.0, sum_tt = 0.0, sum_ty = 0.0;
    DecayFit fit;
    for (const Peak& peak : peaks) {
        if (peak.time_s < begin_s || peak.time_s > end_s || peak.amplitude() <= 0.0) {
            continue;
        }
        if (fit.peaks_used == 0) {
            fit.window_begin_s = peak.time_s;
        }
        fit.window_end_s = peak.time_s;
        const Real y = std::log(peak.amplitude());
        sum_t += peak.time_s;
        sum_y += y;
        sum_tt += peak.time_s * peak.time_s;
        sum_ty += peak.time_s * y;
        ++fit.peaks_used;
    }
    if (fit.peaks_used < 3) {
        throw RunError("damping fit: only " + std::to_string(fit.peaks_used) +
                       " envelope peaks between " + std::to_string(begin_s) + " s and " +
                       std::to_string(end_s) + " s; the window needs at least three");
    }
    const Real n = fit.peaks_used;
    // Centred sums: the normal equation of the slope without cancellation.
    const Real variance = sum_tt - sum_t * sum_t / n;
    fit.slope_per_s = (sum_ty - sum_t * sum_y / n) / variance;
    const Real omega_d = 2.0 * pi * damped_frequency_hz;
    const Real s = fit.slope_per_s;
    fit.equivalent_damping_ratio = -s / std::sqrt(omega_d * omega_d + s * s);
    fit.log_decrement = -s * 2.0 * pi / omega_d;
    return fit;
}

std::vector<Peak> cycle_amplitudes(std::span<const Real> t, std::span<const Real> w,
                                   std::span<const Real> centres_s, Real period_s) {
    std::vector<Peak> amplitudes;
    if (t.empty()) {
        return amplitudes;
    }
    for (const Real centre : centres_s) {
        const Real begin = centre - 0.5 * period_s, end = centre + 0.5 * period_s;
        if (begin < t.front() || end > t.back()) {
            continue;
        }
        amplitudes.push_back({centre, std::sqrt(2.0) * rms(t, w, begin, end)});
    }
    return amplitudes;
}

std::vector<CycleDamping> damping_per_cycle(std::span<const Peak> peaks) {
    std::vector<CycleDamping> cycles;
    for (std::size_t i = 0; i + 2 < peaks.size(); ++i) {
        const Real first = peaks[i].amplitude();
        const Real second = peaks[i + 2].amplitude();
        // A cycle joins two extremes of one sign; the envelope's time rule may have merged or
        // skipped a half cycle, and then peaks i and i + 2 are not a cycle apart.
        if (first <= 0.0 || second <= 0.0 ||
            std::signbit(peaks[i].value) != std::signbit(peaks[i + 2].value)) {
            continue;
        }
        const Real delta = std::log(first / second);
        cycles.push_back({0.5 * (peaks[i].time_s + peaks[i + 2].time_s), 0.5 * (first + second),
                          delta / std::sqrt(4.0 * pi * pi + delta * delta)});
    }
    return cycles;
}

}  // namespace pdamp
