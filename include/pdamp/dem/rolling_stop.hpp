#pragma once
// A sphere rolling to a stop on a horizontal wall under gravity: the calibration of rolling
// resistance behind `pdamp contact --target floor`, and its analytic test.
//
//     RollingStop r{.sphere = steel, .floor = aluminium, .pair = table.pair("steel", "aluminium"),
//                   .radius = 0.002, .speed = 0.2};
//     RollingStopResult s = simulate_rolling_stop(r);
//
// The sphere starts resting on the floor (its static Hertz overlap under its weight) and rolling
// without slip at `speed` along +x: v = (V, 0, 0), w = (0, V/R, 0). It is integrated by a
// DemWorld (the particle-wall pass, the law with its rolling resistance) until its velocity
// along x first turns non-positive. With CDT, rolling without slip, the resisting torque
// mu_r R N (N = m g) against the inertia about the contact point (7/5) m R^2 gives a constant
// deceleration (5/7) mu_r g: the sphere stops after V / ((5/7) mu_r g) and
// d = 7 V^2 / (10 mu_r g). EPSD2's spring is mobilised after turning mu_r N / (k_T d^{1/2} R)
// and then acts as CDT, so where that angle is small against the roll's it gives the same stop.

#include "pdamp/config/materials.hpp"
#include "pdamp/core/types.hpp"

namespace pdamp {

struct RollingStop {
    Material sphere;
    Material floor;
    ContactPair pair;   ///< restitution, friction, rolling friction and model (not none)
    Real radius = 0.0;  ///< m
    Real speed = 0.0;   ///< initial rolling speed, m/s (> 0)
    Real dt = 0.0;      ///< s; 0: a 40th of the fastest period of the resting contact
};

struct RollingStopResult {
    Real stop_distance_m = 0.0;  ///< travelled along x until v_x first reaches 0
    Real stop_time_s = 0.0;
    Real dt_s = 0.0;
    Index steps = 0;
    /// CDT's analytic values, 7 V^2 / (10 mu_r g) and V / ((5/7) mu_r g).
    Real cdt_stop_distance_m = 0.0;
    Real cdt_stop_time_s = 0.0;
    Real kinetic_energy_before_j = 0.0;
    Real kinetic_energy_after_j = 0.0;
    Real rolling_loss_j = 0.0;     ///< the rolling torque's work, EnergyLedger::rolling
    Real energy_residual_j = 0.0;  ///< the world's ledger residual at the stop
};

/// InputError for a non-positive radius or speed, a rolling model of none or mu_r <= 0;
/// RunError if the sphere has not stopped after three times CDT's stop time.
[[nodiscard]] RollingStopResult simulate_rolling_stop(const RollingStop& rolling);

}  // namespace pdamp
