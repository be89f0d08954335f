#include "pdamp/plate/damped_oscillator.hpp"

#include <cmath>

namespace pdamp {

OscillatorPropagator damped_oscillator_propagator(Real omega2, Real zeta, Real t) {
    const Real omega = std::sqrt(omega2);
    const Real decay = std::exp(-zeta * omega * t);
    // exp(A t) = e^{-zeta w t} [C + zeta w S, S; -w^2 S, C - zeta w S] with C, S the
    // cos/sin (under-damped), cosh/sinh (over-damped) pair over the (pseudo-)frequency:
    // C = cos(w_d t), S = sin(w_d t) / w_d; at critical damping C = 1, S = t.
    Real c = 1.0, s = t;
    const Real detuning = 1.0 - zeta * zeta;
    if (std::abs(detuning) > 1e-10) {
        const Real omega_d = omega * std::sqrt(std::abs(detuning));
        if (detuning > 0.0) {
            c = std::cos(omega_d * t);
            s = std::sin(omega_d * t) / omega_d;
        } else if (omega_d * t < 300.0) {
            c = std::cosh(omega_d * t);
            s = std::sinh(omega_d * t) / omega_d;
        } else {
            // Long past the oscillator's time scale cosh and sinh overflow where the decay
            // underflows: the product is the slow exponential alone, exp(-(zeta w - w_d) t) / 2.
            const Real slow = 0.5 * std::exp(-(zeta * omega - omega_d) * t);
            return {slow * (1.0 + zeta * omega / omega_d), slow / omega_d, -slow * omega2 / omega_d,
                    slow * (1.0 - zeta * omega / omega_d)};
        }
    }
    return {decay * (c + zeta * omega * s), decay * s, -decay * omega2 * s,
            decay * (c - zeta * omega * s)};
}

}  // namespace pdamp
