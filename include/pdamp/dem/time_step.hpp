#pragma once
// The DEM time step from the Hertz contact time (DESIGN.md, "DEM"):
//
//     std::vector<HertzPair> pairs = {hertz_pair(particle, particle), hertz_pair(particle, wall)};
//     Real tc = shortest_contact_time(pairs, largest_speed);
//     Real dt = config_dt > 0 ? checked_time_step(config_dt, tc) : automatic_time_step(tc);
//
// The automatic step resolves the shortest contact at the largest expected speed with
// steps_per_contact steps. A given step is accepted up to tc / min_steps_per_contact: below
// about 10 steps a contact the velocity-Verlet collision loses its restitution accuracy
// (measured: see tests/unit/dem/test_time_step.cpp), long before the integrator's stability
// limit for the Hertz spring at peak force (about tc / 2) is reached.

#include <span>

#include "pdamp/core/types.hpp"
#include "pdamp/dem/contact_law.hpp"

namespace pdamp {

/// Steps a contact of the automatic time step.
inline constexpr Real steps_per_contact = 50.0;
/// The fewest steps a contact a given time step may leave.
inline constexpr Real min_steps_per_contact = 10.0;

/// The effective properties of one material pair that set its contact time.
struct HertzPair {
    Real effective_mass = 0.0;     ///< m*, kg
    Real effective_radius = 0.0;   ///< R*, m
    Real effective_modulus = 0.0;  ///< E*, Pa
};

/// The pair of bodies a and b (contact_law.hpp).
[[nodiscard]] HertzPair hertz_pair(const ContactBody& a, const ContactBody& b);

/// The Hertz contact time of the stiffest, lightest pair at `speed` (> 0), s.
[[nodiscard]] Real shortest_contact_time(std::span<const HertzPair> pairs, Real speed);

/// tc / steps_per_contact.
[[nodiscard]] Real automatic_time_step(Real shortest_contact_time);

/// The largest time step accepted: tc / min_steps_per_contact.
[[nodiscard]] Real largest_time_step(Real shortest_contact_time);

/// `dt` when 0 < dt <= largest_time_step(tc); InputError otherwise, naming the limit and the
/// automatic step.
[[nodiscard]] Real checked_time_step(Real dt, Real shortest_contact_time);

}  // namespace pdamp
