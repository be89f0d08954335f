#pragma once
// The impact residual (modal/impact_residual.hpp) as the modal plate convolves it: the
// response of the plate's truncated band at the impact patch (and at the sensor) to a unit
// normal force held over one plate step, sampled at the ends of the following steps.
//
// The band's fitted oscillators (W_j, w_j) reproduce what the full model does above the
// basis's eigenmodes; the basis's enrichment vectors (Ritz vectors, the static residual
// flexibility) already move the patch, so their own response is taken out again: the
// residual's step response, for the case's damping law (plate_damping.hpp) applied to every
// oscillator at its own frequency, is
//
//     g(t) = sum_j w_j x(t; W_j) - sum_l phi_l^2 x(t; w_l),
//     x(t; w) = (1 - E11(t)) / w^2 (damped_oscillator.hpp),
//
// over the enrichment vectors l the plate keeps (a vector the coupling leaves out,
// coupled_modes.hpp, is not taken out again: the fitted band holds it), so that basis +
// residual move the patch as the full model does over the fitted window. Past
// the window the fit holds no information: g is blended (a raised cosine over a third of the
// window) into its static value sum w_j / W_j^2 - sum phi_l^2 / w_l^2, what K^-1 gives at the
// patch beyond the basis, and the residual's memory ends there. A contact must end within the
// window; ImpactResidualKernel::window_s says how long that is.
//
// Per tap m (m = 0 for the step the force is held over):
//     displacement(m) = g((m + 1) H) - g(m H),  velocity(m) = g'((m + 1) H) - g'(m H),
// so that the residual at the end of step n is sum_m displacement(m) F_{n - m}.
//
//     const ImpactResidualKernel kernel = make_impact_residual_kernel(basis, damping, h);

#include "pdamp/modal/modal_basis.hpp"
#include "pdamp/plate/plate_damping.hpp"

namespace pdamp {

struct ImpactResidualKernel {
    VecX displacement;             ///< impact patch, m/N, one entry a tap
    VecX velocity;                 ///< m/(N s)
    VecX sensor;                   ///< the sensor's vertical displacement, m/N
    VecX sensor_velocity;          ///< m/(N s)
    Real plate_dt = 0.0;           ///< the step H the taps are for, s
    Real window_s = 0.0;           ///< the fitted window: a contact must end within it
    Real static_compliance = 0.0;  ///< g beyond the window, m/N (the taps' sum)

    [[nodiscard]] Index taps() const { return displacement.size(); }
};

/// The kernel of the basis's impact residual for the damping law and the plate step h.
/// RunError when the basis has no impact residual, or for a step that is not positive.
[[nodiscard]] ImpactResidualKernel make_impact_residual_kernel(const ModalBasis& basis,
                                                               const PlateDamping& damping,
                                                               Real plate_dt);

}  // namespace pdamp
