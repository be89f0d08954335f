// The full plate's Newmark integrator against what the trapezoidal rule is known to do: each
// mode of the undamped plate rings at the discrete frequency (2 / H) atan(w H / 2) exactly, the
// energy balance holds to round-off, the preload is K^-1 T^T W, sub-cycling ends every FEM
// step on the Newmark step of the mean load, and the response converges in the FEM step and
// agrees with the modal plate of the same mesh as modes are added.

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/config/load.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/plate/full_plate.hpp"
#include "pdamp/plate/modal_plate.hpp"
#include "small_plate.hpp"

namespace pdamp {
namespace {

/// A 200 us half-sine push of the ball on the impact patch, and the bed's weight and a
/// rocking moment on the container: a load history with content well above f1.
PlateLoads pulse(Real t) {
    PlateLoads loads;
    const Real duration = 2e-4;
    if (t < duration) {
        loads.impact_force = Vec3(0.0, 0.0, -300.0 * std::sin(pi * t / duration));
    }
    loads.container.force = Vec3(0.0, 0.0, -0.3);
    loads.container.moment = Vec3(1e-3 * std::sin(2.0 * pi * 400.0 * t), 0.0, 0.0);
    return loads;
}

/// rms(a - b) / rms(b).
Real nrmse(const std::vector<Real>& a, const std::vector<Real>& b) {
    Real error = 0.0, norm = 0.0;
    for (std::size_t i = 0; i < b.size(); ++i) {
        error += (a[i] - b[i]) * (a[i] - b[i]);
        norm += b[i] * b[i];
    }
    return std::sqrt(error / norm);
}

/// The centre displacement under pulse(), sampled every `sample` s for `duration` s, with the
/// loads of each DEM step's start held over it.
template <class Plate>
std::vector<Real> pulse_response(Plate& plate, Real dt, Real duration, Real sample) {
    std::vector<Real> w;
    const auto steps = static_cast<Index>(std::llround(duration / dt));
    const auto every = static_cast<Index>(std::llround(sample / dt));
    for (Index s = 0; s < steps; ++s) {
        plate.advance(pulse(static_cast<Real>(s) * dt), dt);
        if ((s + 1) % every == 0) {
            w.push_back(plate.sensors().center_displacement);
        }
    }
    return w;
}

TEST(FullPlate, UndampedModesRingAtTheTrapezoidalRulesFrequency) {
    const CaseConfig config = small_plate();
    OfflineResult offline = compute_modes(config);
    PlateSystem system = assemble_plate_system(config);
    const SpMat mass = mass_with_container(system);
    const CouplingGeometry geometry = geometry_of(system, config);
    const Real f1 = offline.basis.frequencies_hz(0);
    const Real omega = 2.0 * pi * f1;
    const int steps_per_period = 40;
    const Real h = 1.0 / (f1 * steps_per_period);
    FullPlate plate(std::move(system), {}, geometry, {.dt = h, .substeps = 1});

    // Released from a static deflection, every mode rings on its own (the modes are M- and
    // K-orthogonal), mode 1 at W = (2 / H) atan(w H / 2): the trapezoidal rule's only error
    // in a free vibration is this period elongation.
    const VecX phi = offline.eigen.modes.col(0);
    PlateLoads loads;
    loads.container.force = Vec3(0.0, 0.0, -1.0);
    plate.set_static_state(loads);
    const Real q0 = phi.dot(mass * plate.displacement());
    ASSERT_GT(std::abs(q0), 0.0);
    const Real discrete = 2.0 / h * std::atan(omega * h / 2.0);
    for (int s = 1; s <= 3 * steps_per_period; ++s) {
        plate.advance({}, h);
        const Real q = phi.dot(mass * plate.displacement());
        ASSERT_NEAR(q, q0 * std::cos(discrete * s * h), 1e-6 * std::abs(q0)) << "step " << s;
    }
    // And so the full plate's f1 is the basis's to the rule's (w H)^2 / 12 elongation.
    EXPECT_NEAR(discrete / omega, 1.0 - std::pow(omega * h, 2) / 12.0, 1e-5);
}

TEST(FullPlate, StaticPreloadIsKInverseTheLoadAndStaysAtRest) {
    const CaseConfig config = small_plate();
    PlateSystem system = assemble_plate_system(config);
    const SpMat stiffness = system.stiffness;
    const SpMat container = system.io.container->operator_matrix;
    const SpMat impact = system.io.impact.operator_matrix;
    const CouplingGeometry geometry = geometry_of(system, config);
    const Real dt = 1e-6;
    FullPlate plate(std::move(system), RayleighDamping{20.0, 1e-6}, geometry,
                    {.dt = dt, .substeps = 5});
    PlateLoads loads;
    loads.container.force = Vec3(0.01, -0.02, -0.5);
    loads.container.moment = Vec3(2e-4, -1e-4, 0.0);
    loads.impact_force = Vec3(0.0, 0.0, -0.1);
    plate.set_static_state(loads);

    // K u = T_c^T (F, M about the patch point) + T_i^T F_i.
    const RigidMotion pose = plate.kinematics().container;
    const Vec3 patch_point =
        geometry.container_patch_point + (container * plate.displacement()).head<3>();
    Vec6 wrench;
    wrench << loads.container.force,
        loads.container.moment + (pose.position - patch_point).cross(loads.container.force);
    const VecX force = container.transpose() * wrench + impact.transpose() * loads.impact_force;
    const VecX residual = stiffness * plate.displacement() - force;
    EXPECT_LT(residual.norm(), 1e-9 * force.norm());
    EXPECT_LT(plate.sensors().center_displacement, 0.0);

    // Held, the load keeps the plate where it is: no ringing.
    const VecX u0 = plate.displacement();
    for (int s = 0; s < 50; ++s) {
        plate.advance(loads, dt);
    }
    EXPECT_LT((plate.displacement() - u0).norm(), 1e-9 * u0.norm());
    EXPECT_LT(std::abs(plate.energy().input_work), 1e-12);
}

class EnergyBalance : public ::testing::TestWithParam<std::tuple<int, Real>> {};

TEST_P(EnergyBalance, InputWorkIsStoredOrDissipatedToRoundOff) {
    const auto [substeps, beta] = GetParam();
    const CaseConfig config = small_plate();
    PlateSystem system = assemble_plate_system(config);
    const CouplingGeometry geometry = geometry_of(system, config);
    const Real dt = 2e-6;
    FullPlate plate(std::move(system), RayleighDamping{beta > 0.0 ? 5.0 : 0.0, beta}, geometry,
                    {.dt = dt, .substeps = substeps});
    const auto steps = 1200 / substeps * substeps;
    for (int s = 0; s < steps; ++s) {
        plate.advance(pulse(s * dt), dt);
    }
    ASSERT_TRUE(plate.at_fem_step());
    const PlateEnergy e = plate.energy();
    ASSERT_GT(e.input_work, 0.0);
    EXPECT_NEAR(e.kinetic + e.strain + e.dissipated_rayleigh, e.input_work, 1e-10 * e.input_work);
    if (beta == 0.0) {
        EXPECT_EQ(e.dissipated_rayleigh, 0.0);
    } else {
        EXPECT_GT(e.dissipated_rayleigh, 0.0);
    }
}

INSTANTIATE_TEST_SUITE_P(StepsAndDamping, EnergyBalance,
                         ::testing::Combine(::testing::Values(1, 7), ::testing::Values(0.0, 2e-6)));

TEST(FullPlate, ShorterStepsDuringTheImpactFollowItAndKeepTheEnergyIdentity) {
    // The 200 us pulse of pulse() under FEM steps of 40 us, of 40 us with 4 us steps while it
    // lasts (set_impact_imminent, as the coupling loop's look-ahead sets it), and of one DEM
    // step throughout (the reference): the shorter steps follow the pulse as the reference
    // does, and each step, whatever its length, keeps the trapezoidal rule's energy identity.
    const CaseConfig config = small_plate();
    const PlateSystem system = assemble_plate_system(config);
    const CouplingGeometry geometry = geometry_of(system, config);
    const Real dt = 1e-6;
    const RayleighDamping damping{5.0, 2e-6};
    FullPlate reference(system, damping, geometry, {.dt = dt, .substeps = 1});
    FullPlate coarse(system, damping, geometry, {.dt = dt, .substeps = 40});
    FullPlate refined(system, damping, geometry, {.dt = dt, .substeps = 40, .impact_substeps = 4});
    // The impact's steps for the first 240 DEM steps, the pulse and a margin; the responses
    // compared while it lasts, every 8 us.
    std::vector<Real> w_reference, w_coarse, w_refined;
    for (Index s = 0; s < 1200; ++s) {
        const Real t = static_cast<Real>(s) * dt;
        refined.set_impact_imminent(s < 240);
        for (FullPlate* plate : {&reference, &coarse, &refined}) {
            plate->advance(pulse(t), dt);
        }
        if ((s + 1) % 8 == 0 && s < 240) {
            w_reference.push_back(reference.sensors().center_displacement);
            w_coarse.push_back(coarse.sensors().center_displacement);
            w_refined.push_back(refined.sensors().center_displacement);
        }
    }
    EXPECT_EQ(refined.impact_fem_dt(), 4 * dt);
    EXPECT_EQ(refined.stats().impact_fem_steps, 60);  // 240 us of 4 us steps
    EXPECT_EQ(refined.stats().fem_steps, 60 + (1200 - 240) / 40);
    const Real coarse_error = nrmse(w_coarse, w_reference);
    const Real refined_error = nrmse(w_refined, w_reference);
    EXPECT_GT(coarse_error, 1e-3);
    EXPECT_LT(refined_error, coarse_error / 5.0) << "coarse " << coarse_error;
    ASSERT_TRUE(refined.at_fem_step());
    const PlateEnergy e = refined.energy();
    EXPECT_NEAR(e.kinetic + e.strain + e.dissipated_rayleigh, e.input_work, 1e-10 * e.input_work);
}

TEST(FullPlate, SubCyclingEndsEachFemStepOnTheNewmarkStepOfTheMeanLoad) {
    const CaseConfig config = small_plate();
    const PlateSystem system = assemble_plate_system(config);
    const CouplingGeometry geometry = geometry_of(system, config);
    const Real dt = 1e-6;
    const int n = 8;
    FullPlate cycled(system, {3.0, 1e-6}, geometry, {.dt = dt, .substeps = n});
    FullPlate whole(system, {3.0, 1e-6}, geometry, {.dt = n * dt, .substeps = 1});
    // Loads that do not depend on the container's pose (no moment arm): the mean over a FEM
    // step is then the same for both.
    for (int step = 0; step < 30; ++step) {
        Vec3 mean = Vec3::Zero();
        for (int k = 0; k < n; ++k) {
            const Real t = (step * n + k) * dt;
            const PlateLoads loads = impact_load(-50.0 * std::sin(2e4 * t) - 10.0);
            cycled.advance(loads, dt);
            mean += loads.impact_force / n;
        }
        PlateLoads held;
        held.impact_force = mean;
        whole.advance(held, n * dt);
        ASSERT_LT((cycled.displacement() - whole.displacement()).norm(),
                  1e-11 * whole.displacement().norm())
            << "FEM step " << step;
    }
    EXPECT_NEAR(cycled.time(), whole.time(), 1e-15);
}

TEST(FullPlate, WoodburyAndTheFilledFactorGiveOneTrajectory) {
    const CaseConfig config = small_plate();
    const PlateSystem system = assemble_plate_system(config);
    const CouplingGeometry geometry = geometry_of(system, config);
    const Real dt = 1e-6;
    FullPlate apart(system, {3.0, 1e-6}, geometry, {.dt = dt, .substeps = 4, .woodbury = true});
    FullPlate filled(system, {3.0, 1e-6}, geometry, {.dt = dt, .substeps = 4, .woodbury = false});
    const std::vector<Real> a = pulse_response(apart, dt, 2e-3, 1e-5);
    const std::vector<Real> b = pulse_response(filled, dt, 2e-3, 1e-5);
    EXPECT_LT(nrmse(a, b), 1e-10);
    // The container's rank-6 term fills a dense block of the factor over the patch's DOFs.
    EXPECT_LT(apart.stats().nnz_factor, filled.stats().nnz_factor);
    RecordProperty("nnz_factor_woodbury", std::to_string(apart.stats().nnz_factor));
    RecordProperty("nnz_factor_filled", std::to_string(filled.stats().nnz_factor));
}

TEST(FullPlate, FemStepConvergesAtSecondOrder) {
    // Against a reference at a quarter of the finest step, the error of the sub-cycled
    // response falls about fourfold each time the FEM step halves.
    const CaseConfig config = small_plate();
    const PlateSystem system = assemble_plate_system(config);
    const CouplingGeometry geometry = geometry_of(system, config);
    const Real dt = 1e-6, duration = 4e-3, sample = 2e-5;
    const auto response = [&](int substeps) {
        FullPlate plate(system, {3.0, 1e-6}, geometry, {.dt = dt, .substeps = substeps});
        return pulse_response(plate, dt, duration, sample);
    };
    const std::vector<Real> reference = response(1);
    const Real e20 = nrmse(response(20), reference);
    const Real e10 = nrmse(response(10), reference);
    const Real e5 = nrmse(response(5), reference);
    EXPECT_GT(e20 / e10, 3.0);
    EXPECT_GT(e10 / e5, 3.0);
    EXPECT_LT(e20, 0.02);
}

TEST(FullPlate, AgreesWithTheModalPlateAsModesAreAdded) {
    // The modal plate is the Galerkin projection of this one; on the same mesh and a fine
    // step the difference is modal truncation alone and falls as modes are added.
    std::vector<Real> errors;
    const Real dt = 1e-6, duration = 5e-3, sample = 1e-5;
    const CaseConfig base = small_plate();
    const PlateSystem system = assemble_plate_system(base);
    const CouplingGeometry geometry = geometry_of(system, base);
    const RayleighDamping damping{3.0, 1e-6};
    FullPlate full(system, damping, geometry, {.dt = dt, .substeps = 1});
    const std::vector<Real> reference = pulse_response(full, dt, duration, sample);
    for (const int modes : {5, 20, 80}) {
        // A plain basis: the default enrichment (load-dependent Ritz vectors) is already at
        // the step's floor with 5 modes (NRMSE 6.4e-4 at 5 and 7.0e-4 at 20 modes).
        const CaseConfig config =
            small_plate({"modes.count=" + std::to_string(modes), "modes.enrichment=none",
                         "modes.impact_modes=0", "modes.impact_residual=false"});
        const ModalBasis basis = compute_modes(config).basis;
        ModalPlate modal(basis, damping, geometry);
        errors.push_back(nrmse(pulse_response(modal, dt, duration, sample), reference));
    }
    EXPECT_GT(errors[0], errors[1]);
    EXPECT_GT(errors[1], errors[2]);
    EXPECT_LT(errors[2], 0.02);
    RecordProperty("nrmse_5_20_80", std::to_string(errors[0]) + " " + std::to_string(errors[1]) +
                                        " " + std::to_string(errors[2]));
}

TEST(FullPlate, RefusesAStepItWasNotFactorisedFor) {
    const CaseConfig config = small_plate();
    PlateSystem system = assemble_plate_system(config);
    const CouplingGeometry geometry = geometry_of(system, config);
    EXPECT_THROW(FullPlate(system, {}, geometry, {.dt = 1e-6, .substeps = 0}), InternalError);
    FullPlate plate(std::move(system), {}, geometry, {.dt = 1e-6, .substeps = 2});
    EXPECT_THROW(plate.advance({}, 2e-6), RunError);
    plate.advance({}, 1e-6);
    EXPECT_FALSE(plate.at_fem_step());
    EXPECT_THROW(plate.set_static_state({}), RunError);
}

}  // namespace
}  // namespace pdamp
