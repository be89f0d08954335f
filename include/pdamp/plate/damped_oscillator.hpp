#pragma once
// The exact propagator of a damped unit-mass oscillator q'' + 2 zeta w q' + w^2 q = f with f
// held over the interval: about the static deflection f / w^2 the oscillator is free, so
// with x = (q - f / w^2, q'),
//
//     x(t) = exp(A t) x(0),   A = [0 1; -w^2 -2 zeta w],
//
// in closed form for under-, critically and over-damped oscillators. The modal plate steps
// every basis vector with it (modal_plate.hpp), and the impact residual's oscillators give
// their step response through it (impact_residual_kernel.hpp): from rest under a unit force,
// q(t) = (1 - E11) / w^2 and q'(t) = -E21 / w^2.

#include "pdamp/core/types.hpp"

namespace pdamp {

/// exp(A t) = [e11 e12; e21 e22].
struct OscillatorPropagator {
    Real e11 = 1.0, e12 = 0.0, e21 = 0.0, e22 = 1.0;
};

/// exp(A t) for the oscillator of eigenvalue omega2 = w^2 > 0 and damping ratio zeta >= 0.
[[nodiscard]] OscillatorPropagator damped_oscillator_propagator(Real omega2, Real zeta, Real t);

}  // namespace pdamp
