#include "pdamp/analysis/signal_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pdamp/core/error.hpp"

namespace pdamp {
namespace {

/// Integral of f^2 over the samples of the window, and the window's length.
std::pair<Real, Real> integral_of_square(std::span<const Real> t, std::span<const Real> f,
                                         Real begin_s, Real end_s) {
    Real integral = 0.0, length = 0.0;
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
        if (t[i] < begin_s || t[i + 1] > end_s) {
            continue;
        }
        const Real dt = t[i + 1] - t[i];
        integral += 0.5 * (f[i] * f[i] + f[i + 1] * f[i + 1]) * dt;
        length += dt;
    }
    return {integral, length};
}

}  // namespace

Real interpolate(std::span<const Real> t, std::span<const Real> w, Real time_s) {
    if (time_s <= t.front()) {
        return w.front();
    }
    if (time_s >= t.back()) {
        return w.back();
    }
    const auto upper = std::upper_bound(t.begin(), t.end(), time_s);
    const auto i = static_cast<std::size_t>(upper - t.begin());
    const Real fraction = (time_s - t[i - 1]) / (t[i] - t[i - 1]);
    return w[i - 1] + fraction * (w[i] - w[i - 1]);
}

Real rms(std::span<const Real> t, std::span<const Real> w, Real begin_s, Real end_s) {
    const auto [integral, length] = integral_of_square(t, w, begin_s, end_s);
    if (length <= 0.0) {
        throw RunError("rms: the window holds fewer than two samples");
    }
    return std::sqrt(integral / length);
}

Real settling_time(std::span<const Real> t, std::span<const Real> w, Real reference,
                   Real fraction) {
    const Real threshold = std::abs(reference) * fraction;
    for (std::size_t i = w.size(); i-- > 0;) {
        if (std::abs(w[i]) < threshold) {
            continue;
        }
        // Settled only if |w| turns over below the threshold afterwards: a record that ends
        // on the decline from an exceedance may still be ringing above it.
        for (std::size_t j = i + 2; j + 1 < w.size(); ++j) {
            if (std::abs(w[j]) >= std::abs(w[j - 1]) && std::abs(w[j]) > std::abs(w[j + 1])) {
                return t[i + 1];
            }
        }
        return std::numeric_limits<Real>::infinity();
    }
    return t.front();
}

Real normalised_rms_error(std::span<const Real> t_a, std::span<const Real> a,
                          std::span<const Real> t_b, std::span<const Real> b, Real begin_s,
                          Real end_s) {
    std::vector<Real> difference(t_a.size()), b_on_a(t_a.size());
    for (std::size_t i = 0; i < t_a.size(); ++i) {
        b_on_a[i] = interpolate(t_b, b, t_a[i]);
        difference[i] = a[i] - b_on_a[i];
    }
    const Real end = std::min({end_s, t_a.back(), t_b.back()});
    const Real begin = std::max({begin_s, t_a.front(), t_b.front()});
    if (!(end > begin)) {
        throw RunError("nrmse: the two histories do not overlap in the window");
    }
    const Real reference = rms(t_a, b_on_a, begin, end);
    if (reference == 0.0) {
        throw RunError("nrmse: the reference history is zero over the window");
    }
    return rms(t_a, difference, begin, end) / reference;
}

}  // namespace pdamp
