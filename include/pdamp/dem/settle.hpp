#pragma once
// Settling a filled container under gravity until the bed is at rest.
//
//     SettleResult r = settle(world, {.dt = dt, .max_time = config.time.settle_time});
//
// At rest means: the particles' kinetic energy (translational + rotational) is below
// kinetic_fraction x N m g d, with m, d the mean particle mass and diameter, i.e. on average
// each particle holds less than that fraction of the energy of lifting it by its own diameter.
// The default 1e-6 corresponds to a typical speed of about sqrt(2e-6 g d) = 0.9 mm/s for 4 mm
// spheres. Checked every check_interval; the run stops at max_time whatever the energy.

#include "pdamp/core/types.hpp"
#include "pdamp/dem/world.hpp"

namespace pdamp {

struct SettleOptions {
    Real dt = 0.0;                 ///< step, s (> 0)
    Real max_time = 0.0;           ///< longest settling time, s (> 0)
    Real kinetic_fraction = 1e-6;  ///< of N m g d
    Real min_time = 0.0;           ///< never stop earlier, s
    Real check_interval = 1e-4;    ///< s
};

struct SettleResult {
    Real time = 0.0;  ///< simulated settling time, s
    Index steps = 0;
    Real kinetic_ratio = 0;  ///< final kinetic energy over N m g d
    bool at_rest = false;    ///< false: stopped by max_time
};

/// Steps the world (its walls as they are: normally the rigid container at rest) until at rest
/// or max_time. InternalError for a non-positive dt or max_time.
[[nodiscard]] SettleResult settle(DemWorld& world, const SettleOptions& options);

/// The world's particle kinetic energy over N m g d (see above); 0 without particles.
[[nodiscard]] Real kinetic_ratio(const DemWorld& world);

}  // namespace pdamp
