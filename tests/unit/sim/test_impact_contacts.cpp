// The ball's contacts as summary.json lists them: a ball dropped on a Hertzian spring, stepped
// as the DEM steps it (the force of the step held over it), gives one record per touch whose
// impulse is the ball's change of momentum plus its weight over the contact, whose speeds are
// the ball's on either side, and whose duration is Hertz's contact time.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/core/constants.hpp"
#include "pdamp/sim/impact_contacts.hpp"

namespace pdamp {
namespace {

struct Drop {
    Real mass = 8.4e-3;      ///< kg, the study's 12.7 mm steel ball
    Real stiffness = 1.6e9;  ///< N/m^1.5, F = k d^1.5
    Real speed = 4.4;        ///< m/s, down
    Real restitution = 1.0;  ///< of the spring's unloading (1: elastic)
};

/// Steps the ball from 1 um above the spring as the DEM does (velocity Verlet: the force at a
/// step's end kicks half a step on either side of it), reporting every step.
ImpactContacts drop(const Drop& d, Real dt, int steps) {
    ImpactContacts contacts;
    Real height = 1e-6, velocity = -d.speed;  // the ball's lowest point above the spring
    const auto force_at = [&](Real h, Real v) {
        const Real force = d.stiffness * std::pow(std::max(-h, 0.0), 1.5);
        return v > 0.0 ? d.restitution * force : force;
    };
    Real force = 0.0;
    for (int s = 1; s <= steps; ++s) {
        velocity += 0.5 * dt * (force / d.mass - standard_gravity);
        height += dt * velocity;
        force = force_at(height, velocity);
        velocity += 0.5 * dt * (force / d.mass - standard_gravity);
        contacts.observe(s * dt, dt, force, velocity);
    }
    return contacts;
}

TEST(ImpactContacts, ImpulseIsTheBallsMomentumChangeAndTheContactLastsHertzsTime) {
    const Drop d;
    const Real dt = 1e-7;
    const ImpactContacts contacts = drop(d, dt, 2000);
    ASSERT_EQ(contacts.records().size(), 1u);
    EXPECT_FALSE(contacts.in_contact());
    const ImpactContact& c = contacts.records()[0];
    // Gravity acts over the contact's steps and the one out of it.
    EXPECT_NEAR(c.impulse_n_s,
                d.mass * (c.speed_after_m_s - c.speed_before_m_s) +
                    d.mass * standard_gravity * (c.duration_s + dt),
                1e-12 * c.impulse_n_s);
    EXPECT_LT(c.speed_before_m_s, 0.0);
    EXPECT_NEAR(c.speed_after_m_s, -c.speed_before_m_s, 1e-3 * d.speed);  // elastic
    // Hertz: the largest overlap d_max = (5 m v^2 / (4 k))^(2/5), the contact time
    // t_c = 2.9432 d_max / v and the peak k d_max^1.5.
    const Real overlap = std::pow(5.0 * d.mass * d.speed * d.speed / (4.0 * d.stiffness), 0.4);
    const Real contact_time = 2.9432 * overlap / d.speed;
    EXPECT_NEAR(c.duration_s, contact_time, 0.01 * contact_time);
    const Real peak = d.stiffness * std::pow(overlap, 1.5);
    EXPECT_NEAR(c.peak_force_n, peak, 0.01 * peak);
}

TEST(ImpactContacts, EveryTouchIsARecordAndOneInProgressHasNoSpeedAfter) {
    ImpactContacts contacts;
    const Real dt = 1e-6;
    const std::vector<Real> force{0.0, 5.0, 7.0, 0.0, 0.0, 3.0, 4.0};
    for (std::size_t s = 0; s < force.size(); ++s) {
        contacts.observe(static_cast<Real>(s + 1) * dt, dt, force[s], static_cast<Real>(s));
    }
    ASSERT_EQ(contacts.records().size(), 2u);
    EXPECT_TRUE(contacts.in_contact());
    const ImpactContact& first = contacts.records()[0];
    EXPECT_NEAR(first.start_s, 1e-6, 1e-15);
    EXPECT_NEAR(first.duration_s, 2e-6, 1e-15);
    EXPECT_EQ(first.peak_force_n, 7.0);
    EXPECT_NEAR(first.impulse_n_s, 12e-6, 1e-15);
    EXPECT_EQ(first.speed_before_m_s, 0.0);  // the velocity at the step before the touch
    EXPECT_EQ(first.speed_after_m_s, 3.0);   // at the first step out of contact
    EXPECT_TRUE(std::isnan(contacts.records()[1].speed_after_m_s));
}

}  // namespace
}  // namespace pdamp
