#pragma once
// The contact law of Tsuji, Tanaka & Ishida (1992, Powder Technol. 71, 239) as DESIGN.md states
// it, split LAMMPS-style into a normal spring, a normal dashpot and a tangential part (spring,
// dashpot, Coulomb limit), each a small function, behind one contact_force() that the DEM
// contact loop calls per contact and per step.
//
//     ContactParameters p = make_contact_parameters(sphere_body(steel, 0.002),
//                                                   sphere_body(steel, 0.002),
//                                                   table.pair("steel", "steel"));
//     history.spring = rotate_into_tangent_plane(history.spring, normal);
//     ContactForce c = contact_force(p, {overlap, normal, relative_velocity}, history, dt);
//     force_a += c.force;  force_b -= c.force;
//     torque_a += (-r_a * normal).cross(c.tangential_force);
//     torque_b += (r_b * normal).cross(-c.tangential_force);
//     history = c.history;  ledger += c.energy;
//
// Conventions.
// - Two bodies a and b. The unit normal n points from b to a (for a wall: the wall's normal
//   towards the particle). The overlap is d = r_a + r_b - |x_a - x_b| > 0. The returned force
//   acts on a; b takes its opposite (Newton's third law, at the contact point).
// - The relative velocity is that of a's contact point seen from b's:
//   v = (v_a + w_a x (-r_a n)) - (v_b + w_b x (r_b n)). Its normal part gives the approach rate
//   d' = -n.v (> 0 while the bodies approach), its tangential part v_t = v + d' n.
// - Normal force f_N = k_N d^{3/2} + eta_N d', eta_N = alpha(e) sqrt(m* k_N) d^{1/4}, with m* the
//   effective mass 1/m* = 1/m_a + 1/m_b, i.e. the particle's own mass against a wall (infinite
//   m_b). With alpha(e) = sqrt(5) |ln e| / sqrt(ln^2 e + pi^2), this law returns the
//   restitution e exactly and independently of the impact speed (Antypov & Elliott 2011,
//   EPL 94, 50004; LIGGGHTS' `hertz` model has the same dashpot:
//   2 sqrt(5/6) beta sqrt(m* S_n) with S_n = 2 E* sqrt(R* d)). Tsuji's own alpha(e) curve was
//   computed for another mass convention (and a linear spring), so it is not used.
// - f_N is NOT clamped at zero: near the end of a contact the dashpot outweighs the vanishing
//   spring and f_N turns slightly attractive while the bodies separate. Clamping it (LIGGGHTS'
//   `limitForce on`) would raise the restitution well above e (e = 0.1 gives 0.25), so the
//   exact alpha(e) above holds only unclamped; LIGGGHTS' default is the same.
// - Tangential (Mindlin's no-slip form, as Tsuji): f_T = -k_T d^{1/2} s - c_T v_t, with the
//   spring (tangential displacement) s kept per contact, k_T = 8 G* sqrt(R*) and
//   c_T = alpha(e) sqrt(m* k_T) d^{1/4} (Tsuji's eta_t: same alpha, same m*). The spring is
//   advanced by v_t dt before the force is taken from it (LAMMPS `gran/hertz/history` order).
// - Coulomb limit with static and kinetic friction: a sticking contact starts to slide when
//   |f_T| > mu_s |f_N|; a sliding one slides on while the trial force reaches mu_k |f_N| and
//   sticks again when it falls below. While sliding f_T = mu_k |f_N| times the direction of
//   the trial force (spring + dashpot), and the spring is truncated so that it alone carries
//   that force: s = -f_T / (k_T d^{1/2}). In sustained sliding the trial force points against
//   v_t, so this is DESIGN.md's -mu_k |f_N| v_t/|v_t|; taking the trial force's direction keeps
//   it defined when v_t = 0. The sliding flag in the history is what keeps mu_k, not mu_s, in
//   force during sliding (without it a contact with mu_k < mu_s chatters between the two).
//
// Energy (per contact, per step; all in J). With the velocity v the law is given, the work the
// contact removes from the bodies' relative motion over the step is W = -(F.v) dt. The law
// splits it exactly:
//   W = [k_N d^{3/2} d' dt]                          (normal spring: dU_N to integrator order)
//     + normal_damping      = eta_N d'^2 dt                           >= 0
//     + [k_T d^{1/2} (|s_new|^2 - |s_old|^2) / 2]    (tangential spring at the current d)
//     + tangential_damping  = c_T |v_t|^2 dt + k_T d^{1/2} |v_t dt|^2 / 2 while sticking
//                             (the second term is what the implicit spring update removes) >= 0
//     + friction            = the rest while sliding                  >= 0
// and tangential_stiffening = k_T |s_old|^2 d' dt / (4 d^{1/2}) is the energy the spring
// gains from its stiffness k_T d^{1/2} growing with d at constant s (d(U_T) at constant s):
// the total-form Mindlin spring is not conservative, so this is neither work nor dissipation.
// With U = elastic_energy(...) = (2/5) k_N d^{5/2} + (1/2) k_T d^{1/2} |s|^2, an energy ledger
// closes as  kinetic + potential + sum(U) + sum(energy.loss()) = work of the walls, to the
// order of the integrator, when v is the velocity the integrator advances the positions with
// over the step (velocity Verlet: the half-step velocity v_{n+1/2} used for the forces at
// x_{n+1}).

