#include "pdamp/dem/contact_law.hpp"

#include <cmath>

#include <fmt/core.h>

#include "pdamp/core/constants.hpp"

namespace pdamp {

ContactBody sphere_body(const Material& material, Real radius) {
    return {material.youngs_modulus, material.poisson_ratio, radius,
            material.density * 4.0 / 3.0 * pi * radius * radius * radius};
}

ContactBody wall_body(const Material& material) {
    return {material.youngs_modulus, material.poisson_ratio, infinite, infinite};
}

ContactBody rigid_wall_body() {
    return {infinite, 0.0, infinite, infinite};
}

Real damping_factor(Real restitution) {
    if (!(restitution > 0.0 && restitution <= 1.0)) {
        throw InputError(
            fmt::format("coefficient of restitution {} is not in (0, 1]", restitution));
    }
    const Real log_e = std::log(restitution);
    return std::sqrt(5.0) * std::abs(log_e) / std::sqrt(log_e * log_e + pi * pi);
}

namespace {

void check_body(const ContactBody& body, const char* which) {
    const auto positive = [](Real x) { return x > 0.0; };  // false for NaN
    if (!positive(body.youngs_modulus) || !positive(body.radius) || !positive(body.mass)) {
        throw InputError(fmt::format(
            "contact body {}: Young's modulus {}, radius {} and mass {} must all be positive",
            which, body.youngs_modulus, body.radius, body.mass));
    }
    if (!(body.poisson_ratio > -1.0 && body.poisson_ratio < 0.5)) {
        throw InputError(fmt::format("contact body {}: Poisson's ratio {} is not in (-1, 0.5)",
                                     which, body.poisson_ratio));
    }
}

}  // namespace

ContactParameters make_contact_parameters(const ContactBody& a, const ContactBody& b,
                                          const ContactPair& pair) {
    check_body(a, "a");
    check_body(b, "b");
    if (std::isinf(a.youngs_modulus) && std::isinf(b.youngs_modulus)) {
        throw InputError("a contact of two rigid bodies has no Hertz stiffness");
    }
    if (std::isinf(a.radius) && std::isinf(b.radius)) {
        throw InputError("a contact of two flat walls is not a sphere contact");
    }
    if (std::isinf(a.mass) && std::isinf(b.mass)) {
        throw InputError("a contact of two kinematic bodies (infinite masses) has no dynamics");
    }
    if (!(pair.friction_static >= 0.0 && pair.friction_kinetic >= 0.0 &&
          pair.friction_kinetic <= pair.friction_static)) {
        throw InputError(
            fmt::format("friction: static {} and kinetic {} must satisfy 0 <= kinetic <= static",
                        pair.friction_static, pair.friction_kinetic));
    }
    const Real alpha = damping_factor(pair.restitution);
    const Real e_star =
        effective_modulus(a.youngs_modulus, a.poisson_ratio, b.youngs_modulus, b.poisson_ratio);
    const Real g_star = effective_shear_modulus(a.youngs_modulus, a.poisson_ratio, b.youngs_modulus,
                                                b.poisson_ratio);
    const Real r_star = effective_radius(a.radius, b.radius);
    const Real m_star = effective_mass(a.mass, b.mass);

    ContactParameters p;
    p.normal_stiffness = hertz_stiffness(e_star, r_star);
    p.normal_damping = alpha * std::sqrt(m_star * p.normal_stiffness);
    p.tangential_stiffness = 8.0 * g_star * std::sqrt(r_star);
    p.tangential_damping = alpha * std::sqrt(m_star * p.tangential_stiffness);
    p.friction_static = pair.friction_static;
    p.friction_kinetic = pair.friction_kinetic;
    return p;
}

}  // namespace pdamp
