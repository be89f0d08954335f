#pragma once
// The envelope of a ringing signal: the largest |w| of each half cycle (between successive zero
// crossings), located to sub-sample accuracy by a parabola through the three samples around it.
//
//     std::vector<Peak> peaks = envelope_peaks(t, w);

#include <span>
#include <vector>

#include "pdamp/core/types.hpp"

namespace pdamp {

struct Peak {
    Real time_s = 0.0;
    Real value = 0.0;  ///< signed: the half cycle's extreme of w
    [[nodiscard]] Real amplitude() const { return value < 0.0 ? -value : value; }
};

/// One peak per half cycle of w(t), in time order. `t` must increase strictly; samples before
/// the first zero crossing count as a half cycle (the response to an impact starts at zero).
[[nodiscard]] std::vector<Peak> envelope_peaks(std::span<const Real> t, std::span<const Real> w);

}  // namespace pdamp