#include <cmath>

#include "pdamp/config/materials.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/types.hpp"
#include "pdamp/dem/hertz.hpp"

namespace pdamp {

/// One body of a contact: elastic constants, radius (infinite: a flat wall) and mass (infinite:
/// a kinematic wall). youngs_modulus = infinite: a rigid body.
struct ContactBody {
    Real youngs_modulus = 0.0;
    Real poisson_ratio = 0.0;
    Real radius = 0.0;
    Real mass = 0.0;
};

/// A solid sphere of the material: mass = density (4/3) pi r^3.
[[nodiscard]] ContactBody sphere_body(const Material& material, Real radius);
/// A flat kinematic wall of the material (infinite radius and mass).
[[nodiscard]] ContactBody wall_body(const Material& material);
/// A flat, infinitely stiff kinematic wall.
[[nodiscard]] ContactBody rigid_wall_body();

/// The coefficients of one material pair, computed once (make_contact_parameters) and used for
/// every contact of the pair. Forces are f_N = normal_stiffness d^{3/2}
/// + normal_damping d^{1/4} d' and f_T = -tangential_stiffness d^{1/2} s
/// - tangential_damping d^{1/4} v_t.
struct ContactParameters {
    Real normal_stiffness = 0.0;      ///< k_N = (4/3) E* sqrt(R*), N/m^{3/2}
    Real normal_damping = 0.0;        ///< alpha sqrt(m* k_N), N s/m^{5/4}
    Real tangential_stiffness = 0.0;  ///< k_T = 8 G* sqrt(R*), N/m^{3/2}
    Real tangential_damping = 0.0;    ///< alpha sqrt(m* k_T), N s/m^{5/4}
    Real friction_static = 0.0;       ///< mu_s
    Real friction_kinetic = 0.0;      ///< mu_k <= mu_s
};

/// alpha(e) = sqrt(5) |ln e| / sqrt(ln^2 e + pi^2) (Antypov & Elliott 2011): the dashpot factor
/// for which the law above returns the restitution e, 0 < e <= 1.
[[nodiscard]] Real damping_factor(Real restitution);

/// The pair's coefficients from the two bodies and the pair's restitution and friction.
/// InputError for a non-positive modulus, radius or mass, two rigid bodies, two walls,
/// e outside (0, 1], negative friction or mu_k > mu_s.
[[nodiscard]] ContactParameters make_contact_parameters(const ContactBody& a, const ContactBody& b,
                                                        const ContactPair& pair);

/// The geometry and motion of one contact at the time the force is wanted (see the header
/// comment for the conventions).
struct ContactKinematics {
    Real overlap = 0.0;                     ///< d > 0, m
    Vec3 normal = Vec3::UnitZ();            ///< unit, from b towards a
    Vec3 relative_velocity = Vec3::Zero();  ///< contact point of a relative to b's, m/s
};

/// What a contact keeps from one step to the next; a new contact starts from the default.
struct ContactHistory {
    Vec3 spring = Vec3::Zero();  ///< tangential displacement s, m, in the tangent plane
    bool sliding = false;        ///< sliding at the last step (Coulomb limit mu_k, else mu_s)
};

/// Energy increments of one contact over one step, J (see the header comment).
struct ContactEnergy {
    Real normal_damping = 0.0;
    Real tangential_damping = 0.0;
    Real friction = 0.0;
    Real tangential_stiffening = 0.0;

