#include "pdamp/analysis/envelope.hpp"

#include <cmath>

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

std::vector<Peak> envelope_peaks(std::span<const Real> t, std::span<const Real> w) {
    if (t.size() != w.size()) {
        throw InputError("envelope: time and signal differ in length");
    }
    std::vector<Peak> peaks;
    std::size_t best = 0;
    bool open = false;  // a half cycle is being scanned
    for (std::size_t i = 0; i < w.size(); ++i) {
        if (w[i] == 0.0) {
            continue;
        }
        if (open && std::signbit(w[i]) != std::signbit(w[best])) {
            peaks.push_back(refine(t, w, best));
            open = false;
        }
        if (!open || std::abs(w[i]) > std::abs(w[best])) {
            best = i;
            open = true;
        }
    }
    // The last half cycle counts only when it has turned: its extreme is not the last sample.
    if (open && best + 1 < w.size()) {
        peaks.push_back(refine(t, w, best));
    }
    return peaks;
}

}  // namespace pdamp
