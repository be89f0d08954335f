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
    p.rolling_model = pair.rolling_model;
    if (!(pair.rolling_friction >= 0.0)) {
        throw InputError(fmt::format("rolling friction {} must be >= 0", pair.rolling_friction));
    }
    p.rolling_lever = pair.rolling_friction * r_star;
    // EPSD2's k_r = k_t R*^2 with Mindlin's k_t = k_T d^{1/2} (LIGGGHTS' epsd2, after
    // Iwashita & Oda 1998); Ai et al. 2011's EPSD takes 2.25 k_n mu_r^2 R*^2 instead.
    p.rolling_stiffness = p.tangential_stiffness * r_star * r_star;
    const auto inertia = [](const ContactBody& body) {
        return 0.4 * body.mass * body.radius * body.radius;
    };
    p.rolling_inertia = std::isinf(b.mass)   ? inertia(a)
                        : std::isinf(a.mass) ? inertia(b)
                                             : 1.0 / (1.0 / inertia(a) + 1.0 / inertia(b));
    p.effective_radius = r_star;
    p.contact_time_at_unit_speed = hertz_contact_time(m_star, r_star, e_star, 1.0);
    return p;
}

namespace {

kernel::Lanes3<Real> lanes(const Vec3& v) {
    return {v.x(), v.y(), v.z()};
}
Vec3 vec(const kernel::Lanes3<Real>& v) {
    return {v.x, v.y, v.z};
}

}  // namespace

Vec3 rotate_into_tangent_plane(const Vec3& spring, const Vec3& normal) {
    return vec(kernel::rotate_into_tangent_plane(lanes(spring), lanes(normal)));
}

ContactForce contact_force(const ContactParameters& p, const ContactKinematics& contact,
                           const ContactHistory& history, Real dt) {
    PDAMP_ASSERT(contact.overlap > 0.0);
    const kernel::ContactState<Real, bool> in{
        .overlap = contact.overlap,
        .normal = lanes(contact.normal),
        .velocity = lanes(contact.relative_velocity),
        .correction = lanes(contact.velocity_correction),
        .spring = lanes(history.spring),
        .last_overlap = history.overlap,
        .was_sliding = history.sliding,
        .spin = lanes(contact.relative_spin),
        .rolling_spring = lanes(history.rolling),
    };
    using enum RollingModel;
    const kernel::ContactResult<Real, bool> c =
        p.rolling_model == cdt     ? kernel::tsuji_contact<Real, bool, cdt>(p, in, dt)
        : p.rolling_model == epsd2 ? kernel::tsuji_contact<Real, bool, epsd2>(p, in, dt)
                                   : kernel::tsuji_contact<Real, bool, none>(p, in, dt);
    ContactForce result;
    result.force = vec(c.force);
    result.normal_force = c.normal_force;
    result.tangential_force = vec(c.tangential.force);
    result.rolling_torque = vec(c.rolling.torque);
    result.history = {vec(c.tangential.spring), contact.overlap, c.tangential.sliding,
                      vec(c.rolling.spring)};
    result.energy = {c.normal_damping_loss, c.tangential.damping_loss, c.tangential.friction_loss,
                     c.tangential.stiffening, c.rolling.loss};
    result.elastic_energy = elastic_energy(p, contact.overlap, result.history.spring);
    return result;
}