    /// Energy removed from the motion and not stored: what an energy ledger books as lost.
    [[nodiscard]] Real loss() const {
        return normal_damping + tangential_damping + friction - tangential_stiffening;
    }
    ContactEnergy& operator+=(const ContactEnergy& other) {
        normal_damping += other.normal_damping;
        tangential_damping += other.tangential_damping;
        friction += other.friction;
        tangential_stiffening += other.tangential_stiffening;
        return *this;
    }
};

/// The tangential part alone.
struct TangentialForce {
    Vec3 force = Vec3::Zero();  ///< f_T on a, in the tangent plane
    ContactHistory history;     ///< spring and sliding state after the step
    Real damping_loss = 0.0;    ///< ContactEnergy::tangential_damping
    Real friction_loss = 0.0;   ///< ContactEnergy::friction
};

/// Everything contact_force() returns.
struct ContactForce {
    Vec3 force = Vec3::Zero();             ///< on a: normal_force n + tangential_force
    Real normal_force = 0.0;               ///< f_N, > 0 repulsive (may be < 0 at the end)
    Vec3 tangential_force = Vec3::Zero();  ///< f_T on a
    ContactHistory history;                ///< to keep for the next step
    ContactEnergy energy;                  ///< increments over this step
    Real elastic_energy = 0.0;             ///< U after the step, J
};

/// The stored spring s carried into the current tangent plane (normal n, unit) with its length
/// kept: the contact plane turns between steps, the spring must stay in it, and keeping |s|
/// keeps the stored force (a plain projection would bleed it away). A spring parallel to n
/// (only possible after a turn of 90 degrees in one step) comes back zero.
[[nodiscard]] inline Vec3 rotate_into_tangent_plane(const Vec3& spring, const Vec3& normal) {
    const Real length2 = spring.squaredNorm();
    const Vec3 projected = spring - spring.dot(normal) * normal;
    const Real projected2 = projected.squaredNorm();
    if (projected2 <= 0.0 || projected2 == length2) {
        return projected;
    }
    return projected * std::sqrt(length2 / projected2);
}

/// Hertz spring: k_N d^{3/2}, N.
[[nodiscard]] inline Real normal_spring_force(const ContactParameters& p, Real overlap) {
    return p.normal_stiffness * overlap * std::sqrt(overlap);
}

/// Tsuji's non-linear dashpot: alpha sqrt(m* k_N) d^{1/4} d', N (d' > 0 approaching).
[[nodiscard]] inline Real normal_damping_force(const ContactParameters& p, Real overlap,
                                               Real approach_rate) {
    return p.normal_damping * std::sqrt(std::sqrt(overlap)) * approach_rate;
}

/// Mindlin spring, dashpot and Coulomb limit over one step. `history.spring` must already lie
/// in the tangent plane (rotate_into_tangent_plane); `tangential_velocity` is v_t.
[[nodiscard]] inline TangentialForce tangential_force(const ContactParameters& p, Real overlap,
                                                      Real normal_force,
                                                      const Vec3& tangential_velocity,
                                                      const ContactHistory& history, Real dt) {
    const Real root_d = std::sqrt(overlap);
    const Real stiffness = p.tangential_stiffness * root_d;
    const Real damping = p.tangential_damping * std::sqrt(root_d);
    const Vec3 increment = tangential_velocity * dt;
    const Vec3 trial_spring = history.spring + increment;
    const Vec3 trial = -stiffness * trial_spring - damping * tangential_velocity;
    const Real trial_norm = trial.norm();
    const Real normal_magnitude = std::abs(normal_force);
    const Real limit =
        (history.sliding ? p.friction_kinetic : p.friction_static) * normal_magnitude;

    TangentialForce result;
    if (trial_norm <= limit) {
        result.force = trial;
        result.history = {trial_spring, false};
        result.damping_loss = damping * tangential_velocity.squaredNorm() * dt +
                              0.5 * stiffness * increment.squaredNorm();
        return result;
    }
    const Real slip = p.friction_kinetic * normal_magnitude;
    result.force = trial * (slip / trial_norm);
    result.history = {-result.force / stiffness, true};
    // What the force removed from the motion, less what the spring stored at the current d.
    result.friction_loss =
        -result.force.dot(increment) -
        0.5 * stiffness * (result.history.spring.squaredNorm() - history.spring.squaredNorm());
    return result;
}

/// U = (2/5) k_N d^{5/2} + (1/2) k_T d^{1/2} |s|^2, J.
[[nodiscard]] inline Real elastic_energy(const ContactParameters& p, Real overlap,
                                         const Vec3& spring) {
    const Real root_d = std::sqrt(overlap);
    return 0.4 * p.normal_stiffness * overlap * overlap * root_d +
           0.5 * p.tangential_stiffness * root_d * spring.squaredNorm();
}

/// The Tsuji contact force on a over one step of length dt (overlap > 0).
[[nodiscard]] inline ContactForce contact_force(const ContactParameters& p,
                                                const ContactKinematics& contact,
                                                const ContactHistory& history, Real dt) {
    PDAMP_ASSERT(contact.overlap > 0.0);
    const Real d = contact.overlap;
    const Vec3& n = contact.normal;
    const Real approach_rate = -n.dot(contact.relative_velocity);
    const Vec3 tangential_velocity = contact.relative_velocity + approach_rate * n;

    ContactForce result;
    const Real damping = normal_damping_force(p, d, approach_rate);
    result.normal_force = normal_spring_force(p, d) + damping;
    const TangentialForce tangential =
        tangential_force(p, d, result.normal_force, tangential_velocity, history, dt);
    result.tangential_force = tangential.force;
    result.force = result.normal_force * n + tangential.force;
    result.history = tangential.history;
    result.energy.normal_damping = damping * approach_rate * dt;
    result.energy.tangential_damping = tangential.damping_loss;
    result.energy.friction = tangential.friction_loss;
    result.energy.tangential_stiffening = 0.25 * p.tangential_stiffness *
                                          history.spring.squaredNorm() * approach_rate * dt /
                                          std::sqrt(d);
    result.elastic_energy = elastic_energy(p, d, result.history.spring);
    return result;
}

}  // namespace pdamp
