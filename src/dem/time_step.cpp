#include "pdamp/dem/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>

#include "pdamp/core/error.hpp"

namespace pdamp {

HertzPair hertz_pair(const ContactBody& a, const ContactBody& b, Real restitution) {
    return {effective_mass(a.mass, b.mass), effective_radius(a.radius, b.radius),
            effective_modulus(a.youngs_modulus, a.poisson_ratio, b.youngs_modulus, b.poisson_ratio),
            restitution};
}

Real steps_per_contact(Real restitution) {
    return std::ceil(30.0 + 120.0 * damping_factor(restitution));
}

namespace {

void check_pairs(std::span<const HertzPair> pairs, Real speed) {
    if (pairs.empty()) {
        throw InputError("no contact pairs to choose a time step from");
    }
    if (!(speed > 0.0)) {
        throw InputError(
            fmt::format("the largest expected impact speed {} m/s must be positive", speed));
    }
}

Real contact_time(const HertzPair& pair, Real speed) {
    return hertz_contact_time(pair.effective_mass, pair.effective_radius, pair.effective_modulus,
                              speed);
}

}  // namespace

Real shortest_contact_time(std::span<const HertzPair> pairs, Real speed) {
    check_pairs(pairs, speed);
    Real shortest = std::numeric_limits<Real>::infinity();
    for (const HertzPair& pair : pairs) {
        shortest = std::min(shortest, contact_time(pair, speed));
    }
    return shortest;
}

Real automatic_time_step(std::span<const HertzPair> pairs, Real speed) {
    check_pairs(pairs, speed);
    Real dt = std::numeric_limits<Real>::infinity();
    for (const HertzPair& pair : pairs) {
        dt = std::min(dt, contact_time(pair, speed) / steps_per_contact(pair.restitution));
    }
    return dt;
}

Real largest_time_step(std::span<const HertzPair> pairs, Real speed) {
    return shortest_contact_time(pairs, speed) / min_steps_per_contact;
}

Real checked_time_step(Real dt, std::span<const HertzPair> pairs, Real speed) {
    const Real contact = shortest_contact_time(pairs, speed);
    const Real limit = contact / min_steps_per_contact;
    if (!(dt > 0.0 && dt <= limit)) {
        throw InputError(fmt::format(
            "time step {:.4g} s is {}: the shortest contact lasts {:.4g} s at {:.4g} m/s, so dt "
            "must be at most {:.4g} s ({} steps a contact); the automatic step is {:.4g} s",
            dt, dt > 0.0 ? "too large" : "not positive", contact, speed, limit,
            min_steps_per_contact, automatic_time_step(pairs, speed)));
    }
    return dt;
}

}  // namespace pdamp
