#include "pdamp/dem/settle.hpp"

#include <cmath>

#include "pdamp/core/error.hpp"

namespace pdamp {

Real kinetic_ratio(const DemWorld& world) {
    const Particles& p = world.particles();
    if (p.empty()) {
        return 0.0;
    }
    Real kinetic = 0.0;
    Real mass = 0.0;
    Real diameter = 0.0;
    for (Index k = 0; k < p.size(); ++k) {
        kinetic += 0.5 * p.mass[k] * p.velocity[k].squaredNorm() +
                   0.5 * p.inertia[k] * p.angular_velocity[k].squaredNorm();
        mass += p.mass[k];
        diameter += 2.0 * p.radius[k];
    }
    const auto n = static_cast<Real>(p.size());
    const Real g = world.options().gravity.norm();
    const Real scale = n * (mass / n) * g * (diameter / n);
    return scale > 0.0 ? kinetic / scale : 0.0;
}

SettleResult settle(DemWorld& world, const SettleOptions& options) {
    PDAMP_VERIFY(options.dt > 0.0 && options.max_time > 0.0,
                 "settling: the time step and the settling time must be positive");
    const auto check_every =
        std::max<Index>(1, static_cast<Index>(std::llround(options.check_interval / options.dt)));
    const auto max_steps =
        std::max<Index>(1, static_cast<Index>(std::ceil(options.max_time / options.dt - 1e-9)));
    SettleResult result;
    for (Index s = 1; s <= max_steps; ++s) {
        world.step(options.dt);
        if (s % check_every == 0 || s == max_steps) {
            result.kinetic_ratio = kinetic_ratio(world);
            if (static_cast<Real>(s) * options.dt >= options.min_time &&
                result.kinetic_ratio < options.kinetic_fraction) {
                result.at_rest = true;
                result.steps = s;
                break;
            }
        }
        result.steps = s;
    }
    result.time = static_cast<Real>(result.steps) * options.dt;
    return result;
}

}  // namespace pdamp
