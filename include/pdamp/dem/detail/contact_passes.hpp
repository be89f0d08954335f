#pragma once
// The DEM's two contact passes, internal to the dem module (DemWorld::compute_forces calls
// them): particle-particle over the contact list (src/dem/detail/pair_pass.cpp) and
// particle-wall over the wall candidates (src/dem/detail/wall_pass.cpp). Each goes over its
// list in windows of consecutive entries of one parameter set, and each window in four stages:
//
//   gather   the entries' kinematics into the batch's lanes: normal, overlap, whether they
//            touch, the contact points' relative velocities (a contact that ended books what
//            its springs held as lost)
//   law      contact_forces() over the lanes, the histories read and written in place in the
//            list's arrays
//   lanes    what the scatter needs besides the force, in SIMD lanes: the torques, a wall
//            contact's moment on the container
//   scatter  forces and torques onto the particles (and the container's wrench), energies and
//            counts into the pass's totals, in list order
//
// Every sum runs in list order, one contact at a time, so a pass gives the same bits as one
// contact at a time would (and the same whatever the windows).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "pdamp/core/types.hpp"
#include "pdamp/dem/contact_law.hpp"
#include "pdamp/dem/container.hpp"
#include "pdamp/dem/pair_contacts.hpp"
#include "pdamp/dem/rigid_motion.hpp"
#include "pdamp/dem/wall_candidates.hpp"

namespace pdamp::detail {

/// The passes' scratch: a batch for the law and, per lane, what the stages after it need. One
/// object, so that the compiler sees every array apart from the others and runs those stages
/// over the lanes in SIMD registers.
struct ContactScratch {
    static constexpr std::size_t capacity = ContactBatch::capacity;
    ContactBatch batch;
    std::int32_t first[capacity];  ///< a wall contact's particle
    Real overlap_ratio[capacity];  ///< a wall contact's overlap over its particle's radius
    // A wall contact's wall point relative to the container frame's origin (world axes) and
    // the wall's velocity there at the end of the step (set only while the container moves).
    Real point[3][capacity], wall_velocity[3][capacity];
    // Results besides the force: torque on i (or the wall contact's particle) and on j, and
    // a wall contact's moment on the container.
    Real torque_a[3][capacity], torque_b[3][capacity], moment[3][capacity];
};

/// What the passes read of the particles (world frame, index order): the positions, the
/// velocities the positions drifted with, v_{n+1/2}, and those predicted a half kick on, u
/// (contact_law.hpp, "Which velocity"); of the spins the arms r w_{n+1/2} and r u_w (a contact
/// point at arm -r n moves by w x (-r n) = n x (r w)); the radii and species.
struct ParticleMotion {
    const Vec3* position;
    const Vec3* velocity;
    const Vec3* predicted_velocity;
    const Vec3* spin_arm;
    const Vec3* predicted_spin_arm;
    const Real* radius;
    const std::int32_t* species;
};

/// Where the passes add the contact forces and torques.
struct ParticleLoads {
    Vec3* force;
    Vec3* torque;
};

/// What a pass books, summed over its contacts in list order.
struct PassTotals {
    ContactEnergy energy;
    Real separation = 0.0;         ///< the springs' energy of contacts that ended, J
    Real wall_work = 0.0;          ///< F . v_wall(t_{n+1}) dt over the wall contacts, J
    Index contacts = 0;            ///< touching now
    Real max_overlap_ratio = 0.0;  ///< largest overlap over R* (a wall's: over the radius)
    /// The shortest Hertz contact time of the contacts that began this step, at the approach
    /// speed they began with, s (infinite: none began).
    Real shortest_contact_time = std::numeric_limits<Real>::infinity();
    Wrench wrench;  ///< the wall contacts' reaction on the container
};

/// Hertz's elastic contact time of a contact of `p` that begins at `approach_speed` (> 0), s.
[[nodiscard]] inline Real contact_time_at(const ContactParameters& p, Real approach_speed) {
    return p.contact_time_at_unit_speed * std::pow(approach_speed, -0.2);
}

/// The container as the wall pass sees it: its cavity, and its motion at the end of the step
/// (now) and at its start (before).
struct ContainerState {
    const ContainerGeometry& geometry;
    const RigidMotion& now;
    const RigidMotion& before;
};

/// The particle-particle contacts: pair (i, j) of kind k has parameters[k].
[[nodiscard]] PassTotals pair_pass(PairContacts& list,
                                   std::span<const ContactParameters> parameters,
                                   const ParticleMotion& particles, const ParticleLoads& loads,
                                   ContactScratch& scratch, Real dt);

/// The particle-wall contacts: particle k's with any wall have wall_parameters[species[k]].
[[nodiscard]] PassTotals wall_pass(WallCandidates& walls, const ContainerState& container,
                                   std::span<const ContactParameters> wall_parameters,
                                   const ParticleMotion& particles, const ParticleLoads& loads,
                                   ContactScratch& scratch, Real dt);

}  // namespace pdamp::detail
