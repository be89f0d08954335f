#include "pdamp/analysis/envelope.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "pdamp/core/error.hpp"

namespace pdamp {
namespace {

/// The vertex of the parabola through (i-1, i, i+1), for a sampled extreme at i.
Peak refine(std::span<const Real> t, std::span<const Real> w, std::size_t i) {
    if (i == 0 || i + 1 >= w.size()) {
        return {t[i], w[i]};
    }
    const Real left = w[i - 1], middle = w[i], right = w[i + 1];
    const Real curvature = left - 2.0 * middle + right;
    if (curvature == 0.0) {
        return {t[i], middle};
    }
    const Real offset = 0.5 * (left - right) / curvature;  // in samples, within [-1/2, 1/2]
    const Real step = offset < 0.0 ? t[i] - t[i - 1] : t[i + 1] - t[i];
    return {t[i] + offset * step, middle - 0.25 * (left - right) * offset};
}

}  // namespace

std::vector<Peak> envelope_peaks(std::span<const Real> t, std::span<const Real> w,
                                 Real min_separation_s) {
    if (t.size() != w.size()) {
        throw InputError("envelope: time and signal differ in length");
    }
    // Local maxima of |w| (a plateau counts once, at its first sample).
    std::vector<std::size_t> candidates;
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
        const Real a = std::abs(w[i]);
        if (a > 0.0 && (i == 0 || a >= std::abs(w[i - 1])) && a > std::abs(w[i + 1])) {
            candidates.push_back(i);
        }
    }
    std::vector<std::size_t> by_size = candidates;
    std::stable_sort(by_size.begin(), by_size.end(),
                     [&](std::size_t a, std::size_t b) { return std::abs(w[a]) > std::abs(w[b]); });
    std::vector<std::size_t> kept;  // sorted by time
    for (const std::size_t i : by_size) {
        const auto next = std::lower_bound(kept.begin(), kept.end(), i);
        const bool far_after = next == kept.begin() || t[i] - t[*(next - 1)] >= min_separation_s;
        const bool far_before = next == kept.end() || t[*next] - t[i] >= min_separation_s;
        if (far_after && far_before) {
            kept.insert(next, i);
        }
    }
    std::vector<Peak> peaks;
    peaks.reserve(kept.size());
    for (const std::size_t i : kept) {
        peaks.push_back(refine(t, w, i));
    }
    return peaks;
}

}  // namespace pdamp
