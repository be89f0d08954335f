#pragma once
// Equivalent viscous damping of a decaying response, from its envelope. For a linear SDOF
// oscillator the envelope is A exp(-zeta w_n t); a least-squares line through ln|peak| against
// t gives the slope s = -zeta w_n, and with the damped frequency w_d, w_n^2 = w_d^2 + s^2, so
// zeta = -s / sqrt(w_d^2 + s^2) and the logarithmic decrement delta = -s 2 pi / w_d. A
// particle damper is not linear: the per-cycle ratios (damping_per_cycle) show how the damping
// changes with the amplitude.
//
// What is fitted. The centre of a struck plate carries, besides its first mode, every higher
// symmetric mode the impact excites; their sum beats, so a peak of |w| is a1 +- a_k rather than
// a1, and the higher modes (more damped under Rayleigh damping above the second reference mode)
// make the early peaks too large: on the default fig8a_empty case a fit of the raw peaks gives
// zeta = 0.0158 for a first mode damped at 0.015 (+5.5 %). The cycle amplitude
// sqrt(2) rms(w) over one dominant period instead sees the other modes only in quadrature,
// sqrt(a1^2 + a_k^2) (they are orthogonal over the cycle), a second-order bias of
// (a_k / a1)^2 / 2, and it gives 0.01510 (+0.7 %) there. For a single decaying sinusoid it
// is the amplitude at the window's centre times a constant, so its log-slope is exact.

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

/// The amplitude of one cycle about each of `centres_s`: sqrt(2) times the RMS of w over
/// [c - period_s / 2, c + period_s / 2] (signal_metrics.hpp, rms), as a Peak at c with a
/// positive value. Centres whose cycle is not wholly inside the record are skipped.
[[nodiscard]] std::vector<Peak> cycle_amplitudes(std::span<const Real> t, std::span<const Real> w,
                                                 std::span<const Real> centres_s, Real period_s);

/// The damping ratio over one cycle, from two successive peaks of the same sign.
struct CycleDamping {
    Real time_s = 0.0;         ///< mid-time of the cycle
    Real amplitude = 0.0;      ///< mean of the two peak amplitudes
    Real damping_ratio = 0.0;  ///< delta / sqrt(4 pi^2 + delta^2), delta = ln(A_i / A_{i+1})
};

/// One entry a cycle (peaks i and i+2 of the half-cycle envelope), in time order.
[[nodiscard]] std::vector<CycleDamping> damping_per_cycle(std::span<const Peak> peaks);

}  // namespace pdamp
