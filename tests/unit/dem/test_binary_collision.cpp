// Binary collisions with the Tsuji law against Hertz theory, the restitution it is calibrated
// for, the Coulomb regimes of oblique impact (Maw, Barber & Fawcett 1976) and the energy
// balance.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "pdamp/core/constants.hpp"
#include "pdamp/dem/binary_collision.hpp"
#include "pdamp/dem/hertz.hpp"
#include "pdamp/dem/time_step.hpp"

namespace pdamp {
namespace {

const Material steel{"steel", 7850.0, 210e9, 0.3};
const Material copper{"copper", 8960.0, 117e9, 0.34};
const Material acrylic{"acrylic", 1190.0, 3.2e9, 0.35};

Real radians(Real degrees) {
    return degrees * pi / 180.0;
}

struct HertzCase {
    std::string name;
    ContactBody body, other;
    Real speed;
};

class ElasticHertz : public ::testing::TestWithParam<HertzCase> {};

TEST_P(ElasticHertz, ContactTimeOverlapAndForceMatchHertz) {
    const HertzCase& hc = GetParam();
    BinaryCollision c;
    c.body = hc.body;
    c.other = hc.other;
    c.pair = {1.0, 0.0, 0.0};
    c.speed = hc.speed;
    const BinaryCollisionResult r = simulate_binary_collision(c);
    const HertzPair h = hertz_pair(hc.body, hc.other, 1.0);
    const auto theory = [&](auto f) {
        return f(h.effective_mass, h.effective_radius, h.effective_modulus, hc.speed);
    };
    const Real tc = theory(hertz_contact_time);
    const Real dmax = theory(hertz_max_overlap);
    const Real fmax = theory(hertz_max_force);
    EXPECT_NEAR(r.contact_time / tc, 1.0, 0.01);
    EXPECT_NEAR(r.max_overlap / dmax, 1.0, 0.01);
    EXPECT_NEAR(r.max_normal_force / fmax, 1.0, 0.01);
    // At least 30 steps a contact, as automatic_time_step promises.
    EXPECT_GE(r.steps, 30);
    // Elastic and frictionless: the rebound is the mirror of the approach (to integrator order).
    EXPECT_NEAR(r.restitution_normal, 1.0, 1e-4);
    EXPECT_NEAR(r.kinetic_energy_after / r.kinetic_energy_before, 1.0, 2e-4);
}

INSTANTIATE_TEST_SUITE_P(
    SpheresAndWalls, ElasticHertz,
    ::testing::Values(
        HertzCase{"steel4_steel4_0p1", sphere_body(steel, 0.002), sphere_body(steel, 0.002), 0.1},
        HertzCase{"steel4_steel4_1", sphere_body(steel, 0.002), sphere_body(steel, 0.002), 1.0},
        HertzCase{"steel4_steel4_5", sphere_body(steel, 0.002), sphere_body(steel, 0.002), 5.0},
        HertzCase{"copper6_steel4_1", sphere_body(copper, 0.003175), sphere_body(steel, 0.002),
                  1.0},
        HertzCase{"steel4_rigid_0p3", sphere_body(steel, 0.002), rigid_wall_body(), 0.3},
        HertzCase{"copper4_steelwall_2", sphere_body(copper, 0.002), wall_body(steel), 2.0},
        HertzCase{"impactor_acrylic_4p41", sphere_body(steel, 0.00635), wall_body(acrylic), 4.41}),
    [](const auto& test) { return test.param.name; });

struct RestitutionCase {
    Real restitution;
    bool wall;
};

class Restitution : public ::testing::TestWithParam<RestitutionCase> {};

TEST_P(Restitution, MatchesTheInputAtTheAutomaticStep) {
    const auto [e, wall] = GetParam();
    for (Real speed : {0.05, 1.0}) {
        BinaryCollision c;
        c.body = sphere_body(steel, 0.002);
        c.other = wall ? rigid_wall_body() : sphere_body(copper, 0.003175);
        c.pair = {e, 0.0, 0.0};
        c.speed = speed;
        const BinaryCollisionResult r = simulate_binary_collision(c);
        EXPECT_NEAR(r.restitution_normal / e, 1.0, 0.005) << "speed " << speed;
        // The kinetic energy lost is what the dashpot dissipated, to integrator order.
        const Real lost = r.kinetic_energy_before - r.kinetic_energy_after;
        EXPECT_NEAR(lost, r.energy.loss() + r.separation_loss, 1e-3 * r.kinetic_energy_before);
    }
}

INSTANTIATE_TEST_SUITE_P(OverE, Restitution,
                         ::testing::Values(RestitutionCase{0.1, true}, RestitutionCase{0.25, true},
                                           RestitutionCase{0.5, true}, RestitutionCase{0.75, true},
                                           RestitutionCase{0.9, true}, RestitutionCase{0.99, true},
                                           RestitutionCase{0.1, false}, RestitutionCase{0.5, false},
                                           RestitutionCase{0.9, false}));

BinaryCollision steel_on_wall(Real e, Real mu, Real angle_deg, Real spin) {
    BinaryCollision c;
    c.body = sphere_body(steel, 0.002);
    c.other = rigid_wall_body();
    c.pair = {e, mu, mu};
    c.speed = 1.0;
    c.angle = radians(angle_deg);
    c.spin = spin;
    return c;
}

TEST(ObliqueImpact, FrictionlessGrazingKeepsTheTangentialVelocity) {
    for (Real angle : {10.0, 45.0, 85.0}) {
        const BinaryCollisionResult r =
            simulate_binary_collision(steel_on_wall(0.7, 0.0, angle, 50.0));
        const Real vt_after = r.rebound_speed * std::sin(r.rebound_angle);
        EXPECT_NEAR(vt_after, std::sin(radians(angle)), 1e-12);
        EXPECT_NEAR(r.rebound_spin, 50.0, 1e-9);
        EXPECT_NEAR(r.restitution_tangential, -1.0, 1e-12);
        EXPECT_EQ(r.energy.friction, 0.0);
    }
}

TEST(ObliqueImpact, GrossSlidingGivesTheCoulombImpulse) {
    // Sliding throughout when tan(angle) > (7/2) mu (1 + e) (Maw et al. 1976): the tangential
    // impulse is mu times the normal one, J_t = mu m (1 + e) v_n, and the spin follows from it,
    // w' = (5/2) J_t / (m r). The normal force is not clamped, so its attractive tail adds
    // mu |f_N| to the friction too; at e = 0.9 it is small (measured: +0.3 % at e = 0.9, +7 %
    // at e = 0.5, +28 % at e = 0.1), at e = 1 nil.
    for (Real e : {1.0, 0.9}) {
        for (Real angle : {60.0, 80.0}) {
            const Real mu = 0.2;
            const BinaryCollisionResult r =
                simulate_binary_collision(steel_on_wall(e, mu, angle, 0.0));
            const Real vn = std::cos(radians(angle));
            const Real vt = std::sin(radians(angle));
            const Real vt_after = r.rebound_speed * std::sin(r.rebound_angle);
            const Real tolerance = e == 1.0 ? 2e-4 : 5e-3;
            EXPECT_NEAR((vt - vt_after) / (mu * (1.0 + e) * vn), 1.0, tolerance)
                << e << " " << angle;
            EXPECT_NEAR(r.rebound_spin * 0.002 / (2.5 * (vt - vt_after)), 1.0, 1e-9);
            EXPECT_GT(r.energy.friction, 0.0);
        }
    }
}

TEST(ObliqueImpact, AngularMomentumAboutTheContactPointIsKept) {
    // Every force acts at the contact point, so m r v_t + I w is conserved for a sphere on a
    // wall, through stick, slip and the dashpots.
    for (Real angle : {5.0, 20.0, 45.0, 70.0}) {
        const BinaryCollision c = steel_on_wall(0.5, 0.4, angle, -200.0);
        const BinaryCollisionResult r = simulate_binary_collision(c);
        const Real m = c.body.mass, rad = c.body.radius, inertia = 0.4 * m * rad * rad;
        const Real before = m * rad * std::sin(c.angle) + inertia * c.spin;
        const Real after =
            m * rad * r.rebound_speed * std::sin(r.rebound_angle) + inertia * r.rebound_spin;
        EXPECT_NEAR(after, before, 1e-12 * std::abs(before)) << angle;
    }
}

TEST(ObliqueImpact, RollingSphereFeelsNoFriction) {
    // Spin of the rolling sense, v_t / r: the contact point does not slide, no tangential
    // force arises, the sphere leaves with the same tangential velocity and spin.
    const Real angle = 30.0;
    const Real spin = std::sin(radians(angle)) / 0.002;
    const BinaryCollisionResult r = simulate_binary_collision(steel_on_wall(0.6, 0.5, angle, spin));
    EXPECT_NEAR(r.rebound_speed * std::sin(r.rebound_angle), std::sin(radians(angle)), 1e-12);
    EXPECT_NEAR(r.rebound_spin, spin, 1e-9 * spin);
    EXPECT_TRUE(std::isnan(r.restitution_tangential));
    EXPECT_EQ(r.energy.friction, 0.0);
}

// The no-slip limit by an independent integration: the Hertz normal motion and the sticking
// tangential spring, m d'' = -k_N d^{3/2} and w' = -(7/2) (k_T d^{1/2} s) / m, s' = w (w the
// contact point's tangential velocity, 7/2 = 1 + m r^2 / I), by classical Runge-Kutta at a
// step far below the collision's.
Real no_slip_tangential_restitution(const ContactParameters& p, Real mass, Real vn, Real vt) {
    Real d = 0.0, dd = vn, s = 0.0, w = vt;
    const Real h = 1e-4 * hertz_contact_time(mass, 0.002, 210e9 / (1.0 - 0.09), vn);
    const auto rate = [&](const std::array<Real, 4>& y) {
        const Real dp = std::max(y[0], 0.0);
        return std::array<Real, 4>{y[1], -p.normal_stiffness * dp * std::sqrt(dp) / mass, y[3],
                                   -3.5 * p.tangential_stiffness * std::sqrt(dp) * y[2] / mass};
    };
    std::array<Real, 4> y{d, dd, s, w};
    for (int step = 0; step < 1000000; ++step) {
        const auto k1 = rate(y);
        std::array<Real, 4> y2, y3, y4;
        for (int i = 0; i < 4; ++i)
            y2[i] = y[i] + 0.5 * h * k1[i];
        const auto k2 = rate(y2);
        for (int i = 0; i < 4; ++i)
            y3[i] = y[i] + 0.5 * h * k2[i];
        const auto k3 = rate(y3);
        for (int i = 0; i < 4; ++i)
            y4[i] = y[i] + h * k3[i];
        const auto k4 = rate(y4);
        for (int i = 0; i < 4; ++i)
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        if (y[0] < 0.0 && step > 10) {
            break;
        }
    }
    return -y[3] / vt;
}

TEST(ObliqueImpact, NoSlipLimitMatchesTheStickingSpring) {
    // Small angle, large friction: the contact sticks throughout, the tangential spring swings
    // the contact point through almost a full cycle (beta = -0.955 for steel); it slips only as
    // the load vanishes at the end (Mindlin's micro-slip), with next to no friction work.
    const BinaryCollision c = steel_on_wall(1.0, 2.0, 5.0, 0.0);
    const BinaryCollisionResult stick = simulate_binary_collision(c);
    const ContactParameters p = make_contact_parameters(c.body, c.other, c.pair);
    const Real reference =
        no_slip_tangential_restitution(p, c.body.mass, std::cos(c.angle), std::sin(c.angle));
    EXPECT_NEAR(stick.restitution_tangential, reference, 0.005);
    EXPECT_LT(stick.energy.friction, 1e-4 * stick.kinetic_energy_before);
    // At a large angle it slides: the contact point keeps less of its tangential velocity, and
    // the friction work is large.
    const BinaryCollisionResult slide =
        simulate_binary_collision(steel_on_wall(1.0, 0.1, 70.0, 0.0));
    EXPECT_LT(slide.restitution_tangential, 0.0);
    EXPECT_GT(slide.restitution_tangential, reference);
    EXPECT_GT(slide.energy.friction, 0.0);
}

TEST(Energy, ElasticFrictionlessCollisionConservesEnergyToSecondOrder) {
    // The kinetic energy error of velocity Verlet over one collision falls with dt^2.
    BinaryCollision c;
    c.body = sphere_body(steel, 0.002);
    c.other = sphere_body(copper, 0.003175);
    c.pair = {1.0, 0.0, 0.0};
    c.speed = 1.0;
    c.angle = radians(30.0);
    const Real tc = shortest_contact_time(std::array{hertz_pair(c.body, c.other, 1.0)}, 1.0);
    Real previous = 0.0;
    for (Real steps : {30.0, 60.0, 120.0}) {
        c.dt = tc / steps;
        const BinaryCollisionResult r = simulate_binary_collision(c);
        const Real error = std::abs(r.kinetic_energy_after / r.kinetic_energy_before - 1.0);
        EXPECT_LT(error, 3e-4) << steps;
        if (previous > 0.0) {
            EXPECT_LT(error, previous / 3.0) << steps;
        }
        previous = error;
    }
}

TEST(Energy, KineticEnergyLostIsTheBookedDissipation) {
    // With damping, friction and spin, KE_before - KE_after = sum of the law's losses (plus the
    // spring energy left at separation), to about 2e-6 at a fine step and converging at second
    // order (4x and 5x finer steps: 16x and 25x closer; asked for 10x and 20x).
    BinaryCollision c = steel_on_wall(0.3, 0.3, 40.0, -300.0);
    c.pair.friction_kinetic = 0.25;
    const Real tc = shortest_contact_time(std::array{hertz_pair(c.body, c.other, 0.3)}, 1.0);
    Real previous = 0.0;
    for (Real steps : {50.0, 200.0, 1000.0}) {
        c.dt = tc / steps;
        const BinaryCollisionResult r = simulate_binary_collision(c);
        const Real lost = r.kinetic_energy_before - r.kinetic_energy_after;
        const Real mismatch = std::abs(lost - r.energy.loss() - r.separation_loss) / lost;
        if (steps == 50.0) {
            EXPECT_LT(mismatch, 3e-3);
        } else if (steps == 200.0) {
            EXPECT_LT(mismatch, previous / 10.0);
        } else {
            EXPECT_LT(mismatch, previous / 20.0);
            EXPECT_LT(mismatch, 3e-6);
        }
        previous = mismatch;
        EXPECT_GT(r.energy.normal_damping, 0.0);
        EXPECT_GT(r.energy.friction, 0.0);
    }
}

TEST(BinaryCollisionInput, RefusesBadInput) {
    BinaryCollision c = steel_on_wall(0.5, 0.3, 30.0, 0.0);
    c.speed = 0.0;
    EXPECT_THROW((void)simulate_binary_collision(c), InputError);
    c = steel_on_wall(0.5, 0.3, 90.0, 0.0);
    EXPECT_THROW((void)simulate_binary_collision(c), InputError);
    c = steel_on_wall(0.5, 0.3, 30.0, 0.0);
    c.dt = 1e-5;  // the contact lasts about 1e-5 s
    EXPECT_THROW((void)simulate_binary_collision(c), InputError);
    // A speed whose Hertz overlap would exceed the radius is outside the model.
    c = steel_on_wall(0.5, 0.3, 30.0, 0.0);
    c.speed = 1e6;
    EXPECT_THROW((void)simulate_binary_collision(c), InputError);
    c.speed = 100.0;  // fast, but an overlap of a few per cent of the radius
    EXPECT_NO_THROW((void)simulate_binary_collision(c));
}

}  // namespace
}  // namespace pdamp
