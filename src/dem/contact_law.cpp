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

namespace {

// Eigen's order for a Vec3's dot product and squared norm, so that the lanes match the Vec3
// code of contact_force() bit for bit.
inline Real dot3(Real ax, Real ay, Real az, Real bx, Real by, Real bz) {
    return (ax * bx + ay * by) + az * bz;
}

// One straight-line body per lane, no branch: every select is a blend, so the compiler runs
// the loop in SIMD registers. The operations and their order are those of
// rotate_into_tangent_plane(), contact_force() and tangential_force() (the test compares).
// The history arrays come as restrict parameters: GCC does not trust restrict pointers copied
// from a struct, and without them vectorises the loop only behind run-time overlap checks, a
// limited number of which it will emit.
#if defined(__GNUC__) && defined(__x86_64__) && defined(__ELF__)
// One clone per vector width, the widest the processor has chosen at load time; without FMA
// contraction (-ffp-contract=off) every clone gives the same bits.
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void contact_lanes(const ContactParameters& p, ContactBatch& __restrict b,
                   Real* __restrict spring_x, Real* __restrict spring_y,
                   Real* __restrict spring_z, Real* __restrict last_overlap,
                   Real* __restrict sliding, Real dt) {
    const Real k_n = p.normal_stiffness;
    const Real c_n = p.normal_damping;
    const Real k_t = p.tangential_stiffness;
    const Real c_t = p.tangential_damping;
    const Real mu_s = p.friction_static;
    const Real mu_k = p.friction_kinetic;
    const std::size_t count = b.size;
    for (std::size_t k = 0; k < count; ++k) {
        const Real d = b.overlap[k];
        const Real nx = b.normal_x[k];
        const Real ny = b.normal_y[k];
        const Real nz = b.normal_z[k];
        const Real vx = b.velocity_x[k];
        const Real vy = b.velocity_y[k];
        const Real vz = b.velocity_z[k];

        // rotate_into_tangent_plane
        Real sx = spring_x[k];
        Real sy = spring_y[k];
        Real sz = spring_z[k];
        const Real length2 = dot3(sx, sy, sz, sx, sy, sz);
        const Real along = dot3(sx, sy, sz, nx, ny, nz);
        sx = sx - along * nx;
        sy = sy - along * ny;
        sz = sz - along * nz;
        const Real projected2 = dot3(sx, sy, sz, sx, sy, sz);
        const bool keep = (projected2 <= 0.0) | (projected2 == length2);
        const Real stretch = std::sqrt(length2 / (keep ? 1.0 : projected2));
        sx = keep ? sx : sx * stretch;
        sy = keep ? sy : sy * stretch;
        sz = keep ? sz : sz * stretch;

        // contact_force
        const Real ux = vx + b.correction_x[k];
        const Real uy = vy + b.correction_y[k];
        const Real uz = vz + b.correction_z[k];
        const Real approach_rate = -dot3(nx, ny, nz, ux, uy, uz);
        const Real normal_v = dot3(nx, ny, nz, vx, vy, vz);
        const Real drift_x = vx - normal_v * nx;
        const Real drift_y = vy - normal_v * ny;
        const Real drift_z = vz - normal_v * nz;
        const Real damp_x = ux + approach_rate * nx;
        const Real damp_y = uy + approach_rate * ny;
        const Real damp_z = uz + approach_rate * nz;
        const Real root_d = std::sqrt(d);
        const Real quarter_d = std::sqrt(root_d);
        const Real normal_damping = c_n * quarter_d * approach_rate;
        const Real normal_force = k_n * d * root_d + normal_damping;

        // tangential_force
        const Real stiffness = k_t * root_d;
        const Real damping = c_t * quarter_d;
        const Real trial_sx = sx + drift_x * dt;
        const Real trial_sy = sy + drift_y * dt;
        const Real trial_sz = sz + drift_z * dt;
        const Real trial_x = -stiffness * trial_sx - damping * damp_x;
        const Real trial_y = -stiffness * trial_sy - damping * damp_y;
        const Real trial_z = -stiffness * trial_sz - damping * damp_z;
        const Real trial2 = dot3(trial_x, trial_y, trial_z, trial_x, trial_y, trial_z);
        const Real normal_magnitude = std::abs(normal_force);
        const Real limit = (sliding[k] != 0.0 ? mu_k : mu_s) * normal_magnitude;
        const Real stiffening = 0.5 * k_t * (root_d - std::sqrt(last_overlap[k])) *
                                dot3(sx, sy, sz, trial_sx, trial_sy, trial_sz);
        const bool sticks = trial2 <= limit * limit;
        // Sliding: the Coulomb force along the trial force, the spring shortened to carry it.
        const Real slip = mu_k * normal_magnitude;
        const Real cap = slip / std::sqrt(sticks ? 1.0 : trial2);
        const Real spring_force =
            stiffness * std::sqrt(dot3(trial_sx, trial_sy, trial_sz, trial_sx, trial_sy, trial_sz));
        const bool shorten = spring_force > slip;
        const Real shrink = slip / (shorten ? spring_force : 1.0);
        const Real slid_x = shorten ? trial_sx * shrink : trial_sx;
        const Real slid_y = shorten ? trial_sy * shrink : trial_sy;
        const Real slid_z = shorten ? trial_sz * shrink : trial_sz;
        const Real coulomb_x = trial_x * cap;
        const Real coulomb_y = trial_y * cap;
        const Real coulomb_z = trial_z * cap;
        const Real friction = 0.5 * stiffness *
                                  dot3(trial_sx - slid_x, trial_sy - slid_y, trial_sz - slid_z,
                                       sx + slid_x, sy + slid_y, sz + slid_z) -
                              dot3(coulomb_x + stiffness * slid_x, coulomb_y + stiffness * slid_y,
                                   coulomb_z + stiffness * slid_z, damp_x, damp_y, damp_z) *
                                  dt;
        const Real tx = sticks ? trial_x : coulomb_x;
        const Real ty = sticks ? trial_y : coulomb_y;
        const Real tz = sticks ? trial_z : coulomb_z;

        const bool touches = b.touching[k] != 0.0;
        spring_x[k] = touches ? (sticks ? trial_sx : slid_x) : 0.0;
        spring_y[k] = touches ? (sticks ? trial_sy : slid_y) : 0.0;
        spring_z[k] = touches ? (sticks ? trial_sz : slid_z) : 0.0;
        last_overlap[k] = touches ? d : 0.0;
        sliding[k] = touches & !sticks ? 1.0 : 0.0;  // no branch
        b.tangential_x[k] = tx;
        b.tangential_y[k] = ty;
        b.tangential_z[k] = tz;
        b.force_x[k] = normal_force * nx + tx;
        b.force_y[k] = normal_force * ny + ty;
        b.force_z[k] = normal_force * nz + tz;
        b.normal_damping[k] = normal_damping * approach_rate * dt;
        const Real dashpot = damping * dot3(damp_x, damp_y, damp_z, damp_x, damp_y, damp_z) * dt;
        b.tangential_damping[k] = sticks ? dashpot : 0.0;
        b.friction[k] = sticks ? 0.0 : friction;
        b.stiffening[k] = stiffening;
    }
}

}  // namespace

void contact_forces(const ContactParameters& p, ContactBatch& batch,
                    const ContactHistoryWindow& history, Real dt) {
    contact_lanes(p, batch, history.spring_x, history.spring_y, history.spring_z, history.overlap,
                  history.sliding, dt);
}

}  // namespace pdamp
