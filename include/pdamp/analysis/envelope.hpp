#pragma once
// The envelope of a ringing signal: the extremes of w, one a half cycle, located to sub-sample
// accuracy by a parabola through the three samples around each. Half cycles are told apart by
// time, not by zero crossings: a response with high-frequency content (a struck plate, a
// rattling bed) crosses zero several times near each node of its dominant mode, and each
// crossing would make a spurious small "half cycle". So the envelope keeps the local extremes
// of |w|, largest first, that lie at least min_separation_s from every extreme already kept
// (the "distance" rule of peak finders), with min_separation_s a fraction of the dominant
// half period.
//
//     std::vector<Peak> peaks = envelope_peaks(t, w, 0.35 / dominant_frequency_hz);

#include <span>
#include <vector>

#include "pdamp/core/types.hpp"

namespace pdamp {

struct Peak {
    Real time_s = 0.0;
    Real value = 0.0;  ///< signed: the half cycle's extreme of w
    [[nodiscard]] Real amplitude() const { return value < 0.0 ? -value : value; }
};

/// The extremes of |w| at least min_separation_s apart, in time order. `t` must increase.
/// An extreme at the last sample is not kept (the record ends before it has turned).
[[nodiscard]] std::vector<Peak> envelope_peaks(std::span<const Real> t, std::span<const Real> w,
                                               Real min_separation_s);

}  // namespace pdamp
