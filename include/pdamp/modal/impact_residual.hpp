#pragma once
// The truncated band's residual response at the impact patch: what the plate's modes above the
// basis do under the ball, as a spectrum of oscillators fitted to the full model's own
// response (docs/design.md, "The reduced model at the impact").
//
// During a contact of some 0.2-0.3 ms the struck plate acts as an infinite plate: bending
// waves leave the patch and do not come back before the ball has left, so the patch's
// response is that of a dashpot (Zener's 8 sqrt(D rho h) for a thin plate) in series with
// the local compliance of the patch, spread over thousands of modes. A basis of tens of
// vectors holds a few discrete poles in that band: they store the ball's energy and give it
// back (a force spike and a split contact). The full model's response is what the reduced one
// must reproduce, so it is computed once, offline, by the full model's own integrator: the
// trapezoidal rule (full_plate.hpp) on the whole mesh, a unit normal force held on the impact
// patch from t = 0, over a window longer than a contact. What the basis's eigenmodes give of
// that response is known exactly (phi^2 (1 - cos w t) / w^2 per mode); the rest,
//
//     P(t) = g_full(t) - sum_eigenmodes phi_i^2 (1 - cos w_i t) / w_i^2,
//
// is the response of the modes the basis leaves out, a sum of such terms with positive
// weights. It is fitted on a geometric grid of frequencies by non-negative least squares, with
// the static residual K^-1 - sum phi^2 / w^2 at the patch as a constraint:
//
//     P(t) ~ sum_j w_j (1 - cos W_j t) / W_j^2,   w_j >= 0,   sum_j w_j / W_j^2 = r.
//
// Positive weights make the fitted band passive (a bank of oscillators, the ball can only give
// it energy), and oscillators take any damping law exactly: the online stage builds the
// residual's step response for the case's damping from them (plate/impact_residual_kernel.hpp).
// The sensor's residual uses the same frequencies with signed weights (a cross response).
//
//     const ImpactResidual residual = fit_impact_residual(response, h, eigenvalues,
//                                                         participations, statics, {});

#include "pdamp/core/types.hpp"
#include "pdamp/modal/sparse_cholesky.hpp"

namespace pdamp {

struct ImpactResidualOptions {
    Real step_s = 5e-6;      ///< the trapezoidal step: the full model's impact step
    Real window_s = 300e-6;  ///< the response fitted, from the force's onset
    int frequencies = 120;   ///< the grid's size
};

/// The fitted band (empty when the basis has none).
struct ImpactResidual {
    VecX omega;          ///< rad/s, the band's oscillators, ascending
    VecX impact_weight;  ///< >= 0: the impact patch's normal displacement, m/N times rad^2/s^2
    VecX sensor_weight;  ///< the sensor's vertical displacement under the same load
    Real window_s = 0.0;
    Real step_s = 0.0;
    /// max |fit - P| over the window, relative to max |P|.
    Real fit_error = 0.0;

    [[nodiscard]] bool empty() const { return omega.size() == 0; }
    /// sum w_j / W_j^2: the static residual compliance it holds, m/N.
    [[nodiscard]] Real static_compliance() const;
};

/// The trapezoidal rule's response at the rows of `readout` to `load` held from t = 0 on the
/// system (K, M) at rest, `steps` steps of h: row k of the result is the readouts at
/// (k + 1) h. `factor` holds the analysed pattern of K + M (K - sigma M's serves); it is
/// refactorised here with the effective stiffness K + (4 / h^2) M.
[[nodiscard]] MatX trapezoidal_step_response(SparseCholesky& factor, const SpMat& k, const SpMat& m,
                                             const VecX& load, const SpMat& readout, Real h,
                                             int steps);

/// Fits the band to a step response: `response` (steps x 2: the impact patch's normal
/// displacement, the sensor's; sample k at (k + 1) step_s) minus the eigenmodes' part
/// (eigenvalues w^2; participations 2 x modes: the impact's and the sensor's normal
/// displacement per unit modal coordinate), with the static residual compliances
/// `static_residual` (impact, sensor) as constraints. RunError for a response that is not a
/// residual (no positive part).
[[nodiscard]] ImpactResidual fit_impact_residual(const MatX& response, const VecX& eigenvalues,
                                                 const MatX& participations,
                                                 const Vec2& static_residual,
                                                 const ImpactResidualOptions& options);

}  // namespace pdamp
