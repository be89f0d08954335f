// The Tsuji contact law as a pure function: coefficients, continuity, the Coulomb cap and the
// spring's truncation, the rotation of the spring, the energy split, and a golden table.

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/dem/contact_law.hpp"

namespace pdamp {
namespace {

const Material steel{"steel", 7850.0, 210e9, 0.3};
const Material acrylic{"acrylic", 1190.0, 3.2e9, 0.35};

ContactParameters steel_pair(const ContactPair& pair) {
    return make_contact_parameters(sphere_body(steel, 0.002), sphere_body(steel, 0.002), pair);
}

TEST(ContactLaw, DampingFactorVanishesForElasticAndGrowsWithLoss) {
    EXPECT_EQ(damping_factor(1.0), 0.0);
    Real previous = 0.0;
    for (Real e : {0.99, 0.9, 0.5, 0.1, 0.01}) {
        const Real alpha = damping_factor(e);
        EXPECT_GT(alpha, previous) << e;
        previous = alpha;
    }
    // alpha -> sqrt(5) as e -> 0.
    EXPECT_LT(damping_factor(1e-12), std::sqrt(5.0));
    EXPECT_GT(damping_factor(1e-12), 0.99 * std::sqrt(5.0));
    EXPECT_THROW((void)damping_factor(0.0), InputError);
    EXPECT_THROW((void)damping_factor(1.2), InputError);
}

TEST(ContactLaw, ParametersOfTwoSpheres) {
    const ContactParameters p = steel_pair({0.5, 0.3, 0.2});
    const Real e_star = 210e9 / (2.0 * (1.0 - 0.09));
    const Real g_star = 210e9 / (2.0 * 1.3) / (2.0 * 1.7);
    const Real r_star = 0.001;
    const Real m_star = 0.5 * 7850.0 * 4.0 / 3.0 * pi * 8e-9;
    const Real alpha =
        std::sqrt(5.0) * std::log(2.0) / std::sqrt(std::log(2.0) * std::log(2.0) + pi * pi);
    EXPECT_NEAR(p.normal_stiffness, 4.0 / 3.0 * e_star * std::sqrt(r_star),
                1e-6 * p.normal_stiffness);
    EXPECT_NEAR(p.tangential_stiffness, 8.0 * g_star * std::sqrt(r_star),
                1e-12 * p.tangential_stiffness);
    EXPECT_NEAR(p.normal_damping, alpha * std::sqrt(m_star * p.normal_stiffness),
                1e-12 * p.normal_damping);
    EXPECT_NEAR(p.tangential_damping, alpha * std::sqrt(m_star * p.tangential_stiffness),
                1e-12 * p.tangential_damping);
    EXPECT_EQ(p.friction_static, 0.3);
    EXPECT_EQ(p.friction_kinetic, 0.2);
}

TEST(ContactLaw, WallUsesTheParticlesOwnMassAndRadius) {
    const ContactBody ball = sphere_body(steel, 0.002);
    const ContactParameters rigid = make_contact_parameters(ball, rigid_wall_body(), {0.5, 0, 0});
    const Real e_star = 210e9 / (1.0 - 0.09);
    EXPECT_NEAR(rigid.normal_stiffness, 4.0 / 3.0 * e_star * std::sqrt(0.002),
                1e-12 * rigid.normal_stiffness);
    EXPECT_NEAR(rigid.normal_damping,
                damping_factor(0.5) * std::sqrt(ball.mass * rigid.normal_stiffness),
                1e-12 * rigid.normal_damping);
    const ContactParameters soft = make_contact_parameters(ball, wall_body(acrylic), {0.5, 0, 0});
    EXPECT_NEAR(soft.normal_stiffness,
                4.0 / 3.0 * effective_modulus(210e9, 0.3, 3.2e9, 0.35) * std::sqrt(0.002),
                1e-12 * soft.normal_stiffness);
    EXPECT_LT(soft.normal_stiffness, 0.02 * rigid.normal_stiffness);
}

TEST(ContactLaw, RefusesImpossiblePairs) {
    const ContactBody ball = sphere_body(steel, 0.002);
    EXPECT_THROW((void)make_contact_parameters(rigid_wall_body(), rigid_wall_body(), {1, 0, 0}),
                 InputError);
    EXPECT_THROW((void)make_contact_parameters(ball, ball, {1.0, 0.2, 0.3}), InputError);
    EXPECT_THROW((void)make_contact_parameters(ball, ball, {0.0, 0.2, 0.2}), InputError);
    EXPECT_THROW((void)make_contact_parameters(ball, ball, {0.5, -0.1, -0.1}), InputError);
    EXPECT_THROW((void)make_contact_parameters(sphere_body(steel, -0.002), ball, {0.5, 0, 0}),
                 InputError);
    ContactBody rubber = ball;
    rubber.poisson_ratio = 0.5;
    EXPECT_THROW((void)make_contact_parameters(rubber, ball, {0.5, 0, 0}), InputError);
}

TEST(ContactLaw, ForceIsContinuousAtZeroOverlap) {
    const ContactParameters p = steel_pair({0.3, 0.5, 0.5});
    const ContactKinematics peak{1e-6, Vec3::UnitZ(), Vec3(0.5, 0.0, -1.0)};
    const Real scale = contact_force(p, peak, {}, 1e-8).force.norm();
    // |F| <= eta d^{1/4} |v| + k d^{3/2}: it vanishes with d, like d^{1/4}.
    Real previous = scale;
    for (Real d : {1e-10, 1e-14, 1e-18, 1e-22, 1e-26, 1e-30}) {
        const ContactKinematics touch{d, Vec3::UnitZ(), Vec3(0.5, 0.0, -1.0)};
        const Real f = contact_force(p, touch, {}, 1e-8).force.norm();
        EXPECT_LT(f, previous);
        EXPECT_LT(f, 2.0 * p.normal_damping * std::pow(d, 0.25) * 1.2) << d;
        previous = f;
    }
    EXPECT_LT(previous, 1e-5 * scale);
}

TEST(ContactLaw, NormalForceTurnsAttractiveWhileSeparatingFast) {
    // Not clamped (see contact_law.hpp): the dashpot outweighs the spring near d = 0.
    const ContactParameters p = steel_pair({0.3, 0.0, 0.0});
    const ContactForce c = contact_force(p, {1e-9, Vec3::UnitZ(), Vec3(0, 0, 0.5)}, {}, 1e-8);
    EXPECT_LT(c.normal_force, 0.0);
    EXPECT_NEAR(
        c.normal_force,
        p.normal_stiffness * std::pow(1e-9, 1.5) - p.normal_damping * std::pow(1e-9, 0.25) * 0.5,
        1e-12 * std::abs(c.normal_force));
    EXPECT_GT(c.energy.normal_damping, 0.0);
}

// A separating contact whose dashpot pulls (f_N < 0) and that slides: the Coulomb limit takes
// max(f_N, 0), so nothing presses the surfaces and it carries no friction; its loaded spring
// lets go, the energy it held booked as friction, none booked twice.
TEST(ContactLaw, SeparatingSlidingContactCarriesNoFriction) {
    const ContactParameters p = steel_pair({0.3, 0.5, 0.4});
    const Real d = 1e-9;
    const Real dt = 1e-8;
    const ContactHistory loaded{Vec3(2e-9, 0.0, 0.0), 1.1e-9, true};
    const ContactForce c =
        contact_force(p, {d, Vec3::UnitZ(), Vec3(0.3, 0.0, 0.5), Vec3::Zero()}, loaded, dt);
    ASSERT_LT(c.normal_force, 0.0);
    EXPECT_EQ(c.tangential_force, Vec3::Zero());
    EXPECT_EQ(c.force, c.normal_force * Vec3::UnitZ());
    EXPECT_EQ(c.history.spring, Vec3::Zero());
    EXPECT_TRUE(c.history.sliding);
    // The spring s* = s + v_t dt let go: the trapezoidal energy it held, (k_T d^{1/2} / 2)
    // s*.s_old, is friction (no Coulomb force does work).
    const Vec3 trial = loaded.spring + 0.3 * dt * Vec3::UnitX();
    EXPECT_NEAR(c.energy.friction,
                0.5 * p.tangential_stiffness * std::sqrt(d) * trial.dot(loaded.spring),
                1e-12 * c.energy.friction);
    EXPECT_EQ(c.energy.tangential_damping, 0.0);
    // The same contact pressed (approaching): friction mu_k f_N.
    const ContactForce pressed =
        contact_force(p, {d, Vec3::UnitZ(), Vec3(0.3, 0.0, -0.5), Vec3::Zero()}, loaded, dt);
    ASSERT_GT(pressed.normal_force, 0.0);
    EXPECT_NEAR(pressed.tangential_force.norm(), 0.4 * pressed.normal_force,
                1e-12 * pressed.normal_force);
}

TEST(ContactLaw, SticksBelowTheStaticLimit) {
    const ContactParameters p = steel_pair({0.5, 0.3, 0.2});
    const Real dt = 1e-7;
    const ContactKinematics k{1e-6, Vec3::UnitZ(), Vec3(0.01, 0.0, -0.5)};
    const ContactForce c = contact_force(p, k, {}, dt);
    EXPECT_FALSE(c.history.sliding);
    EXPECT_NEAR(c.history.spring.x(), 0.01 * dt, 1e-20);
    const Real d = 1e-6;
    const Vec3 expected = -p.tangential_stiffness * std::sqrt(d) * c.history.spring -
                          p.tangential_damping * std::pow(d, 0.25) * Vec3(0.01, 0.0, 0.0);
    EXPECT_NEAR((c.tangential_force - expected).norm(), 0.0, 1e-12 * expected.norm());
    EXPECT_LT(c.tangential_force.norm(), 0.3 * c.normal_force);
    EXPECT_EQ(c.energy.friction, 0.0);
}

TEST(ContactLaw, SlidesAtTheKineticLimitAndTruncatesTheSpring) {
    const ContactParameters p = steel_pair({0.9, 0.3, 0.2});
    const Real d = 2e-6, dt = 1e-7;
    const Real k_s = p.tangential_stiffness * std::sqrt(d);
    // A loaded spring, 1.5x what mu_s |f_N| holds, pulled on along itself.
    const Real f_n_spring = p.normal_stiffness * std::pow(d, 1.5);
    const ContactHistory loaded{Vec3(-1.5 * 0.3 * f_n_spring / k_s, 0.0, 0.0), d, false};
    const ContactForce c = contact_force(p, {d, Vec3::UnitZ(), Vec3(-0.2, 0.0, 0.0)}, loaded, dt);
    EXPECT_TRUE(c.history.sliding);
    EXPECT_NEAR(c.tangential_force.norm(), 0.2 * std::abs(c.normal_force), 1e-12 * c.normal_force);
    EXPECT_GT(c.tangential_force.x(), 0.0);  // against the sliding (-x), like the spring
    // The spring carries the slip force, along its old direction, shorter than the trial.
    EXPECT_NEAR(k_s * c.history.spring.norm(), 0.2 * std::abs(c.normal_force),
                1e-12 * c.normal_force);
    EXPECT_LT(c.history.spring.x(), 0.0);
    EXPECT_NEAR(c.history.spring.y(), 0.0, 1e-30);
    EXPECT_GT(c.energy.friction, 0.0);
    EXPECT_EQ(c.energy.tangential_damping, 0.0);

    // Sliding on: a trial between mu_k and mu_s |f_N| keeps sliding at mu_k ...
    ContactHistory sliding = c.history;
    sliding.spring *= 1.2;
    const ContactForce on = contact_force(p, {d, Vec3::UnitZ(), Vec3::Zero()}, sliding, dt);
    EXPECT_TRUE(on.history.sliding);
    EXPECT_NEAR(on.tangential_force.norm(), 0.2 * on.normal_force, 1e-12 * on.normal_force);
    // ... the same spring on a sticking contact sticks (below mu_s) ...
    sliding.sliding = false;
    const ContactForce held = contact_force(p, {d, Vec3::UnitZ(), Vec3::Zero()}, sliding, dt);
    EXPECT_FALSE(held.history.sliding);
    EXPECT_NEAR(held.tangential_force.norm(), 1.2 * 0.2 * held.normal_force,
                1e-9 * held.normal_force);
    // ... and a sliding contact whose trial falls below mu_k sticks again.
    ContactHistory relaxed = c.history;
    relaxed.spring *= 0.5;
    const ContactForce stuck = contact_force(p, {d, Vec3::UnitZ(), Vec3::Zero()}, relaxed, dt);
    EXPECT_FALSE(stuck.history.sliding);
}

TEST(ContactLaw, SlidingNeverLengthensTheSpring) {
    // At first touch the dashpot alone exceeds mu |f_N|: the contact slides, the spring keeps
    // the displacement it has (v_t dt), not the mu |f_N| / k_s the Coulomb force would need.
    const ContactParameters p = steel_pair({0.3, 0.3, 0.3});
    const Real dt = 1e-8;
    const ContactForce c = contact_force(p, {1e-8, Vec3::UnitZ(), Vec3(1.0, 0.0, -1.0)}, {}, dt);
    EXPECT_TRUE(c.history.sliding);
    EXPECT_NEAR(c.history.spring.x(), 1.0 * dt, 1e-22);
    EXPECT_GE(c.energy.friction, 0.0);
}

TEST(ContactLaw, FrictionlessContactHasNoTangentialForce) {
    const ContactParameters p = steel_pair({0.5, 0.0, 0.0});
    const ContactForce c = contact_force(p, {1e-6, Vec3::UnitZ(), Vec3(3.0, -1.0, -0.5)}, {}, 1e-7);
    EXPECT_EQ(c.tangential_force.norm(), 0.0);
    EXPECT_EQ(c.history.spring.norm(), 0.0);
    EXPECT_EQ(c.energy.friction, 0.0);
}

TEST(ContactLaw, RotationIntoTheTangentPlaneKeepsTheLength) {
    const Vec3 spring(3e-7, -1e-7, 2e-7);
    const Vec3 n = Vec3(0.3, -0.4, 0.5).normalized();
    const Vec3 rotated = rotate_into_tangent_plane(spring, n);
    EXPECT_NEAR(rotated.dot(n), 0.0, 1e-22);
    EXPECT_NEAR(rotated.norm(), spring.norm(), 1e-15 * spring.norm());
    // Its direction is the projection's.
    const Vec3 projected = spring - spring.dot(n) * n;
    EXPECT_NEAR(rotated.normalized().dot(projected.normalized()), 1.0, 1e-14);
    // A spring already in the plane is unchanged; one along the normal is dropped.
    const Vec3 in_plane(1e-7, 2e-7, 0.0);
    EXPECT_EQ(rotate_into_tangent_plane(in_plane, Vec3::UnitZ()), in_plane);
    EXPECT_EQ(rotate_into_tangent_plane(Vec3(0, 0, 1e-7), Vec3::UnitZ()).norm(), 0.0);
}

// Random states of a steel pair at physical scales: overlaps to 1e-5 m, velocities to 2 m/s,
// springs within twice the Coulomb limit (or none), time steps of 1 to 100 ns that move the
// contact by at most half its spring.
class RandomStates : public ::testing::Test {
  protected:
    std::mt19937_64 rng{20261214};
    std::uniform_real_distribution<Real> unit{-1.0, 1.0};

