#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/dem/contact_law.hpp"
#include "pdamp/dem/fill.hpp"
#include "pdamp/dem/random.hpp"
#include "pdamp/dem/settle.hpp"
#include "pdamp/dem/world.hpp"

namespace pdamp {
namespace {

/// Steel spheres and an aluminium container, with the pair properties given.
MaterialTable materials(Real restitution, Real mu_s, Real mu_k) {
    MaterialTable t;
    t.add_material({"steel", 7850.0, 210e9, 0.30});
    t.add_material({"aluminium", 2700.0, 70e9, 0.33});
    t.add_material({"acrylic", 1190.0, 3.2e9, 0.35});
    for (const char* other : {"steel", "aluminium", "acrylic"}) {
        t.set_restitution("steel", other, restitution);
        t.set_friction_static("steel", other, mu_s);
        t.set_friction_kinetic("steel", other, mu_k);
    }
    return t;
}

constexpr Real radius = 0.002;

TEST(DemWorld, SettledBedRestsOnTheFloorAndTheWrenchCarriesItsWeight) {
    // mu_k = mu_s: with mu_k < mu_s the contact law keeps a bed from coming fully to rest (see
    // the note in the DEM report); this test is about the walls and the wrench.
    const ContainerGeometry box = ContainerGeometry::box(0.02, 0.02, 0.0085);
    DemWorld world(materials(0.5, 0.3, 0.3), box, "aluminium");
    world.fill(fill_capacity(box, radius), radius, "steel", 3);
    const SettleResult r = settle(world, {.dt = 2e-6, .max_time = 0.3, .min_time = 0.02});
    EXPECT_TRUE(r.at_rest) << "kinetic ratio " << r.kinetic_ratio;
    const Particles& p = world.particles();
    Real weight = 0.0;
    Vec3 gravity_moment = Vec3::Zero();
    for (Index k = 0; k < p.size(); ++k) {
        weight += p.mass[k] * standard_gravity;
        gravity_moment += p.position[k].cross(p.mass[k] * world.options().gravity);
        EXPECT_TRUE(world.container().contains(p.position[k], 0.97 * radius)) << k;
    }
    // At rest the walls carry the bed: the reaction on the container is its weight, and its
    // moment about the container origin is that of the weights.
    // Averaged over 10 ms: the resting bed still vibrates a little about its equilibrium.
    Wrench w;
    for (int s = 0; s < 5000; ++s) {
        world.step(2e-6);
        w.force += world.container_wrench().force / 5000.0;
        w.moment += world.container_wrench().moment / 5000.0;
    }
    EXPECT_NEAR(w.force.z() / -weight, 1.0, 1e-3);
    EXPECT_NEAR(w.force.x() / weight, 0.0, 1e-3);
    EXPECT_NEAR(w.force.y() / weight, 0.0, 1e-3);
    EXPECT_NEAR((w.moment - gravity_moment).norm() / (weight * 0.01), 0.0, 2e-3);
    // Two layers of 20: all of the lower one touch the floor.
    EXPECT_GT(world.wall_contacts_now(), 20);
    const Real per_particle = 2.0 * static_cast<Real>(world.pair_contacts()) / 40.0;
    EXPECT_GT(per_particle, 1.0);
}

/// The ledger's relative residual after 10 ms of a box of colliding, sliding, settling spheres.
EnergyLedger settling_ledger(Real dt) {
    DemWorld world(materials(0.7, 0.3, 0.25), ContainerGeometry::box(0.016, 0.016, 0.02),
                   "aluminium");
    world.fill(30, radius, "steel", 11);
    // Kick them so the run has collisions of every kind (sphere-sphere, walls, sliding).
    Random random(2);
    for (Index k = 0; k < world.particles().size(); ++k) {
        world.particles().velocity[k] = 0.3 * random.in_unit_ball();
        world.particles().angular_velocity[k] = 100.0 * random.in_unit_ball();
    }
    world.evaluate_forces();
    world.reset_energy();
    const auto steps = static_cast<int>(std::llround(0.01 / dt));
    for (int s = 0; s < steps; ++s) {
        world.step(dt);
    }
    return world.energy();
}

TEST(DemWorld, EnergyLedgerClosesInASettlingRun) {
    const EnergyLedger coarse = settling_ledger(2e-7);  // ~80 steps a contact at 0.3 m/s
    const EnergyLedger fine = settling_ledger(1e-7);
    EXPECT_GT(fine.normal_damping, 0.0);
    EXPECT_GT(fine.tangential_damping, 0.0);
    EXPECT_GT(fine.friction, 0.0);
    EXPECT_GT(fine.dissipated(), 0.3 * (fine.initial - fine.potential));  // most of it went
    // Measured 2.0e-4 and 4.0e-5: the predicted-velocity dashpots and the trapezoidal spring
    // terms of the contact law make the balance second order in dt.
    EXPECT_LT(fine.relative_residual(), 1e-4)
        << "residual " << fine.residual() << " J of " << fine.dissipated() << " J dissipated";
    EXPECT_GT(coarse.relative_residual() / fine.relative_residual(), 3.0);
}

/// Largest |E(t) - E(0)| over E(0) for an elastic, frictionless gas of spheres in a box
/// without gravity, over a fixed time.
Real elastic_energy_error(Real dt) {
    DemWorld world(materials(1.0, 0.0, 0.0), ContainerGeometry::box(0.014, 0.014, 0.014),
                   "aluminium", {.gravity = Vec3::Zero()});
    world.fill(20, radius, "steel", 5);
    Random random(8);
    for (Index k = 0; k < world.particles().size(); ++k) {
        world.particles().velocity[k] = 1.0 * random.in_unit_ball();
    }
    world.evaluate_forces();
    world.reset_energy();
    const Real e0 = world.energy().mechanical();
    const auto steps = static_cast<int>(std::llround(2e-3 / dt));
    Real worst = 0.0;
    for (int s = 0; s < steps; ++s) {
        world.step(dt);
        if (s % 4 == 3) {
            worst = std::max(worst, std::abs(world.energy().mechanical() - e0));
        }
    }
    const EnergyLedger e = world.energy();
    EXPECT_EQ(e.friction, 0.0);
    EXPECT_NEAR(e.normal_damping, 0.0, 1e-20);
    return worst / e0;
}

TEST(DemWorld, ElasticFrictionlessRunConservesEnergyToSecondOrder) {
    const Real coarse = elastic_energy_error(4e-7);
    const Real fine = elastic_energy_error(2e-7);
    EXPECT_LT(coarse, 1e-3);
    const Real ratio = coarse / fine;
    EXPECT_GT(ratio, 3.0) << coarse << " " << fine;
    EXPECT_LT(ratio, 5.5) << coarse << " " << fine;
}

// The forces of spinning, moving spheres in contact, as the world's passes compute them (the
// contact points' velocities from v and r w, n x (r w) for a sphere's point at -r n, the
// torques from n x f_T), against contact_force() on the contact's own kinematics: sphere a
// pressed into the floor and sphere b pressed onto a, both spinning about tilted axes, the
// forces evaluated at dt = 0 (u = v, the springs still empty: the dashpots carry the
// tangential force, so a contact point's velocity in error shows; the springs' drift is the
// energy ledger's to check).
TEST(DemWorld, SpinningContactsGiveTheForcesOfTheContactLaw) {
    const MaterialTable table = materials(0.6, 0.4, 0.3);
    DemWorld world(table, ContainerGeometry::box(0.02, 0.02, 0.0085), "aluminium");
    const Vec3 xa(1e-3, -2e-3, -0.5 * 0.0085 + radius - 1e-6);
    const Vec3 axis = Vec3(0.2, -0.1, 1.0).normalized();
    const Vec3 xb = xa + (2.0 * radius - 5e-7) * axis;
    world.add_particle(xa, radius, "steel");
    world.add_particle(xb, radius, "steel");
    Particles& p = world.particles();
    p.velocity[0] = Vec3(0.01, 0.02, -0.03);
    p.velocity[1] = Vec3(-0.02, 0.005, 0.01);
    p.angular_velocity[0] = Vec3(30.0, -20.0, 10.0);
    p.angular_velocity[1] = Vec3(-5.0, 15.0, 40.0);
    world.evaluate_forces();
    ASSERT_EQ(world.pair_contacts(), 1);
    ASSERT_EQ(world.wall_contacts_now(), 1);

    // b on a: the normal from b towards a, overlap 0.5 um.
    const Vec3 n = (xa - xb).normalized();
    const Vec3 va = p.velocity[0] + p.angular_velocity[0].cross(-radius * n);
    const Vec3 vb = p.velocity[1] + p.angular_velocity[1].cross(radius * n);
    const ContactForce pair = contact_force(
        world.pair_parameters(0, 1), {2.0 * radius - (xa - xb).norm(), n, va - vb, Vec3::Zero()},
        ContactHistory{}, 0.0);
    // a on the floor: overlap 1 um, the floor at rest.
    const Vec3 up = Vec3::UnitZ();
    const ContactParameters floor_params = make_contact_parameters(
        sphere_body(table.material("steel"), radius), wall_body(table.material("aluminium")),
        table.pair("steel", "aluminium"));
    const ContactForce floor =
        contact_force(floor_params,
                      {radius - (xa.z() + 0.5 * 0.0085), up,
                       p.velocity[0] + p.angular_velocity[0].cross(-radius * up), Vec3::Zero()},
                      ContactHistory{}, 0.0);
    const Vec3 weight = p.mass[0] * world.options().gravity;
    const Vec3 force_a = weight + pair.force + floor.force;
    const Vec3 torque_a =
        (-radius * n).cross(pair.tangential_force) + (-radius * up).cross(floor.tangential_force);
    const Vec3 force_b = weight - pair.force;
    const Vec3 torque_b = (radius * n).cross(-pair.tangential_force);
    ASSERT_GT(pair.tangential_force.norm(), 1e-3 * pair.normal_force);  // the spins matter
    ASSERT_GT(floor.tangential_force.norm(), 1e-3 * floor.normal_force);
    const auto near = [](const Vec3& a, const Vec3& b) {
        return (a - b).norm() <= 1e-12 * std::max(a.norm(), b.norm());
    };
    EXPECT_TRUE(near(p.force[0], force_a))
        << p.force[0].transpose() << " / " << force_a.transpose();
    EXPECT_TRUE(near(p.torque[0], torque_a))
        << p.torque[0].transpose() << " / " << torque_a.transpose();
    EXPECT_TRUE(near(p.force[1], force_b))
        << p.force[1].transpose() << " / " << force_b.transpose();
    EXPECT_TRUE(near(p.torque[1], torque_b))
        << p.torque[1].transpose() << " / " << torque_b.transpose();
    // The floor's reaction on the container: the opposite of a's floor force.
    EXPECT_TRUE(near(world.container_wrench().force, -floor.force));
}

// The wall pass takes a window of consecutive candidates into its lanes and reads their
// history in place; candidates apart inside a window are lanes that do not touch, and a longer
// gap, another species or a full batch closes the window. Spheres in a row on the floor of a
// moving, turning box, spread apart so that no two meet, touching or hovering in runs of every
// length: first a stretch of one size whose gaps keep one window open past a full batch, then
// gaps that close it and spheres of a second size. Each one must move, bit for bit, as it does
// alone (a lone sphere's contact is a window of one lane: the SIMD loop's scalar remainder),
// and the world's sums must be those of the lone spheres; without rolling resistance and with
// each model of it (the spheres spin).
class WallWindows : public ::testing::TestWithParam<RollingModel> {};

TEST_P(WallWindows, WallContactsAmongApartCandidatesMoveAsLoneSpheres) {
    MaterialTable table = materials(0.5, 0.4, 0.3);
    table.set_rolling_model(GetParam());
    table.set_rolling_friction("steel", "aluminium", 0.02);
    const ContainerGeometry box = ContainerGeometry::box(0.9, 0.02, 0.0085);
    const Real floor_z = -0.5 * 0.0085;
    struct Sphere {
        Vec3 x, v, w;
        Real r;
    };
    std::vector<Sphere> spheres;
    Index resting = 0;
    Real along = -0.44;
    const auto add_group = [&](int gap, Real r) {
        for (int a = 0; a <= gap; ++a) {
            // The first of a group rests on the floor (10 nm, about its weight's overlap), the
            // rest hover 3 um above it (inside the skin: candidates apart until they land).
            const Real height = a == 0 ? r - 1e-8 : r + 3e-6;
            resting += a == 0 ? 1 : 0;
            const auto k = static_cast<Real>(spheres.size());
            spheres.push_back({Vec3(along, 0.0, floor_z + height),
                               Vec3(0.01 * std::sin(k), 0.02 * std::cos(3.0 * k), 0.0),
                               Vec3(40.0 * std::cos(k), 25.0 * std::sin(2.0 * k), 5.0), r});
            along += 0.0055;
        }
    };
    // Gaps of at most the pass's max_gap (4): one window until it spans a batch. Sphere 63
    // hovers and 64 rests (the leading sphere shifts the cycle by one), so that the window
    // closes on the span of the gap (lane 64), not on a full batch.
    add_group(0, radius);
    const int short_gaps[] = {0, 1, 3, 4, 2};
    for (int group = 0; spheres.size() < 90; ++group) {
        add_group(short_gaps[group % 5], radius);
    }
    const int gaps[] = {5, 0, 8, 1, 3, 6, 2};
    for (int group = 0; spheres.size() < 150; ++group) {
        add_group(gaps[group % 7], group % 3 == 1 ? 0.0015 : radius);
    }
    ASSERT_LT(along, 0.44);

    const auto motion_at = [](Real t) {
        RigidMotion m;
        m.velocity = Vec3(0.002, -0.001, 0.0005);
        m.angular_velocity = Vec3(0.0, 0.0, 0.02);
        m.position = t * m.velocity;
        m.rotation = Eigen::AngleAxis<Real>(0.02 * t, Vec3::UnitZ()).toRotationMatrix();
        return m;
    };
    const auto world_of = [&](std::size_t first, std::size_t count) {
        auto world = std::make_unique<DemWorld>(table, box, "aluminium");
        for (std::size_t k = first; k < first + count; ++k) {
            world->add_particle(spheres[k].x, spheres[k].r, "steel");
            world->particles().velocity.back() = spheres[k].v;
            world->particles().angular_velocity.back() = spheres[k].w;
        }
        return world;
    };
    const auto all = world_of(0, spheres.size());
    std::vector<std::unique_ptr<DemWorld>> lone;
    for (std::size_t k = 0; k < spheres.size(); ++k) {
        lone.push_back(world_of(k, 1));
    }
    const Real dt = 1e-6;
    Index contacts = 0;
    for (int step = 1; step <= 1500; ++step) {
        all->set_container_motion(motion_at(step * dt));
        all->step(dt);
        ASSERT_EQ(all->pair_contacts(), 0);
        Index lone_contacts = 0;
        Real worst = 0.0;
        for (auto& world : lone) {
            world->set_container_motion(motion_at(step * dt));
            world->step(dt);
            lone_contacts += world->wall_contacts_now();
            worst = std::max(worst, world->max_wall_overlap_ratio());
        }
        ASSERT_EQ(all->wall_contacts_now(), lone_contacts) << "step " << step;
        ASSERT_EQ(all->max_wall_overlap_ratio(), worst) << "step " << step;
        contacts += lone_contacts;
    }
    const Particles& a = all->particles();
    for (std::size_t k = 0; k < spheres.size(); ++k) {
        const Particles& b = lone[k]->particles();
        const auto i = static_cast<Index>(k);
        for (int c = 0; c < 3; ++c) {
            ASSERT_EQ(a.position[i][c], b.position[0][c]) << "sphere " << k;
            ASSERT_EQ(a.velocity[i][c], b.velocity[0][c]) << "sphere " << k;
            ASSERT_EQ(a.angular_velocity[i][c], b.angular_velocity[0][c]) << "sphere " << k;
        }
    }
    // The sums over contacts, in another order than the lone worlds' sum of them.
    EnergyLedger sum;
    Wrench wrench;
    for (const auto& world : lone) {
        const EnergyLedger e = world->energy();
        sum.normal_damping += e.normal_damping;
        sum.tangential_damping += e.tangential_damping;
        sum.friction += e.friction;
        sum.tangential_stiffening += e.tangential_stiffening;
        sum.separation += e.separation;
        sum.wall_work += e.wall_work;
        sum.rolling += e.rolling;
        wrench.force += world->container_wrench().force;
        wrench.moment += world->container_wrench().moment;
    }
    const EnergyLedger e = all->energy();
    const auto near = [](Real x, Real y) { return std::abs(x - y) <= 1e-12 * std::abs(y); };
    EXPECT_TRUE(near(e.normal_damping, sum.normal_damping));
    EXPECT_TRUE(near(e.tangential_damping, sum.tangential_damping));
    EXPECT_TRUE(near(e.friction, sum.friction));
    EXPECT_TRUE(near(e.tangential_stiffening, sum.tangential_stiffening));
    EXPECT_TRUE(near(e.separation, sum.separation));
    EXPECT_TRUE(near(e.wall_work, sum.wall_work));
    EXPECT_TRUE(near(e.rolling, sum.rolling));
    EXPECT_EQ(sum.rolling > 0.0, GetParam() != RollingModel::none);  // the spins roll
    EXPECT_LE((all->container_wrench().force - wrench.force).norm(), 1e-12 * wrench.force.norm());
    EXPECT_LE((all->container_wrench().moment - wrench.moment).norm(),
              1e-12 * wrench.moment.norm());
    EXPECT_GT(sum.friction, 0.0);    // some slide
    EXPECT_GT(sum.separation, 0.0);  // the landing spheres bounce off again
    EXPECT_GT(sum.wall_work, 0.0);   // the walls move
    // The resting spheres touch throughout, the hovering ones only after they land (3 um falls
    // in 0.8 ms, and they bounce): the windows hold apart candidates between contacts.
    EXPECT_GE(contacts, resting * 1500);
    EXPECT_LT(contacts, (resting + static_cast<Index>(spheres.size())) * 1500 / 2);
}

INSTANTIATE_TEST_SUITE_P(Rolling, WallWindows,
                         ::testing::Values(RollingModel::none, RollingModel::cdt,
                                           RollingModel::epsd2));

// The pair pass likewise: stacks of two spinning spheres in a row on the floor, far enough
// apart that only the two of a stack meet, in runs of one size and then of two sizes (windows
// of many lanes that the kinds close). Each stack must move, bit for bit, as it does alone
// (one lane), with each rolling model.
class PairWindows : public ::testing::TestWithParam<RollingModel> {};

TEST_P(PairWindows, PairContactsMoveAsLoneStacks) {
    MaterialTable table = materials(0.5, 0.4, 0.3);
    table.set_rolling_model(GetParam());
    table.set_rolling_friction("steel", "steel", 0.02);
    table.set_rolling_friction("steel", "aluminium", 0.01);
    const ContainerGeometry box = ContainerGeometry::box(0.9, 0.02, 0.0085);
    const Real floor_z = -0.5 * 0.0085;
    constexpr int stacks = 110;
    const auto world_of = [&](int first, int count) {
        auto world = std::make_unique<DemWorld>(table, box, "aluminium");
        for (int s = first; s < first + count; ++s) {
            // Stacks 80 on: every third of the smaller size (another kind of pair).
            const Real r = s >= 80 && s % 3 == 0 ? 0.0015 : radius;
            const Real t = 0.7 * s;
            const Vec3 bottom(-0.44 + 0.0075 * s, 0.0, floor_z + r - 1e-8);
            const Vec3 axis = Vec3(0.1 * std::sin(t), 0.1 * std::cos(t), 1.0).normalized();
            world->add_particle(bottom, r, "steel");
            world->add_particle(bottom + (2.0 * r - 2e-8) * axis, r, "steel");
            Particles& p = world->particles();
            const std::size_t b = p.velocity.size() - 2;
            p.velocity[b + 1] = Vec3(0.01 * std::cos(t), -0.01, 0.0);
            p.angular_velocity[b] = Vec3(30.0 * std::cos(t), 20.0, -5.0);
            p.angular_velocity[b + 1] = Vec3(-10.0, 40.0 * std::sin(t), 8.0);
        }
        return world;
    };
    const auto all = world_of(0, stacks);
    std::vector<std::unique_ptr<DemWorld>> lone;
    for (int s = 0; s < stacks; ++s) {
        lone.push_back(world_of(s, 1));
    }
    for (int step = 1; step <= 1000; ++step) {
        all->step(1e-6);
        Index pairs = 0;
        for (auto& world : lone) {
            world->step(1e-6);
            pairs += world->pair_contacts();
        }
        ASSERT_EQ(all->pair_contacts(), pairs) << "step " << step;
    }
    ASSERT_EQ(all->pair_contacts(), stacks);  // the stacks still stand
    const Particles& a = all->particles();
    EnergyLedger sum;
    for (int s = 0; s < stacks; ++s) {
        const Particles& b = lone[static_cast<std::size_t>(s)]->particles();
        for (int k = 0; k < 2; ++k) {
            const Index i = 2 * s + k;
            for (int c = 0; c < 3; ++c) {
                ASSERT_EQ(a.position[i][c], b.position[k][c]) << "stack " << s;
                ASSERT_EQ(a.velocity[i][c], b.velocity[k][c]) << "stack " << s;
                ASSERT_EQ(a.angular_velocity[i][c], b.angular_velocity[k][c]) << "stack " << s;
            }
        }
        sum.rolling += lone[static_cast<std::size_t>(s)]->energy().rolling;
    }
    EXPECT_NEAR(all->energy().rolling, sum.rolling, 1e-12 * sum.rolling);
    EXPECT_EQ(sum.rolling > 0.0, GetParam() != RollingModel::none);
}

INSTANTIATE_TEST_SUITE_P(Rolling, PairWindows,
                         ::testing::Values(RollingModel::none, RollingModel::cdt,
                                           RollingModel::epsd2));

// A blow-up stops the run at the step it happens, naming the particle, the step and the time:
// a speed that overflows (the final kick's check) and a position that does (the drift's,
// before the neighbour grid takes it).
TEST(DemWorld, ParticleLeavingTheFiniteNumbersStopsTheRunWithStepTimeAndIndex) {
    const auto world_of_four = [] {
        auto world = std::make_unique<DemWorld>(
            materials(0.5, 0.4, 0.3), ContainerGeometry::box(0.02, 0.02, 0.0085), "aluminium");
        for (int k = 0; k < 4; ++k) {
            world->add_particle(Vec3(-0.006 + 0.004 * k, 0.0, 0.0), radius, "steel");
        }
        for (int s = 0; s < 5; ++s) {
            world->step(1e-6);
        }
        return world;
    };
    const auto expect_stop = [](DemWorld& world, const char* particle) {
        try {
            world.step(1e-6);
            ADD_FAILURE() << "no error";
        } catch (const RunError& error) {
            const std::string message = error.what();
            EXPECT_NE(message.find(particle), std::string::npos) << message;
            EXPECT_NE(message.find("step 6 "), std::string::npos) << message;
            EXPECT_NE(message.find("t = 6e-06 s"), std::string::npos) << message;
            EXPECT_NE(message.find("dt = 1e-06 s"), std::string::npos) << message;
        }
    };
    const Real largest = std::numeric_limits<Real>::max();
    // At the largest finite speed particle 2 drifts far out of the box, still a finite
    // position, and the wall's force on it overflows its speed.
    const auto fast = world_of_four();
    fast->particles().velocity[2] = Vec3(0.0, largest, 0.0);
    expect_stop(*fast, "particle 2 ");
    // At the largest position, particle 3's drift overflows it at a finite speed.
    const auto far = world_of_four();
    far->particles().position[3] = Vec3(largest, 0.0, 0.0);
    far->particles().velocity[3] = Vec3(1e300, 0.0, 0.0);
    expect_stop(*far, "particle 3 ");
    EXPECT_TRUE(std::isinf(far->particles().position[3].x()));
    EXPECT_TRUE(std::isfinite(far->particles().velocity[3].x()));
}

TEST(DemWorld, SameSeedGivesBitIdenticalTrajectories) {
    auto run = [](std::uint64_t seed) {
        const ContainerGeometry cylinder = ContainerGeometry::cylinder(0.02, 0.0085);
        DemWorld world(materials(0.8, 0.3, 0.25), cylinder, "aluminium");
        world.fill(fill_capacity(cylinder, radius) - 3, radius, "steel", seed);
        RigidMotion m;
        for (int s = 0; s < 4000; ++s) {
            const Real t = (s + 1) * 2e-6;
            m.position = Vec3(2e-4 * std::sin(900.0 * t), 0.0, 3e-4 * std::sin(1300.0 * t));
            m.velocity = Vec3(0.18 * std::cos(900.0 * t), 0.0, 0.39 * std::cos(1300.0 * t));
            m.angular_velocity = Vec3(0.0, 2.0 * std::cos(700.0 * t), 0.0);
            m.rotation = rotation_from_vector(Vec3(0.0, 2.0 / 700.0 * std::sin(700.0 * t), 0.0));
            world.set_container_motion(m);
            world.step(2e-6);
        }
        return world;
    };
    const DemWorld a = run(9);
    const DemWorld b = run(9);
    const DemWorld c = run(10);
    auto same = [](const std::vector<Vec3>& x, const std::vector<Vec3>& y) {
        return x.size() == y.size() &&
               std::memcmp(x.data(), y.data(), x.size() * sizeof(Vec3)) == 0;
    };
    const Particles& pa = a.particles();
    const Particles& pb = b.particles();
    EXPECT_TRUE(same(pa.position, pb.position));
    EXPECT_TRUE(same(pa.velocity, pb.velocity));
    EXPECT_TRUE(same(pa.angular_velocity, pb.angular_velocity));
    EXPECT_TRUE(same(pa.force, pb.force));
    EXPECT_TRUE(same(pa.torque, pb.torque));
    EXPECT_EQ(std::memcmp(&a.container_wrench(), &b.container_wrench(), sizeof(Wrench)), 0);
    EXPECT_EQ(a.energy().friction, b.energy().friction);
    EXPECT_FALSE(same(pa.position, c.particles().position));
}

TEST(DemWorld, ContactHistorySurvivesNeighbourRebuilds) {
    // The listed pairs differ with the skin and the list is rebuilt at other times, but the
    // touching pairs, their order and their carried-over springs must not: two skins give
    // bit-identical trajectories only if every rebuild hands each contact its own history.
    auto run = [](Real skin) {
        const ContainerGeometry box = ContainerGeometry::box(0.02, 0.02, 0.0085);
        DemWorld world(materials(0.6, 0.4, 0.3), box, "aluminium", {.skin = skin});
        world.fill(fill_capacity(box, radius) - 2, radius, "steel", 21);
        RigidMotion m;
        for (int s = 0; s < 20000; ++s) {
            const Real t = (s + 1) * 2e-6;
            m.position = Vec3(1e-3 * std::sin(400.0 * t), 5e-4 * std::sin(300.0 * t), 0.0);
            m.velocity = Vec3(0.4 * std::cos(400.0 * t), 0.15 * std::cos(300.0 * t), 0.0);
            world.set_container_motion(m);
            world.step(2e-6);
        }
        return world;
    };
    const DemWorld thin = run(1e-4);
    const DemWorld thick = run(8e-4);
    EXPECT_GT(thin.neighbours().builds(), 3 * thick.neighbours().builds());
    EXPECT_GT(thick.neighbours().builds(), 3);
    EXPECT_GT(thin.energy().friction, 0.0);
    const Particles& a = thin.particles();
    const Particles& b = thick.particles();
    EXPECT_EQ(std::memcmp(a.position.data(), b.position.data(), a.position.size() * sizeof(Vec3)),
              0);
    EXPECT_EQ(std::memcmp(a.angular_velocity.data(), b.angular_velocity.data(),
                          a.angular_velocity.size() * sizeof(Vec3)),
              0);
}

TEST(DemWorld, WallVelocityIsGalileanAndRotationUsesOmegaCrossR) {
    // A bed in a container gliding at constant velocity V, the particles starting with V too,
    // moves as the bed at rest, shifted by V t: the walls' velocities enter only relative to
    // the particles'.
    const ContainerGeometry box = ContainerGeometry::box(0.016, 0.016, 0.0085);
    const Vec3 glide(0.7, -0.4, 0.0);
    auto run = [&](bool moving) {
        DemWorld world(materials(0.6, 0.4, 0.3), box, "aluminium");
        world.fill(fill_capacity(box, radius), radius, "steel", 5);
        if (moving) {
            for (Vec3& v : world.particles().velocity) {
                v = glide;
            }
        }
        RigidMotion m;
        for (int s = 0; s < 6000; ++s) {
            if (moving) {
                m.position = (s + 1) * 2e-6 * glide;
                m.velocity = glide;
            }
            world.set_container_motion(m);
            world.step(2e-6);
        }
        return world;
    };
    const DemWorld rest = run(false);
    const DemWorld glider = run(true);
    Real worst = 0.0;
    for (Index k = 0; k < rest.particles().size(); ++k) {
        const Vec3 shifted = glider.particles().position[k] - glider.container_motion().position;
        worst = std::max(worst, (shifted - rest.particles().position[k]).norm());
    }
    // Rounding differs (positions carry V t) and the bed's collisions amplify it (to a few
    // 1e-7 m over the 6000 steps); a wall velocity taken wrongly would put the two beds
    // millimetres apart.
    EXPECT_LT(worst, 1e-6);
    // The bed has landed (floor contacts), and the gliding walls did work on it.
    EXPECT_GE(rest.wall_contacts_now(), 10);
    EXPECT_GT(std::abs(glider.energy().wall_work), 1e-7);

    // A sphere resting on the floor of a container spinning about its axis is dragged along by
    // friction until it turns with the floor: its velocity becomes omega x r.
    DemWorld spin(materials(0.5, 0.5, 0.5), ContainerGeometry::cylinder(0.04, 0.0085), "aluminium");
    spin.add_particle(Vec3(0.01, 0.0, -0.00425 + radius - 2e-7), radius, "steel");
    RigidMotion m;
    const Real omega = 10.0;
    for (int s = 0; s < 60000; ++s) {
        const Real t = (s + 1) * 2e-6;
        m.angular_velocity = Vec3(0.0, 0.0, omega);
        m.rotation = rotation_from_vector(Vec3(0.0, 0.0, omega * t));
        spin.set_container_motion(m);
        spin.step(2e-6);
    }
    const Vec3 x = spin.particles().position[0];
    const Vec3 floor_velocity = m.velocity_at(x - Vec3(0.0, 0.0, radius));
    // Rolling without slip on the floor, in the rotating frame the sphere still drifts slowly
    // (no rolling resistance), so compare the contact point's velocity with the floor's.
    const Vec3 contact_velocity = spin.particles().velocity[0] +
                                  spin.particles().angular_velocity[0].cross(Vec3(0, 0, -radius));
    EXPECT_NEAR((contact_velocity - floor_velocity).norm(), 0.0, 1e-3 * floor_velocity.norm());
    EXPECT_GT(floor_velocity.norm(), 0.05);
}

/// Shakes a full box along all three axes and about two, at up to ~50 g.
TEST(DemWorld, HardShakingLosesNoParticle) {
    const ContainerGeometry box = ContainerGeometry::box(0.024, 0.024, 0.0085);
    DemWorld world(materials(0.9, 0.3, 0.25), box, "aluminium");
    world.fill(fill_capacity(box, radius), radius, "steel", 4);
    const Real dt = 5e-7;
    RigidMotion m;
    Real worst = 0.0;
    const Vec3 amp(1.5e-3, 1.2e-3, 1e-3);                      // m
    const Vec3 omega(2 * pi * 80, 2 * pi * 95, 2 * pi * 110);  // amp omega^2: 379, 428, 478 m/s^2
    const Real tilt = 0.05;                                    // rad, at 40 and 47 Hz
    for (int s = 0; s < 60000; ++s) {
        const Real t = (s + 1) * dt;
        for (int a = 0; a < 3; ++a) {
            m.position[a] = amp[a] * std::sin(omega[a] * t);
            m.velocity[a] = amp[a] * omega[a] * std::cos(omega[a] * t);
        }
        const Vec3 theta(tilt * std::sin(2 * pi * 40 * t), tilt * std::sin(2 * pi * 47 * t), 0);
        m.rotation = rotation_from_vector(theta);
        m.angular_velocity = Vec3(tilt * 2 * pi * 40 * std::cos(2 * pi * 40 * t),
                                  tilt * 2 * pi * 47 * std::cos(2 * pi * 47 * t), 0.0);
        world.set_container_motion(m);
        world.step(dt);
        worst = std::max(worst, world.max_wall_overlap_ratio());
    }
    Index escaped = 0;
    for (Index k = 0; k < world.particles().size(); ++k) {
        escaped += box.contains(m.to_body(world.particles().position[k]), 0.0) ? 0 : 1;
    }
    EXPECT_EQ(escaped, 0);
    EXPECT_LT(worst, 0.03);
    const EnergyLedger e = world.energy();
    // The walls did the work that drove the bed; the ledger books it, so the balance closes.
    // Measured (60 spheres): worst wall overlap 0.56 % of the radius, wall work 0.145 J,
    // relative residual 1.9e-3.
    EXPECT_GT(e.wall_work, 1e-2);
    EXPECT_LT(e.relative_residual(), 1e-2);

    EXPECT_GT(worst, 0.0);
}

TEST(DemWorld, WallCandidatesFindEveryWallContact) {
    // The wall pass tests only the (particle, feature) candidates listed at the last
    // neighbour-list build; in a shaken, tilting box and cylinder, with a thin skin so that
    // the container's own motion forces rebuilds, every step's wall contacts must be those
    // wall_contacts() finds for every particle and feature.
    for (const ContainerGeometry& g : {ContainerGeometry::box(0.016, 0.016, 0.0085),
                                       ContainerGeometry::cylinder(0.02, 0.0085)}) {
        DemWorld world(materials(0.8, 0.3, 0.25), g, "aluminium", {.skin = 5e-5});
        world.fill(fill_capacity(g, radius) - 2, radius, "steel", 6);
        const Real dt = 1e-6;
        RigidMotion m;
        Index mismatches = 0;
        Index total = 0;
        for (int s = 0; s < 8000; ++s) {
            const Real t = (s + 1) * dt;
            m.position = Vec3(8e-4 * std::sin(700.0 * t), 5e-4 * std::sin(900.0 * t),
                              6e-4 * std::sin(1100.0 * t));
            m.velocity = Vec3(0.56 * std::cos(700.0 * t), 0.45 * std::cos(900.0 * t),
                              0.66 * std::cos(1100.0 * t));
            m.rotation = rotation_from_vector(Vec3(0.04 * std::sin(300.0 * t), 0.0, 0.0));
            m.angular_velocity = Vec3(12.0 * std::cos(300.0 * t), 0.0, 0.0);
            world.set_container_motion(m);
            world.step(dt);
            Index expected = 0;
            const Particles& p = world.particles();
            for (Index k = 0; k < p.size(); ++k) {
                expected += wall_contacts(g, m.to_body(p.position[k]), p.radius[k]).count;
            }
            mismatches += expected != world.wall_contacts_now() ? 1 : 0;
            total += expected;
        }
        EXPECT_EQ(mismatches, 0);
        EXPECT_GT(total, 2000);  // the falling bed lands and is thrown at the walls
        EXPECT_GT(world.neighbours().builds(), 10);
    }
}

TEST(DemWorld, ContactListFindsEveryTouchingPair) {
    // The pair pass tests only the contact list's entries (pair_contacts.hpp: the neighbour
    // list's pairs near contact at its last build); in a shaken box, with the automatic and a
    // thin skin, every step's pair contacts must be the pairs that touch by brute force.
    for (const Real skin : {0.0, 1e-4}) {
        const ContainerGeometry box = ContainerGeometry::box(0.03, 0.024, 0.0085);
        DemWorld world(materials(0.8, 0.3, 0.25), box, "aluminium", {.skin = skin});
        world.fill(fill_capacity(box, radius) - 2, radius, "steel", 12);
        const Real dt = 1e-6;
        RigidMotion m;
        Index mismatches = 0;
        Index total = 0;
        for (int s = 0; s < 10000; ++s) {
            const Real t = (s + 1) * dt;
            m.position = Vec3(8e-4 * std::sin(700.0 * t), 0.0, 6e-4 * std::sin(1100.0 * t));
            m.velocity = Vec3(0.56 * std::cos(700.0 * t), 0.0, 0.66 * std::cos(1100.0 * t));
            world.set_container_motion(m);
            world.step(dt);
            const auto expected =
                static_cast<Index>(brute_force_pairs(world.particles(), 0.0).size());
            mismatches += expected != world.pair_contacts() ? 1 : 0;
            total += expected;
        }
        EXPECT_EQ(mismatches, 0) << "skin " << skin;
        EXPECT_GT(total, 10000);  // the bed lands and packs
        EXPECT_GT(world.contact_list().builds(), world.neighbours().builds());
        EXPECT_LT(world.contact_list().size(), world.neighbours().pairs().size());
    }
}

TEST(DemWorld, ImpactorReboundsFromTheRigidPlateWithThePairsRestitution) {
    const Real e = 0.8;
    DemWorld world(materials(e, 0.4, 0.4), ContainerGeometry::box(0.02, 0.02, 0.01), "aluminium",
                   {.gravity = Vec3::Zero()});
    const Real r = 0.00635;
    const Real v = 4.41;
    world.set_impactor(r, "steel", "acrylic", Vec3(0.0, 0.0, 0.0025 + r + 1e-6),
                       Vec3(0.0, 0.0, -v));
    world.set_plate_surface(Vec3(0.0, 0.0, 0.0025), Vec3::Zero());
    const Real dt = 5e-8;
    Vec3 impulse = Vec3::Zero();
    Real peak = 0.0;
    for (int s = 0; s < 40000; ++s) {
        world.step(dt);
        impulse += dt * world.plate_force();
        peak = std::max(peak, -world.plate_force().z());
    }
    const Impactor& imp = *world.impactor();
    EXPECT_GT(imp.velocity.z(), 0.0);
    EXPECT_NEAR(imp.velocity.z() / v, e, 0.005 * e);
    // The plate took the opposite of the ball's momentum change (to the step's rectangle sum).
    EXPECT_NEAR(impulse.z(), -imp.mass * (imp.velocity.z() + v), 1e-3 * imp.mass * v);
    EXPECT_GT(peak, 100.0);
}

TEST(DemWorld, ImpactorOnAMovingPlateReboundsRelativeToIt) {
    // The plate surface rising at u: the ball's speed relative to it is reversed times e.
    const Real e = 0.8;
    DemWorld world(materials(e, 0.4, 0.4), ContainerGeometry::box(0.02, 0.02, 0.01), "aluminium",
                   {.gravity = Vec3::Zero()});
    const Real r = 0.00635;
    const Real v = 3.0;
    const Real u = 1.0;
    const Real dt = 5e-8;
    world.set_impactor(r, "steel", "acrylic", Vec3(0.0, 0.0, r + 1e-6), Vec3(0.0, 0.0, -v));
    Real plate = 0.0;
    for (int s = 0; s < 40000; ++s) {
        plate += u * dt;
        world.set_plate_surface(Vec3(0.0, 0.0, plate), Vec3(0.0, 0.0, u));
        world.step(dt);
    }
    const Impactor& imp = *world.impactor();
    EXPECT_NEAR((imp.velocity.z() - u) / (v + u), e, 0.005 * e);
    // The plate did work on the ball (it hit it while moving up); the ledger books it.
    const EnergyLedger l = world.energy();
    EXPECT_GT(l.plate_work, 0.0);
    EXPECT_LT(l.relative_residual(), 1e-4);
}

}  // namespace
// A bed's contact state carried into a new world of the same particles: its resting contacts
// keep their tangential springs (the bed's friction), so the new world goes on as the old one
// does; with its springs at zero the bed slips until it has taken its friction up again.
TEST(DemWorld, RestoredContactsKeepTheBedsFriction) {
    const ContainerGeometry box = ContainerGeometry::box(0.016, 0.016, 0.0085);
    DemWorld settled(materials(0.5, 0.3, 0.3), box, "aluminium");
    settled.fill(fill_capacity(box, radius), radius, "steel", 4);
    (void)settle(settled, {.dt = 2e-6, .max_time = 0.1, .min_time = 0.02});
    const ContactSnapshot snapshot = settled.contact_snapshot();
    ASSERT_EQ(snapshot.pairs.size(), static_cast<std::size_t>(settled.pair_contacts()));
    ASSERT_EQ(snapshot.walls.size(), static_cast<std::size_t>(settled.wall_contacts_now()));
    Real spring_energy = 0.0;
    for (const std::vector<ContactRecord>* records : {&snapshot.pairs, &snapshot.walls}) {
        for (const ContactRecord& r : *records) {
            spring_energy += r.history.spring.squaredNorm();
        }
    }
    ASSERT_GT(spring_energy, 0.0) << "a resting bed's contacts hold tangential springs";

    auto copy = [&](bool with_contacts) {
        auto world = std::make_unique<DemWorld>(materials(0.5, 0.3, 0.3), box, "aluminium");
        for (Index k = 0; k < settled.particles().size(); ++k) {
            world->add_particle(settled.particles().position[k], radius, "steel");
            world->particles().velocity[k] = settled.particles().velocity[k];
            world->particles().angular_velocity[k] = settled.particles().angular_velocity[k];
        }
        if (with_contacts) {
            world->restore_contacts(snapshot);
        }
        world->evaluate_forces();
        return world;
    };
    const std::unique_ptr<DemWorld> kept = copy(true);
    const std::unique_ptr<DemWorld> lost = copy(false);
    // The springs' energy is the settled world's (the same overlaps and springs, to the
    // rounding of re-evaluating the overlaps); without them only the normal springs' is left.
    const Real elastic = settled.energy().elastic;
    EXPECT_NEAR(kept->energy().elastic, elastic, 1e-9 * elastic);
    EXPECT_LT(lost->energy().elastic, 0.99 * elastic);  // measured: 2 % less
    for (int s = 0; s < 2000; ++s) {
        for (DemWorld* w : {&settled, kept.get(), lost.get()}) {
            w->step(2e-6);
        }
    }
    Real kept_apart = 0.0, lost_apart = 0.0;
    for (Index k = 0; k < settled.particles().size(); ++k) {
        const Vec3& x = settled.particles().position[k];
        kept_apart = std::max(kept_apart, (kept->particles().position[k] - x).norm());
        lost_apart = std::max(lost_apart, (lost->particles().position[k] - x).norm());
    }
    // Measured: 2e-16 m apart with the contacts kept, 3e-9 m without.
    EXPECT_LT(kept_apart, 1e-3 * lost_apart);
    // Restoring checks what it is given.
    ContactSnapshot swapped = snapshot;
    std::swap(swapped.pairs.front().first, swapped.pairs.front().second);
    EXPECT_THROW(copy(false)->restore_contacts(swapped), RunError);
}

// A sphere thrown at a wall faster than the step resolves: the run stops at the step its
// overlap passes a tenth of the radius, naming the particle, the wall, the step and dt; at a
// step that resolves the contact, the watch holds its steps per contact.
TEST(DemWorld, ContactBeyondHertzValidityStopsTheRunAndNamesIt) {
    const ContainerGeometry box = ContainerGeometry::box(0.02, 0.02, 0.02);
    const auto thrown = [&](Real dt) {
        DemWorld world(materials(0.5, 0.3, 0.3), box, "aluminium", {.gravity = Vec3::Zero()});
        world.add_particle(Vec3(0.0, 0.0, -0.01 + radius + 1e-6), radius, "steel");
        world.particles().velocity[0] = Vec3(0.0, 0.0, -50.0);
        for (int s = 0; s < 200; ++s) {
            world.step(dt);
        }
        return world.contact_watch();
    };
    try {
        (void)thrown(1e-5);
        ADD_FAILURE() << "a sphere 5e-4 m into the floor within a step passed";
    } catch (const RunError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("particle 0 with wall"), std::string::npos) << message;
        EXPECT_NE(message.find("at step 1 "), std::string::npos) << message;
        EXPECT_NE(message.find("dt = 1e-05 s"), std::string::npos) << message;
    }
    const Real dt = 1e-8;
    const ContactWatch watch = thrown(dt);
    EXPECT_EQ(watch.shortest_contact_kind, "particle-wall");
    // Hertz's time at 50 m/s, steel on aluminium: 2.868 (m^2 / (R E*^2 v))^{1/5}.
    const Real mass = 7850.0 * 4.0 / 3.0 * pi * radius * radius * radius;
    const Real e_star = 1.0 / ((1.0 - 0.09) / 210e9 + (1.0 - 0.33 * 0.33) / 70e9);
    const Real hertz = 2.86827 * std::pow(mass * mass / (radius * e_star * e_star * 50.0), 0.2);
    EXPECT_NEAR(watch.shortest_contact_time_s, hertz, 1e-3 * hertz);
}

}  // namespace pdamp
