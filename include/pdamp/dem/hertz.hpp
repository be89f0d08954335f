#pragma once
// Hertz's elastic contact of two spheres (or a sphere and a flat wall): the effective
// properties of a pair and the closed-form results of an undamped head-on impact
// (Johnson, "Contact Mechanics", 1985, sections 4.2 and 11.4).
//
//     Real e_star = effective_modulus(steel.youngs_modulus, steel.poisson_ratio,
//                                     acrylic.youngs_modulus, acrylic.poisson_ratio);
//     Real r_star = effective_radius(0.002, wall_radius);   // wall_radius = infinite_radius
//     Real tc = hertz_contact_time(m_star, r_star, e_star, 4.41);
//
// A flat wall is a sphere of infinite radius, a body moved kinematically (a wall, a rigid
// container) one of infinite mass, an infinitely stiff body one of infinite Young's modulus:
// each formula takes +infinity and returns the limit.

#include <limits>

#include "pdamp/core/types.hpp"

namespace pdamp {

/// Stands for the radius of a flat wall, the mass of a kinematic body, the modulus of a rigid one.
inline constexpr Real infinite = std::numeric_limits<Real>::infinity();

/// E* with 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2, Pa. E = infinite: a rigid body.
[[nodiscard]] Real effective_modulus(Real youngs1, Real poisson1, Real youngs2, Real poisson2);

/// G* with 1/G* = (2 - nu1)/G1 + (2 - nu2)/G2, G = E / (2 (1 + nu)), Pa: Mindlin's tangential
/// compliance of a no-slip Hertz contact (Johnson 1985, eq. 7.40).
[[nodiscard]] Real effective_shear_modulus(Real youngs1, Real poisson1, Real youngs2,
                                           Real poisson2);

/// R* with 1/R* = 1/R1 + 1/R2, m. R2 = infinite: a flat wall, R* = R1.
[[nodiscard]] Real effective_radius(Real radius1, Real radius2);

/// m* with 1/m* = 1/m1 + 1/m2, kg. m2 = infinite: a wall, m* = m1.
[[nodiscard]] Real effective_mass(Real mass1, Real mass2);

/// k_N of f_N = k_N d^{3/2}: k_N = (4/3) E* sqrt(R*), N/m^{3/2}.
[[nodiscard]] Real hertz_stiffness(Real effective_modulus, Real effective_radius);

/// Duration of an elastic head-on impact at approach speed v, s:
/// t_c = 2.868 (m*^2 / (R* E*^2 v))^{1/5} (Johnson 1985, section 11.4; the factor is
/// (4/5) sqrt(pi) Gamma(2/5) / Gamma(9/10) (15/16)^{2/5} = 2.86827).
[[nodiscard]] Real hertz_contact_time(Real effective_mass, Real effective_radius,
                                      Real effective_modulus, Real speed);

/// Largest overlap of that impact, m: d_max = (15 m* v^2 / (16 E* sqrt(R*)))^{2/5}.
[[nodiscard]] Real hertz_max_overlap(Real effective_mass, Real effective_radius,
                                     Real effective_modulus, Real speed);

/// Largest normal force of that impact, N: k_N d_max^{3/2}.
[[nodiscard]] Real hertz_max_force(Real effective_mass, Real effective_radius,
                                   Real effective_modulus, Real speed);

}  // namespace pdamp
