// The automatic time step and the refusal of a step that does not resolve the contacts.

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "pdamp/core/error.hpp"
#include "pdamp/dem/binary_collision.hpp"
#include "pdamp/dem/time_step.hpp"

namespace pdamp {
namespace {

const Material steel{"steel", 7850.0, 210e9, 0.3};
const Material acrylic{"acrylic", 1190.0, 3.2e9, 0.35};

TEST(TimeStep, StepsPerContactGrowWithTheDamping) {
    EXPECT_EQ(steps_per_contact(1.0), 30.0);
    EXPECT_EQ(steps_per_contact(0.1), std::ceil(30.0 + 120.0 * damping_factor(0.1)));
    EXPECT_GT(steps_per_contact(0.1), steps_per_contact(0.5));
    EXPECT_GT(steps_per_contact(0.5), steps_per_contact(0.9));
}

TEST(TimeStep, TheStiffestPairSetsTheStep) {
    const ContactBody ball = sphere_body(steel, 0.002);
    const std::array pairs{hertz_pair(ball, wall_body(acrylic), 0.5), hertz_pair(ball, ball, 0.9),
                           hertz_pair(ball, rigid_wall_body(), 0.9)};
    const Real speed = 1.5;
    const HertzPair& rigid = pairs[2];
    const Real tc = hertz_contact_time(rigid.effective_mass, rigid.effective_radius,
                                       rigid.effective_modulus, speed);
    EXPECT_DOUBLE_EQ(shortest_contact_time(pairs, speed), tc);
    EXPECT_DOUBLE_EQ(automatic_time_step(pairs, speed), tc / steps_per_contact(0.9));
    EXPECT_DOUBLE_EQ(largest_time_step(pairs, speed), tc / 10.0);
    // A faster impact is shorter: the step shrinks as v^{-1/5}.
    EXPECT_NEAR(automatic_time_step(pairs, 32.0 * speed) / automatic_time_step(pairs, speed), 0.5,
                1e-12);
}

TEST(TimeStep, TooLargeAStepIsRefusedWithTheLimit) {
    const ContactBody ball = sphere_body(steel, 0.002);
    const std::array pairs{hertz_pair(ball, ball, 0.9)};
    const Real limit = largest_time_step(pairs, 1.0);
    EXPECT_EQ(checked_time_step(limit, pairs, 1.0), limit);
    EXPECT_EQ(checked_time_step(0.5 * limit, pairs, 1.0), 0.5 * limit);
    try {
        (void)checked_time_step(1.01 * limit, pairs, 1.0);
        FAIL() << "a step over the limit was accepted";
    } catch (const InputError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("too large"), std::string::npos) << message;
        char text[32];
        std::snprintf(text, sizeof text, "%.4g", limit);
        EXPECT_NE(message.find(text), std::string::npos) << message;
    }
    EXPECT_THROW((void)checked_time_step(0.0, pairs, 1.0), InputError);
    EXPECT_THROW((void)checked_time_step(-1e-9, pairs, 1.0), InputError);
    EXPECT_THROW((void)automatic_time_step(std::span<const HertzPair>{}, 1.0), InputError);
    EXPECT_THROW((void)automatic_time_step(pairs, 0.0), InputError);
}

TEST(TimeStep, TheLimitStillResolvesTheCollision) {
    // At the largest accepted step (10 a contact) an elastic collision still comes out right
    // to a few per cent; the automatic step is far finer.
    BinaryCollision c;
    c.body = sphere_body(steel, 0.002);
    c.other = sphere_body(steel, 0.002);
    c.pair = {1.0, 0.0, 0.0};
    c.speed = 1.0;
    const std::array pairs{hertz_pair(c.body, c.other, 1.0)};
    c.dt = largest_time_step(pairs, 1.0);
    const BinaryCollisionResult r = simulate_binary_collision(c);
    EXPECT_NEAR(r.restitution_normal, 1.0, 0.01);
    EXPECT_NEAR(r.contact_time / shortest_contact_time(pairs, 1.0), 1.0, 0.05);
}

}  // namespace
}  // namespace pdamp
