#pragma once
// One collision of a sphere with another sphere or a flat wall, integrated with the contact law
// of contact_law.hpp and velocity Verlet: the calibration behind `pdamp contact` and the tests
// of the law against Hertz theory and the oblique-impact regimes (Maw, Barber & Fawcett 1976).
//
//     BinaryCollision c;
//     c.body = sphere_body(steel, 0.002);
//     c.other = rigid_wall_body();
//     c.pair = {0.9, 0.3, 0.3};
//     c.speed = 1.0;
//     c.angle = 30.0 * pi / 180.0;
//     BinaryCollisionResult r = simulate_binary_collision(c);
//
// Frame: the normal n = +z points from the other body (b) to the sphere (a); the plane of
// impact is x-z, and a arrives with velocity speed (sin(angle), 0, -cos(angle)) relative to b,
// which is at rest and not spinning. The spin of a is about the axis n x t = +y, with t = +x
// the incident tangential direction: a positive spin of speed sin(angle) / r_a is rolling, its
// contact point then has no tangential velocity. A sphere b is free (it recoils and spins); a
// wall (infinite radius and mass) does not move. Both spheres are solid: I = (2/5) m r^2.
//
// The bodies start touching (d = 0 at t = 0); each step kicks, drifts, evaluates the contact
// with the predicted full-step velocity (contact_law.hpp, "Which velocity to pass") and kicks,
// until the overlap is gone. The contact time ends where the overlap, interpolated linearly
// between the last two steps, reaches zero.

#include "pdamp/config/materials.hpp"
#include "pdamp/core/types.hpp"
#include "pdamp/dem/contact_law.hpp"

namespace pdamp {

struct BinaryCollision {
    ContactBody body;   ///< sphere a
    ContactBody other;  ///< sphere b, or a wall (infinite radius and mass)
    ContactPair pair;   ///< restitution and friction of the pair
    Real speed = 0.0;   ///< of a relative to b at first touch, m/s (> 0)
    Real angle = 0.0;   ///< of that velocity from the normal, rad, in [0, pi/2)
    Real spin = 0.0;    ///< a's initial angular velocity about n x t, rad/s
    Real dt = 0.0;      ///< time step, s; 0: automatic_time_step of the pair (time_step.hpp)
};

struct BinaryCollisionResult {
    Real dt = 0.0;  ///< s
    Index steps = 0;
    Real contact_time = 0.0;      ///< s
    Real max_overlap = 0.0;       ///< m
    Real max_normal_force = 0.0;  ///< N
    /// -v_n' / v_n of the relative velocity of the centres.
    Real restitution_normal = 0.0;
    /// -u_t' / u_t of the contact points' relative tangential velocity (Foerster et al. 1994,
    /// Phys. Fluids 6, 1108): -1 for a smooth contact, 0 for rolling at separation, > 0 when
    /// the tangential compliance reverses it. NaN when u_t = 0 at the start.
    Real restitution_tangential = 0.0;
    Real rebound_speed = 0.0;  ///< |relative velocity of the centres| after, m/s
    /// Angle of that velocity from the normal, rad; positive on the side of t.
    Real rebound_angle = 0.0;
    Real rebound_spin = 0.0;           ///< a's angular velocity about n x t after, rad/s
    Real other_rebound_spin = 0.0;     ///< b's (0 for a wall), rad/s
    Real kinetic_energy_before = 0.0;  ///< both bodies, translation and rotation, J
    Real kinetic_energy_after = 0.0;   ///< J
    ContactEnergy energy;              ///< contact_force()'s increments summed over the contact
    /// The elastic energy of the contact's last step, lost when it breaks, J. The balance is
    /// kinetic_energy_before = kinetic_energy_after + energy.loss() + separation_loss, to the
    /// integrator's order.
    Real separation_loss = 0.0;
};

/// Integrates the collision. InputError for bad bodies or pair (make_contact_parameters), a
/// non-positive speed, an angle outside [0, 90) degrees, or a given dt over
/// largest_time_step; RunError if the bodies have not separated after 100 contact times.
[[nodiscard]] BinaryCollisionResult simulate_binary_collision(const BinaryCollision& collision);

}  // namespace pdamp
