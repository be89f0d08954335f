// Rolling resistance (contact_law.hpp, "Rolling resistance"): a sphere rolling on a plane stops
// where CDT's constant deceleration (5/7) mu_r g puts it, EPSD2's spring loads at k_r and is
// limited at mu_r R* N, neither creates energy, and the batched law equals the scalar one.

#include <cmath>

#include <gtest/gtest.h>

#include "pdamp/core/constants.hpp"
#include "pdamp/dem/contact_law.hpp"
#include "pdamp/dem/rolling_stop.hpp"

namespace pdamp {
namespace {

const Material steel{"steel", 7850.0, 210e9, 0.30};
const Material aluminium{"aluminium", 2700.0, 70e9, 0.33};

RollingStop rolling_on_aluminium(RollingModel model, Real mu_r, Real speed) {
    return {.sphere = steel,
            .floor = aluminium,
            .pair = {0.85, 0.35, 0.30, mu_r, model},
            .radius = 0.002,
            .speed = speed};
}

TEST(RollingResistance, CdtSphereStopsAtTheConstantDecelerationDistance) {
    for (const auto& [mu_r, speed] : {std::pair{0.05, 0.1}, std::pair{0.02, 0.05}}) {
        const RollingStopResult r =
            simulate_rolling_stop(rolling_on_aluminium(RollingModel::cdt, mu_r, speed));
        const Real distance = 7.0 * speed * speed / (10.0 * mu_r * standard_gravity);
        const Real time = speed / (5.0 / 7.0 * mu_r * standard_gravity);
        EXPECT_NEAR(r.stop_distance_m, distance, 0.01 * distance) << mu_r;
        EXPECT_NEAR(r.stop_time_s, time, 0.01 * time) << mu_r;
        // The kinetic energy went into the rolling resistance (and nowhere else to speak of).
        const Real lost = r.kinetic_energy_before_j - r.kinetic_energy_after_j;
        EXPECT_GT(r.rolling_loss_j, 0.0);
        EXPECT_NEAR(r.rolling_loss_j, lost, 0.02 * lost) << mu_r;
        EXPECT_LT(std::abs(r.energy_residual_j), 1e-3 * lost) << mu_r;
    }
}

TEST(RollingResistance, Epsd2StopsAsCdtWhereItsSpringIsNegligible) {
    const RollingStopResult r =
        simulate_rolling_stop(rolling_on_aluminium(RollingModel::epsd2, 0.05, 0.1));
    const Real distance = 7.0 * 0.1 * 0.1 / (10.0 * 0.05 * standard_gravity);
    EXPECT_NEAR(r.stop_distance_m, distance, 0.02 * distance);
    EXPECT_LT(r.kinetic_energy_after_j, 1e-3 * r.kinetic_energy_before_j);
    EXPECT_GT(r.rolling_loss_j, 0.0);
}

/// A resting steel sphere pressed on an aluminium wall, turning at `spin` about y.
ContactParameters pressed(RollingModel model, Real mu_r) {
    return make_contact_parameters(sphere_body(steel, 0.002), wall_body(aluminium),
                                   {0.85, 0.35, 0.30, mu_r, model});
}

TEST(RollingResistance, Epsd2SpringLoadsAtItsStiffnessAndIsLimitedAtMuRRN) {
    const ContactParameters p = pressed(RollingModel::epsd2, 0.01);
    const Real d = 1e-8;
    const Real dt = 1e-7;
    const Vec3 spin(0.0, 0.1, 0.0);  // a turn per step well below the limit
    ContactHistory h;
    const ContactForce first =
        contact_force(p, {d, Vec3::UnitZ(), Vec3::Zero(), Vec3::Zero(), spin}, h, dt);
    // k_r = k_t R*^2 with Mindlin's k_t = 8 G* sqrt(R* d): one step turns the spring by w dt.
    const Real g_star = 1.0 / (2.0 * (2.0 - 0.30) * (1.0 + 0.30) / 210e9 +
                               2.0 * (2.0 - 0.33) * (1.0 + 0.33) / 70e9);
    const Real k_r = 8.0 * g_star * std::sqrt(0.002 * d) * 0.002 * 0.002;
    EXPECT_NEAR(first.rolling_torque.y(), -k_r * 0.1 * dt, 1e-9 * k_r * 0.1 * dt);
    EXPECT_EQ(first.rolling_torque.x(), 0.0);
    // Held turning, it reaches the full mobilisation torque mu_r R* N and stays there.
    for (int s = 0; s < 100000; ++s) {
        h = contact_force(p, {d, Vec3::UnitZ(), Vec3::Zero(), Vec3::Zero(), spin}, h, dt).history;
    }
    const ContactForce held =
        contact_force(p, {d, Vec3::UnitZ(), Vec3::Zero(), Vec3::Zero(), spin}, h, dt);
    EXPECT_NEAR(held.rolling_torque.norm(), 0.01 * 0.002 * held.normal_force,
                1e-12 * held.normal_force);
    EXPECT_LT(held.rolling_torque.y(), 0.0);
    // Mobilised, the torque's work is dissipated: positive.
    EXPECT_GT(held.energy.rolling, 0.0);
    // Twisting (a spin about the normal) is not rolling.
    const ContactForce twist = contact_force(
        p, {d, Vec3::UnitZ(), Vec3::Zero(), Vec3::Zero(), Vec3(0.0, 0.0, 5.0)}, {}, dt);
    EXPECT_EQ(twist.rolling_torque, Vec3::Zero());
}

TEST(RollingResistance, CdtTorqueOpposesTheRotationAndNeverReversesIt) {
    const ContactParameters p = pressed(RollingModel::cdt, 0.01);
    const Real d = 1e-8;
    const Real dt = 1e-7;
    const ContactForce fast = contact_force(
        p, {d, Vec3::UnitZ(), Vec3::Zero(), Vec3::Zero(), Vec3(4.0, -3.0, 0.0)}, {}, dt);
    const Vec3 expected = -0.01 * 0.002 * fast.normal_force * Vec3(0.8, -0.6, 0.0);
    EXPECT_NEAR((fast.rolling_torque - expected).norm(), 0.0, 1e-12 * expected.norm());
    EXPECT_GT(fast.energy.rolling, 0.0);
    // A rotation the full torque would reverse within the step is only stopped: I* |w| / dt.
    const Real slow = 1e-9;
    const ContactForce stopped = contact_force(
        p, {d, Vec3::UnitZ(), Vec3::Zero(), Vec3::Zero(), Vec3(slow, 0.0, 0.0)}, {}, dt);
    const Real inertia = 0.4 * sphere_body(steel, 0.002).mass * 0.002 * 0.002;
    EXPECT_NEAR(stopped.rolling_torque.x(), -inertia * slow / dt, 1e-12 * inertia * slow / dt);
    const ContactForce still =
        contact_force(p, {d, Vec3::UnitZ(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}, {}, dt);
    EXPECT_EQ(still.rolling_torque, Vec3::Zero());
}

TEST(RollingResistance, BatchEqualsTheScalarLawBitForBit) {
    for (const RollingModel model : {RollingModel::cdt, RollingModel::epsd2}) {
        const ContactParameters p = pressed(model, 0.02);
        ContactBatch batch;
        ContactHistories histories;
        std::vector<ContactKinematics> contacts;
        std::vector<ContactHistory> kept;
        for (int k = 0; k < 9; ++k) {
            const Real t = 0.37 * k;
            contacts.push_back({1e-8 * (1 + k), Vec3(std::sin(t), 0.2, std::cos(t)).normalized(),
                                Vec3(0.01 * k, -0.02, 0.003), Vec3(1e-4, 0.0, -1e-4),
                                Vec3(3.0 - k, 0.5 * k, 1.0)});
            kept.push_back(
                {Vec3(1e-10 * k, 0.0, 0.0), 1e-8 * k, k % 2 == 0, Vec3(0.0, 1e-9 * k, -2e-9)});
            batch.push(contacts.back());
            histories.push_back(kept.back());
        }
        contact_forces(p, batch, history_window(histories, 0), 1e-7);
        for (std::size_t k = 0; k < contacts.size(); ++k) {
            const ContactForce c = contact_force(p, contacts[k], kept[k], 1e-7);
            EXPECT_EQ(batch.force(k), c.force) << k;
            EXPECT_EQ(batch.rolling_torque(k), c.rolling_torque) << k;
            EXPECT_EQ(batch.energy(k).rolling, c.energy.rolling) << k;
            EXPECT_EQ(histories.get(k).rolling, c.history.rolling) << k;
        }
    }
}

TEST(RollingResistance, RefusesWhatItCannotRun) {
    EXPECT_THROW((void)simulate_rolling_stop(rolling_on_aluminium(RollingModel::none, 0.01, 0.1)),
                 InputError);
    EXPECT_THROW((void)simulate_rolling_stop(rolling_on_aluminium(RollingModel::cdt, 0.0, 0.1)),
                 InputError);
}

}  // namespace
}  // namespace pdamp
