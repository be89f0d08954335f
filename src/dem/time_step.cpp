#include "pdamp/dem/time_step.hpp"

#include <algorithm>
#include <limits>

#include <fmt/core.h>

#include "pdamp/core/error.hpp"

namespace pdamp {

HertzPair hertz_pair(const ContactBody& a, const ContactBody& b) {
    return {
        effective_mass(a.mass, b.mass), effective_radius(a.radius, b.radius),
        effective_modulus(a.youngs_modulus, a.poisson_ratio, b.youngs_modulus, b.poisson_ratio)};
}

Real shortest_contact_time(std::span<const HertzPair> pairs, Real speed) {
    if (pairs.empty()) {
        throw InputError("no contact pairs to choose a time step from");
    }
    if (!(speed > 0.0)) {
        throw InputError(
            fmt::format("the largest expected impact speed {} m/s must be positive", speed));
    }
    Real shortest = std::numeric_limits<Real>::infinity();
    for (const HertzPair& pair : pairs) {
        shortest = std::min(shortest, hertz_contact_time(pair.effective_mass, pair.effective_radius,
                                                         pair.effective_modulus, speed));
    }
    return shortest;
}

Real automatic_time_step(Real shortest_contact_time) {
    return shortest_contact_time / steps_per_contact;
}

Real largest_time_step(Real shortest_contact_time) {
    return shortest_contact_time / min_steps_per_contact;
}

Real checked_time_step(Real dt, Real shortest_contact_time) {
    const Real limit = largest_time_step(shortest_contact_time);
    if (!(dt > 0.0 && dt <= limit)) {
        throw InputError(fmt::format(
            "time step {:.4g} s is {}: the shortest contact ({:.4g} s at the largest expected "
            "speed) needs dt <= {:.4g} s ({} steps a contact); the automatic step is {:.4g} s",
            dt, dt > 0.0 ? "too large" : "not positive", shortest_contact_time, limit,
            min_steps_per_contact, automatic_time_step(shortest_contact_time)));
    }
    return dt;
}

}  // namespace pdamp
