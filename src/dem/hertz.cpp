#include "pdamp/dem/hertz.hpp"

#include <cmath>
#include <numbers>

namespace pdamp {

namespace {

// 1/x with 1/infinity = 0, so that a rigid or flat or kinematic body drops out of the sums.
Real inverse(Real x) {
    return std::isinf(x) ? 0.0 : 1.0 / x;
}

}  // namespace

Real effective_modulus(Real youngs1, Real poisson1, Real youngs2, Real poisson2) {
    return 1.0 / ((1.0 - poisson1 * poisson1) * inverse(youngs1) +
                  (1.0 - poisson2 * poisson2) * inverse(youngs2));
}

Real effective_shear_modulus(Real youngs1, Real poisson1, Real youngs2, Real poisson2) {
    // (2 - nu) / G = 2 (2 - nu)(1 + nu) / E.
    return 1.0 / (2.0 * (2.0 - poisson1) * (1.0 + poisson1) * inverse(youngs1) +
                  2.0 * (2.0 - poisson2) * (1.0 + poisson2) * inverse(youngs2));
}

Real effective_radius(Real radius1, Real radius2) {
    return 1.0 / (inverse(radius1) + inverse(radius2));
}

Real effective_mass(Real mass1, Real mass2) {
    return 1.0 / (inverse(mass1) + inverse(mass2));
}

Real hertz_stiffness(Real effective_modulus, Real effective_radius) {
    return 4.0 / 3.0 * effective_modulus * std::sqrt(effective_radius);
}

Real hertz_max_overlap(Real effective_mass, Real effective_radius, Real effective_modulus,
                       Real speed) {
    return std::pow(15.0 * effective_mass * speed * speed /
                        (16.0 * effective_modulus * std::sqrt(effective_radius)),
                    0.4);
}

Real hertz_contact_time(Real effective_mass, Real effective_radius, Real effective_modulus,
                        Real speed) {
    // t_c = 2 d_max / v * int_0^1 dx / sqrt(1 - x^{5/2}) (energy conservation of
    // m x'' = -k x^{3/2}); the integral is (2/5) sqrt(pi) Gamma(2/5) / Gamma(9/10).
    const Real integral = 0.4 * std::sqrt(std::numbers::pi) * std::tgamma(0.4) / std::tgamma(0.9);
    return 2.0 * integral *
           hertz_max_overlap(effective_mass, effective_radius, effective_modulus, speed) / speed;
}

Real hertz_max_force(Real effective_mass, Real effective_radius, Real effective_modulus,
                     Real speed) {
    const Real d = hertz_max_overlap(effective_mass, effective_radius, effective_modulus, speed);
    return hertz_stiffness(effective_modulus, effective_radius) * d * std::sqrt(d);
}

}  // namespace pdamp