    Vec3 random_unit() {
        Vec3 v;
        do {
            v = Vec3(unit(rng), unit(rng), unit(rng));
        } while (v.norm() < 0.1 || v.norm() > 1.0);
        return v.normalized();
    }
};

TEST_F(RandomStates, DissipationIsNeverNegativeAndTheSplitIsExact) {
    const ContactParameters p = steel_pair({0.4, 0.5, 0.35});
    std::uniform_real_distribution<Real> log_overlap(std::log(1e-9), std::log(1e-5));
    std::uniform_real_distribution<Real> log_dt(std::log(1e-9), std::log(1e-7));
    int sliding = 0;
    for (int i = 0; i < 20000; ++i) {
        const Real d = std::exp(log_overlap(rng));
        const Vec3 n = random_unit();
        const Vec3 v = 2.0 * std::abs(unit(rng)) * random_unit();
        const Vec3 correction = 0.05 * v.norm() * unit(rng) * random_unit();
        const Real k_s = p.tangential_stiffness * std::sqrt(d);
        const Real limit = 0.5 * p.normal_stiffness * std::pow(d, 1.5);
        ContactHistory h;
        if (i % 10 != 0) {
            h.spring = rotate_into_tangent_plane(
                2.0 * std::abs(unit(rng)) * limit / k_s * random_unit(), n);
        }
        h.overlap = d * (1.0 + 0.01 * unit(rng));
        h.sliding = unit(rng) > 0.0;
        // A resolved step: the tangential displacement over it at most half the spring.
        const Real v_t = (v - v.dot(n) * n).norm();
        Real dt = std::exp(log_dt(rng));
        if (h.spring.norm() > 0.0) {
            dt = std::min(dt, 0.5 * h.spring.norm() / v_t);
        }
        const ContactForce c = contact_force(p, {d, n, v, correction}, h, dt);
        sliding += c.history.sliding ? 1 : 0;
        const Real scale = std::abs(c.force.dot(v + correction)) * dt + c.elastic_energy + 1e-300;
        EXPECT_GE(c.energy.normal_damping, 0.0);
        EXPECT_GE(c.energy.tangential_damping, 0.0);
        // Friction: >= 0 but for a slip direction turning within one step (see the header),
        // which a resolved step excludes.
        EXPECT_GE(c.energy.friction, -1e-12 * scale) << i;
        // The tangential force stays in the tangent plane and within the Coulomb limit.
        EXPECT_NEAR(c.tangential_force.dot(n), 0.0, 1e-12 * (c.tangential_force.norm() + 1e-300));
        const Real mu = h.sliding ? 0.35 : 0.5;
        EXPECT_LE(c.tangential_force.norm(),
                  mu * std::max(c.normal_force, 0.0) * (1 + 1e-12) + 1e-300);
        // Normal damping is the dashpot's power over the step with the predicted velocity.
        const Real rate = -n.dot(v + correction);
        EXPECT_NEAR(c.energy.normal_damping,
                    p.normal_damping * std::pow(d, 0.25) * rate * rate * dt,
                    1e-12 * c.energy.normal_damping + 1e-300);
        // The sliding spring never carries more than the slip force.
        if (c.history.sliding) {
            EXPECT_LE(k_s * c.history.spring.norm(),
                      0.35 * std::max(c.normal_force, 0.0) * (1 + 1e-12));
        }
    }
    // Both branches taken (the states whose dashpot pulls, f_N < 0, all slide).
    EXPECT_GT(sliding, 2000);
    EXPECT_LT(sliding, 19000);
}

// The batch against contact_force(), bit for bit, over
// random states with new, kept (off the tangent plane: the normal turned) and axial springs,
// sticking and sliding, in batches of every fill, with lanes that do not touch among them
// (those come back with the default history) and the histories in place in a longer list.
TEST_F(RandomStates, BatchMatchesContactForceBitForBit) {
    const ContactParameters p = steel_pair({0.4, 0.5, 0.35});
    std::uniform_real_distribution<Real> log_overlap(std::log(1e-9), std::log(1e-5));
    auto same = [](Real a, Real b) { return std::memcmp(&a, &b, sizeof(Real)) == 0; };
    auto same3 = [&](const Vec3& a, const Vec3& b) {
        return same(a.x(), b.x()) && same(a.y(), b.y()) && same(a.z(), b.z());
    };
    ContactBatch batch;
    ContactHistories window;  // the batch's histories, in place as in a contact list
    std::vector<ContactKinematics> kinematics;
    std::vector<ContactHistory> histories;
    int sliding = 0;
    int compared = 0;
    const Real dt = 1e-7;
    for (int round = 0; round < 400; ++round) {
        batch.size = 0;
        window.clear();
        kinematics.clear();
        histories.clear();
        // The batch's histories from entry 1 of a list whose first and last entries are
        // another window's: the law must leave them as they were.
        const ContactHistory outside{Vec3(1e-7, 2e-7, -3e-7), 4e-6, true};
        window.push_back(outside);
        const std::size_t fill = 1 + static_cast<std::size_t>(round) % ContactBatch::capacity;
        for (std::size_t k = 0; k < fill; ++k) {
            const Real d = std::exp(log_overlap(rng));
            const Vec3 n = random_unit();
            const Vec3 v = 2.0 * std::abs(unit(rng)) * random_unit();
            const Vec3 correction = 0.05 * v.norm() * unit(rng) * random_unit();
            const Real k_s = p.tangential_stiffness * std::sqrt(d);
            const Real limit = 0.5 * p.normal_stiffness * std::pow(d, 1.5);
            ContactHistory h;
            switch (k % 4) {
                case 0:  // a new contact
                    break;
                case 1:  // the normal along the kept spring: it comes back zero
                    h.spring = 1e-9 * n;
                    break;
                default:  // a spring of an earlier tangent plane
                    h.spring = 2.0 * std::abs(unit(rng)) * limit / k_s * random_unit();
                    h.overlap = d * (1.0 + 0.01 * unit(rng));
                    h.sliding = unit(rng) > 0.0;
            }
            kinematics.push_back({d, n, v, correction});
            histories.push_back(h);
            batch.push(kinematics.back());
            window.push_back(h);
            if (k % 7 == 3) {
                batch.touching[k] = 0.0;  // a listed pair apart: its lane is ignored
            }
        }
        window.push_back(outside);
        contact_forces(p, batch, history_window(window, 1), dt);
        ASSERT_EQ(batch.size, fill);
        for (const std::size_t k : {std::size_t{0}, fill + 1}) {
            EXPECT_EQ(window.get(k).spring, outside.spring);
            EXPECT_EQ(window.get(k).overlap, outside.overlap);
            EXPECT_EQ(window.get(k).sliding, outside.sliding);
        }
        for (std::size_t k = 0; k < fill; ++k) {
            const ContactHistory out = window.get(k + 1);
            if (batch.touching[k] == 0.0) {
                EXPECT_EQ(out.spring, Vec3::Zero());
                EXPECT_EQ(out.overlap, 0.0);
                EXPECT_FALSE(out.sliding);
                continue;
            }
            const ContactForce c = contact_force(p, kinematics[k], histories[k], dt);
            const ContactEnergy e = batch.energy(k);
            EXPECT_TRUE(same3(batch.force(k), c.force)) << round << " " << k;
            EXPECT_TRUE(same3(batch.tangential_force(k), c.tangential_force)) << round << " " << k;
            EXPECT_TRUE(same3(out.spring, c.history.spring)) << round << " " << k;
            EXPECT_TRUE(same(out.overlap, c.history.overlap));
            EXPECT_EQ(out.sliding, c.history.sliding);
            EXPECT_TRUE(same(e.normal_damping, c.energy.normal_damping));
            EXPECT_TRUE(same(e.tangential_damping, c.energy.tangential_damping));
            EXPECT_TRUE(same(e.friction, c.energy.friction)) << round << " " << k;
            EXPECT_TRUE(same(e.tangential_stiffening, c.energy.tangential_stiffening));
            sliding += c.history.sliding ? 1 : 0;
            ++compared;
        }
    }
    EXPECT_GT(sliding, compared / 10);
    EXPECT_LT(sliding, compared - compared / 10);
}

// A lane that does not touch (a listed pair apart, a contact that ended) comes back with the
// default history in its list, whatever it held, and leaves the lanes beside it as they were.
TEST(ContactLaw, BatchLaneThatDoesNotTouchGetsTheDefaultHistory) {
    const ContactParameters p = steel_pair({0.4, 0.5, 0.35});
    const Real dt = 1e-7;
    const ContactKinematics touching{2e-6, Vec3::UnitZ(), Vec3(0.1, 0.0, -0.2), Vec3::Zero()};
    const ContactHistory held{Vec3(3e-7, -1e-7, 0.0), 1.9e-6, true};
    ContactBatch batch;
    ContactHistories window;
    for (int k = 0; k < 3; ++k) {
        batch.push(touching);
        window.push_back(held);
    }
    batch.overlap[1] = -1e-6;  // apart
    batch.touching[1] = 0.0;
    contact_forces(p, batch, history_window(window, 0), dt);
    const ContactHistory apart = window.get(1);
    EXPECT_EQ(apart.spring, Vec3::Zero());
    EXPECT_EQ(apart.overlap, 0.0);
    EXPECT_FALSE(apart.sliding);
    EXPECT_FALSE(window.active(1));
    const ContactForce c = contact_force(p, touching, held, dt);
    for (std::size_t k : {std::size_t{0}, std::size_t{2}}) {
        EXPECT_EQ(window.get(k).spring, c.history.spring) << k;
        EXPECT_EQ(window.get(k).overlap, c.history.overlap) << k;
        EXPECT_EQ(window.get(k).sliding, c.history.sliding) << k;
        EXPECT_EQ(batch.force(k), c.force) << k;
    }
}

// A golden table of contact_force() outputs (LAMMPS-style regression): computed once with
// this implementation and checked to 1e-12 relative, so any change of the law shows up (the
// third state regenerated when the Coulomb limit went from |f_N| to max(f_N, 0)).
struct Golden {
    Vec3 force;
    Real normal_force;
    Vec3 spring;
    bool sliding;
    Real normal_damping, tangential_damping, friction, stiffening, elastic_energy;
};

TEST(ContactLaw, GoldenForces) {
    const ContactParameters pp = steel_pair({0.5, 0.3, 0.2});
    const ContactParameters pw =
        make_contact_parameters(sphere_body(steel, 0.002), rigid_wall_body(), {0.8, 0.4, 0.4});
    const Vec3 n2 = Vec3(0.3, -0.4, 0.5).normalized();
    struct Input {
        const ContactParameters* p;
        ContactKinematics k;
        ContactHistory h;
        Real dt;
    };
    const Input inputs[] = {
        {&pp, {1e-6, Vec3::UnitZ(), Vec3(0.01, 0.0, -0.5), Vec3::Zero()}, {}, 1e-7},
        {&pp,
         {2e-6, Vec3::UnitZ(), Vec3(0.8, 0.3, -0.2), Vec3(0.001, 0.0, 0.002)},
         {Vec3(1e-7, 0, 0), 1.9e-6, false},
         1e-7},
        {&pp,
         {5e-8, Vec3::UnitZ(), Vec3(0.0, 0.05, 0.6), Vec3::Zero()},
         {Vec3(0, 2e-8, 0), 1.1e-7, true},
         1e-7},
        {&pw,
         {3e-6, n2, Vec3(0.2, 0.1, -0.3), Vec3(-0.001, 0.0005, 0.0)},
         {rotate_into_tangent_plane(Vec3(3e-7, -1e-7, 2e-7), n2), 2.95e-6, true},
         5e-8},
        {&pw,
         {1.5e-6, Vec3::UnitX(), Vec3(-0.05, 0.02, -0.01), Vec3::Zero()},
         {Vec3(0, 4e-8, -1e-8), 1.45e-6, false},
         5e-8},
    };
    const Golden golden[] = {
        {{-0.14145904467216922, 0, 10.95846851351261},
         10.95846851351261,
         {1.0000000000000001e-09, 0, 0},
         false,
         3.0467129797037051e-07,
         1.3544928622298044e-10,
         0,
         0,
         1.9460200265213044e-06},
        {{-3.1368167567120531, -1.1057206898298302, 16.629971143320784},
         16.629971143320784,
         {1.8e-07, 2.9999999999999997e-08, 0},
         true,
         5.6817145840853996e-08,
         0,
         1.5424170628016793e-07,
         1.9368140421477995e-09,
         1.1149844372185899e-05},
        // Separating (f_N < 0): no friction, the spring let go (its energy booked as friction).
        {{-0.0, -0.0, -3.403291053392969},
         -3.403291053392969,
         {0, 0, 0},
         true,
         2.0746103296290064e-07,
         0,
         3.3595571051849538e-10,
         -1.6234713589718744e-10,
         1.0878565864408425e-09},
        {{17.392175212642904, -46.700286447787363, 56.596542579204431},
         73.816345453403002,
         {3.4166756848011737e-07, 1.6975355402672749e-07, -6.9197697866688302e-08},
         false,
         2.1363282272647949e-08,
         7.3643364621396847e-08,
         0,
         1.7867093147445894e-08,
         8.8014627945942167e-05},
        {{25.80692613527609, -1.0880343421624641, 0.33583303157700595},
         25.80692613527609,
         {0, 4.1000000000000003e-08, -1.05e-08},
         false,
         1.3185587029787357e-09,
         2.9309921274392146e-10,
         0,
         3.0530016654517998e-10,
         1.5186347084445105e-05},
    };
    const auto near = [](Real a, Real b) {
        return std::abs(a - b) <= 1e-12 * std::abs(b) + 1e-300;
    };
    for (int i = 0; i < 5; ++i) {
        const Input& in = inputs[i];
        const Golden& g = golden[i];
        const ContactForce c = contact_force(*in.p, in.k, in.h, in.dt);
        SCOPED_TRACE(i);
        EXPECT_LE((c.force - g.force).norm(), 1e-12 * g.force.norm());
        EXPECT_PRED2(near, c.normal_force, g.normal_force);
        EXPECT_LE((c.history.spring - g.spring).norm(), 1e-12 * g.spring.norm());
        EXPECT_EQ(c.history.sliding, g.sliding);
        EXPECT_PRED2(near, c.energy.normal_damping, g.normal_damping);
        EXPECT_PRED2(near, c.energy.tangential_damping, g.tangential_damping);
        EXPECT_PRED2(near, c.energy.friction, g.friction);
        EXPECT_PRED2(near, c.energy.tangential_stiffening, g.stiffening);
        EXPECT_PRED2(near, c.elastic_energy, g.elastic_energy);
    }
    // The first state by hand: f_N = k_N d^{3/2} + eta d^{1/4} d', the spring v_t dt.
    const Real d = 1e-6;
    EXPECT_NEAR(
        golden[0].normal_force,
        pp.normal_stiffness * std::pow(d, 1.5) + pp.normal_damping * std::pow(d, 0.25) * 0.5,
        1e-13 * golden[0].normal_force);
    EXPECT_NEAR(golden[0].force.x(),
                -pp.tangential_stiffness * std::sqrt(d) * 1e-9 -
                    pp.tangential_damping * std::pow(d, 0.25) * 0.01,
                1e-13 * std::abs(golden[0].force.x()));
}

}  // namespace
}  // namespace pdamp
