// The virtual shaker (sim/shaker.hpp) against what a bed on a shaker must do: ride with the
// container below Gamma = 1 (its apparent mass is its mass), dissipate per cycle what the DEM's
// ledger books, and, for one nearly perfectly inelastic ball, follow the inelastic bouncing
// ball model, computed here independently from its takeoff and landing phases.

#include <cmath>
#include <complex>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/core/constants.hpp"
#include "pdamp/dem/contact_law.hpp"
#include "pdamp/dem/fill.hpp"
#include "pdamp/dem/settle.hpp"
#include "pdamp/dem/time_step.hpp"
#include "pdamp/dem/world.hpp"
#include "pdamp/sim/shaker.hpp"

namespace pdamp {
namespace {

constexpr Real radius = 0.002;

MaterialTable materials(Real restitution) {
    MaterialTable t;
    t.add_material({"steel", 7850.0, 210e9, 0.30});
    t.add_material({"aluminium", 2700.0, 70e9, 0.33});
    for (const char* other : {"steel", "aluminium"}) {
        t.set_restitution("steel", other, restitution);
        t.set_friction_static("steel", other, 0.3);
        t.set_friction_kinetic("steel", other, 0.3);
    }
    return t;
}

/// The automatic DEM step for steel spheres against each other and aluminium at `speed`.
Real time_step(const MaterialTable& t, Real speed) {
    const ContactBody sphere = sphere_body(t.material("steel"), radius);
    const std::vector<HertzPair> pairs{
        hertz_pair(sphere, sphere, t.pair("steel", "steel").restitution),
        hertz_pair(sphere, wall_body(t.material("aluminium")),
                   t.pair("steel", "aluminium").restitution)};
    return automatic_time_step(pairs, speed);
}

/// 30 spheres settled in a 20 mm x 20 mm box 8.5 mm high (e = 0.5), settled once for the
/// tests that shake it.
const DemWorld& settled_bed() {
    static const DemWorld bed = [] {
        DemWorld world(materials(0.5), ContainerGeometry::box(0.02, 0.02, 0.0085), "aluminium");
        world.fill(30, radius, "steel", 7);
        (void)settle(world,
                     {.dt = time_step(materials(0.5), 1.0), .max_time = 0.3, .min_time = 0.02});
        return world;
    }();
    return bed;
}

/// The inelastic bouncing ball's apparent mass M* / m and the share of a cycle it flies.
struct BouncingBall {
    std::complex<Real> apparent_mass;
    Real flight_fraction = 0.0;
    Real landing_speed = 0.0;  ///< relative to the plate, in A w
};

/// The inelastic bouncing ball (a ball that sticks where it lands, e = 0) on a plate at
/// z = A sin(phi), phi = w t, in its period-one orbit: it takes off where the plate's
/// deceleration reaches g, sin(phi_d) = 1 / Gamma, flies ballistically, lands and rides with
/// the plate until the next takeoff. Returns M* / m = i F_1 / (m A w^2) (sim/shaker.hpp's
/// convention) of the force the plate exerts on it: m (a + g) while riding, nothing in flight
/// and the landing impulse m (v_plate - v_ball).
BouncingBall bouncing_ball(Real gamma) {
    const Real takeoff = std::asin(1.0 / gamma);
    // Heights in A, velocities in A w: the ball's height above the plate tau after takeoff.
    const auto gap = [&](Real tau) {
        return std::sin(takeoff) + std::cos(takeoff) * tau - tau * tau / (2.0 * gamma) -
               std::sin(takeoff + tau);
    };
    Real lo = 1e-3, hi = lo;
    while (gap(hi + 1e-3) > 0.0) {
        hi += 1e-3;
    }
    lo = hi;
    hi += 1e-3;
    for (int i = 0; i < 100; ++i) {
        const Real mid = 0.5 * (lo + hi);
        (gap(mid) > 0.0 ? lo : hi) = mid;
    }
    const Real flight = 0.5 * (lo + hi);
    const Real landing = takeoff + flight;
    EXPECT_LT(flight, 2.0 * pi) << "not a period-one orbit at Gamma " << gamma;
    EXPECT_LE(std::sin(landing), 1.0 / gamma) << "the ball cannot stick at Gamma " << gamma;
    const Real relative_speed = std::cos(landing) - (std::cos(takeoff) - flight / gamma);
    // (2 / T) int F e^{i w t} dt over one period, in m A w^2: the ride by Simpson's rule, the
    // landing impulse at its phase.
    std::complex<Real> f1 = relative_speed * std::polar(1.0, landing);
    const int intervals = 20000;
    const Real h = (takeoff + 2.0 * pi - landing) / intervals;
    for (int k = 0; k <= intervals; ++k) {
        const Real phi = landing + k * h;
        const Real weight = (k == 0 || k == intervals) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
        f1 += weight * h / 3.0 * (1.0 / gamma - std::sin(phi)) * std::polar(1.0, phi);
    }
    f1 /= pi;
    return {std::complex<Real>(0.0, 1.0) * f1, flight / (2.0 * pi), relative_speed};
}

TEST(Shaker, BallRestingOnTheFloorHasItsOwnMassBelowGammaOne) {
    const MaterialTable t = materials(0.5);
    DemWorld world(t, ContainerGeometry::box(0.02, 0.02, 0.01), "aluminium");
    world.add_particle(Vec3(0.0, 0.0, -0.005 + radius), radius, "steel");
    (void)settle(world, {.dt = time_step(t, 1.0), .max_time = 0.05, .min_time = 0.01});
    const Real mass = world.particles().mass[0];
    const ShakeMeasurement m = shake(world, {.frequency_hz = 50.0, .gamma = 0.5},
                                     {.cycles = 5, .discard_cycles = 2, .max_dt_s = 2e-6});
    // On its Hertz contact (some 10 kHz) the ball follows a 50 Hz drive quasi-statically.
    EXPECT_NEAR(m.apparent_mass_kg.real() / mass, 1.0, 1e-3);
    EXPECT_LT(std::abs(m.apparent_mass_kg.imag()) / mass, 1e-3);
    EXPECT_EQ(m.flight_fraction, 0.0);
    EXPECT_EQ(m.steps_per_cycle, 10000);
}

TEST(Shaker, SettledBedRidesWithTheContainerBelowGammaOne) {
    const MaterialTable t = materials(0.5);
    for (const Real gamma : {0.3, 0.8}) {
        DemWorld world = settled_bed();
        const ShakeMeasurement m =
            shake(world, {.frequency_hz = 60.0, .gamma = gamma},
                  {.cycles = 10, .discard_cycles = 3, .max_dt_s = time_step(t, 1.0)});
        EXPECT_NEAR(m.apparent_mass_kg.real() / m.particle_mass_kg, 1.0, 0.02) << gamma;
        EXPECT_LT(m.apparent_mass_kg.imag() / m.particle_mass_kg, 0.02) << gamma;
        EXPECT_LT(m.flight_fraction, 0.01) << gamma;
    }
}

TEST(Shaker, DriveWorkPerCycleIsTheLedgersDissipation) {
    // Above Gamma = 1 the bed is thrown and lands every cycle: the work the drive does is
    // what the contacts dissipate, to the change of the bed's energy over the window.
    // (Over 40 cycles that change is 0.6 % of what they dissipate.)
    const MaterialTable t = materials(0.5);
    DemWorld world = settled_bed();
    const ShakeMeasurement m =
        shake(world, {.frequency_hz = 60.0, .gamma = 3.0},
              {.cycles = 60, .discard_cycles = 5, .max_dt_s = time_step(t, 1.0)});
    EXPECT_GT(m.dissipated_ledger_j, 0.0);
    EXPECT_LT(std::abs(m.drive_ledger_relative_difference()), 0.01)
        << m.dissipated_drive_j << " J against " << m.dissipated_ledger_j << " J";
    // With that change taken out, the balance closes to the integration error.
    EXPECT_LT(std::abs(m.energy_balance_relative_error()), 1e-3);
    EXPECT_NEAR(m.dissipated_drive_j,
                pi * std::pow(m.drive.omega() * m.amplitude_m, 2) * m.apparent_mass_kg.imag(),
                1e-9 * m.dissipated_drive_j);
    EXPECT_GT(m.flight_fraction, 0.1);
    EXPECT_LT(m.apparent_mass_kg.real() / m.particle_mass_kg, 0.9);
}

TEST(Shaker, NearlyInelasticBallFollowsTheBouncingBallModel) {
    const MaterialTable t = materials(0.05);
    for (const Real gamma : {1.5, 2.5}) {
        DemWorld world(t, ContainerGeometry::box(0.02, 0.02, 0.03), "aluminium");
        world.add_particle(Vec3(0.0, 0.0, -0.015 + radius), radius, "steel");
        (void)settle(world, {.dt = time_step(t, 1.0), .max_time = 0.05, .min_time = 0.01});
        const ShakeMeasurement m =
            shake(world, {.frequency_hz = 25.0, .gamma = gamma},
                  {.cycles = 10, .discard_cycles = 4, .max_dt_s = time_step(t, 1.0)});
        // At e = 0.05 the ball's hops after landing carry 5 % of its landing momentum: it
        // follows the model's force to a few parts in a thousand. The hops do add flight:
        // on a plate at rest, 2 e v / (g (1 - e)) of it.
        const BouncingBall reference = bouncing_ball(gamma);
        const std::complex<Real> measured = m.apparent_mass_kg / m.particle_mass_kg;
        EXPECT_NEAR(measured.real(), reference.apparent_mass.real(), 5e-3) << gamma;
        EXPECT_NEAR(measured.imag(), reference.apparent_mass.imag(), 5e-3) << gamma;
        const Real landing_speed = reference.landing_speed * m.drive.omega() * m.amplitude_m;
        const Real hops = 2.0 * 0.05 * landing_speed / (standard_gravity * 0.95);
        EXPECT_GT(m.flight_fraction, reference.flight_fraction - 5e-3) << gamma;
        EXPECT_LT(m.flight_fraction, reference.flight_fraction + hops * m.drive.frequency_hz)
            << gamma;
    }
}

}  // namespace
}  // namespace pdamp