namespace {

// The kernels lane by lane over the batch, straight-line code with every choice a select: the
// compiler runs the loop in SIMD registers. The history arrays come as restrict parameters:
// GCC does not trust restrict pointers copied from a struct, and without them vectorises the
// loop only behind run-time overlap checks, a limited number of which it will emit. The
// rolling model is a template argument: a branch on it inside the loop (even one the same for
// every lane) keeps GCC from vectorising the loop at all.
/// The batch's lanes through the law with rolling resistance R (none: the rolling arrays are
/// neither read nor written; CDT writes them, zero, without reading them).
template <RollingModel R>
PDAMP_KERNEL void contact_lanes_body(const ContactParameters& p, ContactBatch& __restrict b,
                                     Real* __restrict spring_x, Real* __restrict spring_y,
                                     Real* __restrict spring_z, Real* __restrict last_overlap,
                                     Real* __restrict sliding, Real* __restrict rolling_x,
                                     Real* __restrict rolling_y, Real* __restrict rolling_z,
                                     Real dt) {
    constexpr bool rolls = R != RollingModel::none;
    constexpr bool keeps_spring = R == RollingModel::epsd2;
    const kernel::Lanes3<Real> zero{0.0, 0.0, 0.0};
    const std::size_t count = b.size;
    for (std::size_t k = 0; k < count; ++k) {
        const kernel::ContactState<Real, bool> in{
            .overlap = b.overlap[k],
            .normal = {b.normal_x[k], b.normal_y[k], b.normal_z[k]},
            .velocity = {b.velocity_x[k], b.velocity_y[k], b.velocity_z[k]},
            .correction = {b.correction_x[k], b.correction_y[k], b.correction_z[k]},
            .spring = {spring_x[k], spring_y[k], spring_z[k]},
            .last_overlap = last_overlap[k],
            .was_sliding = sliding[k] != 0.0,
            .spin = rolls ? kernel::Lanes3<Real>{b.spin_x[k], b.spin_y[k], b.spin_z[k]} : zero,
            .rolling_spring = keeps_spring
                                  ? kernel::Lanes3<Real>{rolling_x[k], rolling_y[k], rolling_z[k]}
                                  : zero,
        };
        const kernel::ContactResult<Real, bool> c = kernel::tsuji_contact<Real, bool, R>(p, in, dt);
        // A lane that does not touch gets the default history.
        const bool touches = b.touching[k] != 0.0;
        spring_x[k] = touches ? c.tangential.spring.x : 0.0;
        spring_y[k] = touches ? c.tangential.spring.y : 0.0;
        spring_z[k] = touches ? c.tangential.spring.z : 0.0;
        last_overlap[k] = touches ? b.overlap[k] : 0.0;
        sliding[k] = touches & c.tangential.sliding ? 1.0 : 0.0;  // no branch
        b.tangential_x[k] = c.tangential.force.x;
        b.tangential_y[k] = c.tangential.force.y;
        b.tangential_z[k] = c.tangential.force.z;
        b.force_x[k] = c.force.x;
        b.force_y[k] = c.force.y;
        b.force_z[k] = c.force.z;
        b.normal_damping[k] = c.normal_damping_loss;
        b.tangential_damping[k] = c.tangential.damping_loss;
        b.friction[k] = c.tangential.friction_loss;
        b.stiffening[k] = c.tangential.stiffening;
        b.rolling[k] = c.rolling.loss;
        if constexpr (rolls) {
            // CDT keeps no spring: it clears the stored torque (zero), as contact_force() does.
            rolling_x[k] = touches ? c.rolling.spring.x : 0.0;
            rolling_y[k] = touches ? c.rolling.spring.y : 0.0;
            rolling_z[k] = touches ? c.rolling.spring.z : 0.0;
            b.rolling_x[k] = c.rolling.torque.x;
            b.rolling_y[k] = c.rolling.torque.y;
            b.rolling_z[k] = c.rolling.torque.z;
        }
    }
}

#if defined(__GNUC__) && defined(__x86_64__) && defined(__ELF__)
// One clone per vector width, the widest the processor has chosen at load time; without FMA
// contraction (-ffp-contract=off) every clone gives the same bits.
#define PDAMP_LANE_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define PDAMP_LANE_CLONES
#endif
// One entry point per rolling model (GCC clones functions, not function templates), the
// history arrays restrict parameters of the clone itself.
#define PDAMP_CONTACT_LANES(name, model)                                                           \
    PDAMP_LANE_CLONES void name(const ContactParameters& p, ContactBatch& __restrict b,            \
                                Real* __restrict spring_x, Real* __restrict spring_y,              \
                                Real* __restrict spring_z, Real* __restrict last_overlap,          \
                                Real* __restrict sliding, Real* __restrict rolling_x,              \
                                Real* __restrict rolling_y, Real* __restrict rolling_z, Real dt) { \
        contact_lanes_body<model>(p, b, spring_x, spring_y, spring_z, last_overlap, sliding,       \
                                  rolling_x, rolling_y, rolling_z, dt);                            \
    }
PDAMP_CONTACT_LANES(contact_lanes, RollingModel::none)
PDAMP_CONTACT_LANES(cdt_contact_lanes, RollingModel::cdt)
PDAMP_CONTACT_LANES(epsd2_contact_lanes, RollingModel::epsd2)
#undef PDAMP_CONTACT_LANES

}  // namespace

void contact_forces(const ContactParameters& p, ContactBatch& batch,
                    const ContactHistoryWindow& history, Real dt) {
    const ContactHistoryWindow& h = history;
    if (p.rolling_model == RollingModel::cdt) {
        cdt_contact_lanes(p, batch, h.spring_x, h.spring_y, h.spring_z, h.overlap, h.sliding,
                          h.rolling_x, h.rolling_y, h.rolling_z, dt);
    } else if (p.rolling_model == RollingModel::epsd2) {
        epsd2_contact_lanes(p, batch, h.spring_x, h.spring_y, h.spring_z, h.overlap, h.sliding,
                            h.rolling_x, h.rolling_y, h.rolling_z, dt);
    } else {
        contact_lanes(p, batch, h.spring_x, h.spring_y, h.spring_z, h.overlap, h.sliding,
                      h.rolling_x, h.rolling_y, h.rolling_z, dt);
    }
}

}  // namespace pdamp
