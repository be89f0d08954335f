#pragma once
// Equivalent viscous damping of a decaying response, from its envelope. For a linear SDOF
// oscillator the envelope is A exp(-zeta w_n t); a least-squares line through ln|peak| against
// t gives the slope s = -zeta w_n, and with the damped frequency w_d, w_n^2 = w_d^2 + s^2, so
// zeta = -s / sqrt(w_d^2 + s^2) and the logarithmic decrement delta = -s 2 pi / w_d. A
// particle damper is not linear: the per-cycle ratios (damping_per_cycle) show how the damping
// changes with the amplitude.

#include <span>
#include <vector>

#include "pdamp/analysis/envelope.hpp"
#include "pdamp/core/types.hpp"

namespace pdamp {

struct DecayFit {
    Real window_begin_s = 0.0;  ///< the window actually fitted (first and last peak in it)
    Real window_end_s = 0.0;
    int peaks_used = 0;
    Real slope_per_s = 0.0;  ///< d ln A / dt
    Real equivalent_damping_ratio = 0.0;
    Real log_decrement = 0.0;  ///< per full cycle
};

/// Fits the peaks with begin_s <= time <= end_s, for a signal whose damped frequency is
/// damped_frequency_hz. RunError when fewer than three peaks fall in the window.
[[nodiscard]] DecayFit fit_decay(std::span<const Peak> peaks, Real begin_s, Real end_s,
                                 Real damped_frequency_hz);

/// The damping ratio over one cycle, from two successive peaks of the same sign.
struct CycleDamping {
    Real time_s = 0.0;         ///< mid-time of the cycle
    Real amplitude = 0.0;      ///< mean of the two peak amplitudes
    Real damping_ratio = 0.0;  ///< delta / sqrt(4 pi^2 + delta^2), delta = ln(A_i / A_{i+1})
};

/// One entry a cycle (peaks i and i+2 of the half-cycle envelope), in time order.
[[nodiscard]] std::vector<CycleDamping> damping_per_cycle(std::span<const Peak> peaks);

}  // namespace pdamp
