#pragma once
// Scalar measures of a response history w(t) and of the difference between two.

#include <span>

#include "pdamp/core/types.hpp"

namespace pdamp {

/// Root mean square of w over begin_s <= t <= end_s (trapezoidal in time, so uneven sampling
/// is weighted correctly). RunError when the window holds fewer than two samples.
[[nodiscard]] Real rms(std::span<const Real> t, std::span<const Real> w, Real begin_s, Real end_s);

/// The time after which |w| stays below `fraction` of `reference` (the first peak, say): the
/// first sample time past the last sample at or above the threshold; t.front() when none is.
/// Infinity when |w| has not turned over below the threshold after that sample (the record
/// ended before the response settled).
[[nodiscard]] Real settling_time(std::span<const Real> t, std::span<const Real> w, Real reference,
                                 Real fraction);

/// rms(a - b) / rms(b) over the window, with b linearly interpolated onto a's sample times.
/// RunError when b is zero over the window or the windows do not overlap.
[[nodiscard]] Real normalised_rms_error(std::span<const Real> t_a, std::span<const Real> a,
                                        std::span<const Real> t_b, std::span<const Real> b,
                                        Real begin_s, Real end_s);

/// The value of a sampled w at time t, linear between samples, clamped at the ends.
[[nodiscard]] Real interpolate(std::span<const Real> t, std::span<const Real> w, Real time_s);

}  // namespace pdamp
