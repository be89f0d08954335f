// The modal plate's propagator against the analytic response of damped oscillators, its
// energy ledger, its preload and the rigid motion of its coupling points.

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/plate/coupled_modes.hpp"
#include "pdamp/plate/modal_plate.hpp"
#include "toy_basis.hpp"

namespace pdamp {
namespace {

PlateLoads impact_load(Real force_z) {
    PlateLoads loads;
    loads.impact_force = Vec3(0.0, 0.0, force_z);
    return loads;
}

/// Free decay of q'' + 2 zeta w q' + w^2 q = 0 from q(0) = q0, q'(0) = 0.
Real free_decay(Real q0, Real omega, Real zeta, Real t) {
    if (zeta == 1.0) {
        return q0 * std::exp(-omega * t) * (1.0 + omega * t);
    }
    if (zeta < 1.0) {
        const Real omega_d = omega * std::sqrt(1.0 - zeta * zeta);
        return q0 * std::exp(-zeta * omega * t) *
               (std::cos(omega_d * t) + zeta * omega / omega_d * std::sin(omega_d * t));
    }
    const Real r1 = -omega * (zeta - std::sqrt(zeta * zeta - 1.0));
    const Real r2 = -omega * (zeta + std::sqrt(zeta * zeta - 1.0));
    return q0 * (r2 * std::exp(r1 * t) - r1 * std::exp(r2 * t)) / (r2 - r1);
}

class Propagator : public ::testing::TestWithParam<std::tuple<Real, Real>> {};

TEST_P(Propagator, IsExactForFreeDecayAndStepLoadAtAnyStep) {
    const auto [zeta, dt] = GetParam();
    const Real f_hz = 90.0;
    const Real omega = 2.0 * pi * f_hz;
    ModalPlate plate(toy_basis({f_hz}), RayleighDamping{2.0 * zeta * omega, 0.0}, {});
    ASSERT_NEAR(plate.damping_ratios()(0), zeta, 1e-14);

    // Released from the static deflection under 1 N: q0 = 1 / w^2.
    plate.set_static_state(impact_load(1.0));
    const Real q0 = 1.0 / (omega * omega);
    EXPECT_NEAR(plate.sensors().center_displacement, q0, 1e-15 * q0);
    for (int step = 1; step <= 200; ++step) {
        plate.advance(PlateLoads{}, dt);
        const Real t = step * dt;
        ASSERT_NEAR(plate.sensors().center_displacement, free_decay(q0, omega, zeta, t), 1e-11 * q0)
            << "step " << step;
    }

    // A step load from rest: q = (f / w^2) (1 - free decay of unit amplitude).
    ModalPlate loaded(toy_basis({f_hz}), RayleighDamping{2.0 * zeta * omega, 0.0}, {});
    for (int step = 1; step <= 200; ++step) {
        loaded.advance(impact_load(1.0), dt);
        const Real t = step * dt;
        ASSERT_NEAR(loaded.sensors().center_displacement, q0 - free_decay(q0, omega, zeta, t),
                    1e-11 * q0);
    }
}

INSTANTIATE_TEST_SUITE_P(UnderCriticalOverDamped, Propagator,
                         ::testing::Combine(::testing::Values(0.0, 0.02, 0.7, 1.0, 2.5),
                                            ::testing::Values(1e-6, 1e-4, 3e-3)));

TEST(ModalPlate, EnergyLedgerBalancesUnderAnArbitraryLoad) {
    const RayleighDamping damping{2.0, 2e-6};
    ModalPlate plate(toy_basis({90.0, 210.0, 1500.0, 7000.0}), damping, {});
    const Real dt = 1e-6;
    // An independent estimate of the Rayleigh loss: sum of 2 zeta w q'^2 dt (trapezoidal).
    Real quadrature = 0.0;
    const auto loss_rate = [&] {
        Real rate = 0.0;
        for (Index i = 0; i < plate.mode_count(); ++i) {
            const Real v = plate.modal_velocities()(i);
            rate += 2.0 * plate.damping_ratios()(i) * 2.0 * pi *
                    std::array{90.0, 210.0, 1500.0, 7000.0}[static_cast<std::size_t>(i)] * v * v;
        }
        return rate;
    };
    for (int step = 0; step < 20000; ++step) {
        const Real t = step * dt;
        const Real before = loss_rate();
        const Real dissipated_before = plate.energy().dissipated_rayleigh;
        plate.advance(impact_load(std::sin(2.0 * pi * 300.0 * t) + (t < 2e-4 ? 50.0 : 0.0)), dt);
        ASSERT_GE(plate.energy().dissipated_rayleigh, dissipated_before) << "step " << step;
        quadrature += 0.5 * (before + loss_rate()) * dt;
    }
    const PlateEnergy e = plate.energy();
    EXPECT_GT(e.dissipated_rayleigh, 0.0);
    // The propagator is exact, and so is its loss: the ledger closes to rounding.
    EXPECT_NEAR(e.input_work, e.kinetic + e.strain + e.dissipated_rayleigh, 1e-12 * e.input_work);
    // (w dt)^2 / 12 at 7 kHz and 1 us is 1.6e-4.
    EXPECT_NEAR(e.dissipated_rayleigh, quadrature, 2e-4 * quadrature);
}

TEST(ModalPlate, PreloadedPlateStaysAtRestUnderItsPreload) {
    ModalPlate plate(toy_basis({90.0, 300.0}, (Vec6() << 0, 0, 1, 0.5, 0, 0).finished()),
                     RayleighDamping{1.0, 1e-6},
                     {Vec3(0, 0, -0.0025), Vec3(0, 0, -0.0115), Vec3(0, 0, 0.0025)});
    PlateLoads preload;
    preload.container.force = Vec3(0.0, 0.0, -0.4);
    preload.container.moment = Vec3(1e-3, 0.0, 0.0);
    plate.set_static_state(preload);
    const VecX q0 = plate.modal_coordinates();
    ASSERT_GT(q0.norm(), 0.0);
    for (int step = 0; step < 5000; ++step) {
        plate.advance(preload, 2e-7);
    }
    EXPECT_LT((plate.modal_coordinates() - q0).norm(), 1e-9 * q0.norm());
    EXPECT_LT(plate.modal_velocities().norm(), 1e-9 * q0.norm() * 2.0 * pi * 90.0);
}

TEST(ModalPlate, ContainerMovesRigidlyWithThePatch) {
    // One mode whose unit coordinate lifts the patch by 1 mm and tilts it by 0.01 rad about x.
    const Vec6 shape = (Vec6() << 0, 0, 1e-3, 1e-2, 0, 0).finished();
    const CouplingGeometry geometry{Vec3(0, 0, -0.0025), Vec3(0, 0, -0.0125), Vec3(0, 0, 0.0025)};
    ModalPlate plate(toy_basis({90.0}, shape), {}, geometry);
    PlateLoads loads;
    loads.container.force = Vec3(0, 0, 1.0);
    plate.set_static_state(loads);
    const Real q = plate.modal_coordinates()(0);
    const RigidMotion& container = plate.kinematics().container;
    // The origin hangs 10 mm below c: rotating by theta about x swings it by theta x arm.
    const Vec3 theta(1e-2 * q, 0, 0);
    const Vec3 arm = rotation_from_vector(theta) * Vec3(0, 0, -0.01);
    EXPECT_NEAR(
        (container.position - (geometry.container_patch_point + Vec3(0, 0, 1e-3 * q) + arm)).norm(),
        0.0, 1e-15);
    EXPECT_NEAR((container.rotation - rotation_from_vector(theta)).norm(), 0.0, 1e-15);
}

TEST(ModalPlate, ForceOffTheOriginMakesAMomentAboutThePatch) {
    // A tilting mode only: a vertical force at the origin does no work on it, a horizontal one
    // does, through the 10 mm lever arm between the origin and the patch point.
    const Vec6 tilt = (Vec6() << 0, 0, 0, 1.0, 0, 0).finished();
    ModalPlate plate(toy_basis({90.0}, tilt), {},
                     {Vec3(0, 0, -0.0025), Vec3(0, 0, -0.0125), Vec3::Zero()});
    PlateLoads vertical, sideways;
    vertical.container.force = Vec3(0, 0, 1.0);
    sideways.container.force = Vec3(0, 1.0, 0);
    EXPECT_NEAR(plate.generalised_forces(vertical)(0), 0.0, 1e-15);
    // M_c = (o - c) x F = (0, 0, -0.01) x (0, 1, 0) = (0.01, 0, 0).
    EXPECT_NEAR(plate.generalised_forces(sideways)(0), 0.01, 1e-15);
}

TEST(ModalPlate, SubCycledStepIsTheExactStepUnderTheMeanLoad) {
    // Eight DEM steps a plate step: at each plate step's end the state is the exact
    // propagation over 8 dt under the mean of the eight loads (a plate stepping with 8 dt
    // given that mean), and the interpolated coupling points land on it.
    const RayleighDamping damping{2.0, 2e-6};
    const ModalBasis basis =
        toy_basis({90.0, 210.0, 1500.0, 7000.0}, (Vec6() << 0.1, 0, 1, 0.5, -0.2, 0).finished());
    ModalPlate sub_cycled(basis, damping, {}, 8);
    ModalPlate reference(basis, damping, {});
    const Real dt = 1e-6;
    for (int plate_step = 0; plate_step < 300; ++plate_step) {
        PlateLoads sum;
        for (int k = 0; k < 8; ++k) {
            const Real t = (8 * plate_step + k) * dt;
            const PlateLoads loads =
                impact_load(40.0 * std::sin(2.0 * pi * 2000.0 * t) + (t < 1e-4 ? 50.0 : 0.0));
            sub_cycled.advance(loads, dt);
            sum.impact_force += loads.impact_force;
        }
        reference.advance(impact_load(sum.impact_force.z() / 8.0), 8.0 * dt);
        ASSERT_LE((sub_cycled.modal_coordinates() - reference.modal_coordinates()).norm(),
                  1e-13 * reference.modal_coordinates().norm())
            << "plate step " << plate_step;
        // The step's end readout is the affine map's, free end plus gain times mean load:
        // (T Phi) q to the rounding of that sum.
        ASSERT_NEAR(sub_cycled.kinematics().impact.displacement.z(),
                    reference.kinematics().impact.displacement.z(),
                    1e-12 * std::abs(reference.kinematics().impact.displacement.z()));
        ASSERT_NEAR(sub_cycled.sensors().center_velocity, reference.sensors().center_velocity,
                    1e-12 * std::abs(reference.sensors().center_velocity) + 1e-18);
    }
    const PlateEnergy e = sub_cycled.energy();
    EXPECT_NEAR(e.input_work, e.kinetic + e.strain + e.dissipated_rayleigh, 1e-12 * e.input_work);
}

TEST(ModalPlate, SubCycledInterfaceFollowsTheExactMotionWithinAStep) {
    // A held load: the mean of the loads is known from the first sub-step on, and the
    // interpolant between exact end states is the cubic Hermite's O(H^4) from the exact motion.
    const ModalBasis basis = toy_basis({90.0, 1500.0});
    ModalPlate sub_cycled(basis, {}, {}, 10);
    ModalPlate every_step(basis, {}, {});
    const Real dt = 1e-6;  // H = 10 us: w H = 0.094 at 1.5 kHz
    Real largest_error = 0.0, largest = 0.0, largest_velocity_error = 0.0, largest_velocity = 0.0;
    for (int step = 0; step < 2000; ++step) {
        sub_cycled.advance(impact_load(-100.0), dt);
        every_step.advance(impact_load(-100.0), dt);
        const ImpactPatch exact = every_step.kinematics().impact;
        const ImpactPatch interpolated = sub_cycled.kinematics().impact;
        largest = std::max(largest, std::abs(exact.displacement.z()));
        largest_error = std::max(largest_error,
                                 std::abs(interpolated.displacement.z() - exact.displacement.z()));
        largest_velocity = std::max(largest_velocity, std::abs(exact.velocity.z()));
        largest_velocity_error = std::max(largest_velocity_error,
                                          std::abs(interpolated.velocity.z() - exact.velocity.z()));
    }
    // Of the 1.5 kHz mode's share: (w H)^4 / 384 = 2e-7 in displacement, (w H)^3 / 24 = 3.5e-5
    // in velocity (the Hermite derivative is a degree lower).
    EXPECT_LT(largest_error, 1e-6 * largest);
    EXPECT_GT(largest_error, 0.0);  // it is an interpolant, not the exact motion
    EXPECT_LT(largest_velocity_error, 1e-4 * largest_velocity);
}

TEST(ModalPlate, SubCycledContainerFollowsTheExactMotionWithoutAnImpactLoad) {
    // The bed's weight on the container and no ball (the sub-step then skips the impact
    // columns of its gains): the container's interpolated pose follows the exact motion as the
    // impact patch does under a held impact load, and without the container's own columns it
    // would not move at all before the step's end.
    const Vec6 container_shape = (Vec6() << 0.0, 0.0, 1.0, 0.0, 0.0, 0.0).finished();
    const ModalBasis basis = toy_basis({90.0, 1500.0}, container_shape);
    ModalPlate sub_cycled(basis, {}, {}, 10);
    ModalPlate every_step(basis, {}, {});
    PlateLoads bed;
    bed.container.force = Vec3(0.0, 0.0, -2.0);
    const Real dt = 1e-6;
    Real largest_error = 0.0, largest = 0.0;
    for (int step = 0; step < 2000; ++step) {
        sub_cycled.advance(bed, dt);
        every_step.advance(bed, dt);
        const Real exact = every_step.kinematics().container.position.z();
        largest = std::max(largest, std::abs(exact));
        largest_error = std::max(largest_error,
                                 std::abs(sub_cycled.kinematics().container.position.z() - exact));
    }
    ASSERT_GT(largest, 0.0);
    EXPECT_LT(largest_error, 1e-6 * largest);
}

/// The bed's varying push on the container: its weight and a rattle of 3 kHz.
PlateLoads bed_load(Real t) {
    PlateLoads loads;
    loads.container.force = Vec3(0.3, 0.0, -2.0 - 1.5 * std::sin(2.0 * pi * 3000.0 * t));
    return loads;
}

TEST(ModalPlate, PoseRampEndsEachPlateStepOnTheExactStep) {
    // One pose node a plate step: the loads the plate sums are the same as on the interpolant
    // (the container force acts at the patch point here, so no moment arm depends on the pose
    // seen), so the modal state is the same to the bit and the pose lands on the exact end.
    const Vec6 shape = (Vec6() << 0.1, 0.0, 1.0, 0.5, -0.2, 0.0).finished();
    const ModalBasis basis = toy_basis({90.0, 210.0, 1500.0}, shape);
    const RayleighDamping damping{2.0, 2e-6};
    ModalPlate ramped(basis, damping, {}, 8, 8);
    ModalPlate interpolated(basis, damping, {}, 8);
    const Real dt = 1e-6;
    for (int step = 1; step <= 8 * 200; ++step) {
        ramped.advance(bed_load(step * dt), dt);
        interpolated.advance(bed_load(step * dt), dt);
        if (step % 8 == 0) {
            ASSERT_EQ(ramped.modal_coordinates(), interpolated.modal_coordinates()) << step;
            const RigidMotion& a = ramped.kinematics().container;
            const RigidMotion& b = interpolated.kinematics().container;
            ASSERT_EQ(a.position, b.position) << step;
            ASSERT_EQ(a.rotation, b.rotation) << step;
        }
    }
    const PlateEnergy e = ramped.energy();
    EXPECT_NEAR(e.input_work, e.kinetic + e.strain + e.dissipated_rayleigh,
                1e-12 * std::abs(e.input_work));
}

TEST(ModalPlate, PoseRampMovesTheWallsByTheVelocityItGives) {
    // Every DEM step the container moves by exactly the velocity it is given times dt (the
    // secant, up to the step's last, which lands on the exact end), so under a held load the
    // work the DEM books on the walls, F . v dt a step, is the plate's input work.
    const Vec6 shape = (Vec6() << 0.2, 0.0, 1.0, 0.0, 0.0, 0.0).finished();
    const ModalBasis basis = toy_basis({90.0, 1500.0}, shape);
    ModalPlate plate(basis, RayleighDamping{2.0, 2e-6}, {}, 9, 9);
    PlateLoads held;
    held.container.force = Vec3(0.5, 0.0, -2.0);
    const Real dt = 2.3e-7;
    Real booked = 0.0;
    Vec3 position = plate.kinematics().container.position;
    Real largest_move = 0.0, largest_mismatch = 0.0;
    for (int step = 1; step <= 9 * 2000; ++step) {
        plate.advance(held, dt);
        const RigidMotion& container = plate.kinematics().container;
        booked += held.container.force.dot(container.velocity) * dt;
        const Vec3 move = container.position - position;
        largest_move = std::max(largest_move, move.norm());
        largest_mismatch = std::max(largest_mismatch, (move - container.velocity * dt).norm());
        position = container.position;
    }
    ASSERT_GT(largest_move, 0.0);
    EXPECT_LT(largest_mismatch, 1e-9 * largest_move);
    const Real input = plate.energy().input_work;
    ASSERT_GT(std::abs(input), 0.0);
    EXPECT_NEAR(booked, input, 1e-9 * std::abs(input));
}

TEST(ModalPlate, PoseRampFollowsTheMotionToSecondOrderInItsSpan) {
    // The linear ramp between exact nodes is the chord of the motion: off it by about
    // a H^2 / 8 within a span H, so halving the plate step quarters the largest deviation.
    const Vec6 shape = (Vec6() << 0.0, 0.0, 1.0, 0.0, 0.0, 0.0).finished();
    const ModalBasis basis = toy_basis({90.0, 1500.0}, shape);
    const Real dt = 1e-6;
    auto largest_deviation = [&](int substeps) {
        ModalPlate ramped(basis, {}, {}, substeps, substeps);
        ModalPlate every_step(basis, {}, {});
        Real largest = 0.0;
        for (int step = 1; step <= 4000; ++step) {
            ramped.advance(bed_load(step * dt), dt);
            every_step.advance(bed_load(step * dt), dt);
            largest = std::max(largest, std::abs(ramped.kinematics().container.position.z() -
                                                 every_step.kinematics().container.position.z()));
        }
        return largest;
    };
    const Real coarse = largest_deviation(20), fine = largest_deviation(10);
    ASSERT_GT(fine, 0.0);
    EXPECT_GT(coarse / fine, 3.0);
    EXPECT_LT(coarse / fine, 5.0);
}

TEST(ModalPlate, ImminentImpactTakesTheInterpolantEveryStep) {
    // With the ball about to strike, a ramped plate is the interpolated one to the bit; the
    // ramps resume when it has left, and the modal state never depended on them.
    const ModalBasis basis = toy_basis({90.0, 1500.0}, (Vec6() << 0, 0, 1, 0, 0, 0).finished());
    ModalPlate ramped(basis, {}, {}, 8, 8);
    ModalPlate interpolated(basis, {}, {}, 8);
    ramped.set_impact_imminent(true);
    const Real dt = 1e-6;
    for (int step = 1; step <= 400; ++step) {
        PlateLoads loads = bed_load(step * dt);
        loads.impact_force = Vec3(0.0, 0.0, step < 200 ? -30.0 : 0.0);
        if (step == 203) {
            ramped.set_impact_imminent(false);  // mid-step: the next sub-steps ramp
        }
        ramped.advance(loads, dt);
        interpolated.advance(loads, dt);
        if (step < 203) {
            ASSERT_EQ(ramped.kinematics().container.position,
                      interpolated.kinematics().container.position)
                << step;
            ASSERT_EQ(ramped.kinematics().impact.velocity,
                      interpolated.kinematics().impact.velocity)
                << step;
        }
        if (step % 8 == 0) {
            ASSERT_EQ(ramped.modal_coordinates(), interpolated.modal_coordinates()) << step;
        }
    }
}

TEST(ModalPlate, RefusesAStepChangeWithinASubCycledStep) {
    ModalPlate plate(toy_basis({90.0}), {}, {}, 4);
    plate.advance(impact_load(1.0), 1e-6);
    EXPECT_THROW(plate.advance(impact_load(1.0), 2e-6), RunError);
    EXPECT_THROW(ModalPlate(toy_basis({90.0}), {}, {}, 0), InternalError);
    EXPECT_THROW(ModalPlate(toy_basis({90.0}), {}, {}, 4, 0), InternalError);
}

TEST(ModalPlate, RefusesABasisThatCannotBeRight) {
    ModalBasis unclamped = toy_basis({90.0});
    unclamped.eigenvalues(0) = 0.0;
    EXPECT_THROW(ModalPlate plate(unclamped, {}, {}), RunError);
    ModalBasis mismatched = toy_basis({90.0, 100.0});
    mismatched.impact = MatX::Zero(3, 1);
    EXPECT_THROW(ModalPlate plate(mismatched, {}, {}), RunError);
}

}  // namespace
}  // namespace pdamp

namespace pdamp {
namespace {

// The layer of plate between the impact patch and a rigidly tied footprint, as the rigid
// attachment's basis holds it: a vector at 138 kHz of 1 / 140^2 kg at the patch, beside two
// bending modes of a unit participation.
ModalBasis basis_with_a_stiff_layer() {
    ModalBasis basis = toy_basis({90.0, 1500.0, 137814.0});
    basis.impact(2, 2) = 140.0;
    basis.sensor(2, 2) = 140.0;
    return basis;
}

// An 8.4 g ball held on the impact patch by a linear spring k_c (a contact that never opens),
// stepped as the run steps the DEM and the plate (plate_model.hpp, "Timing": the plate holds
// the spring force extrapolated to the step's middle, 1.5 F_n - 0.5 F_{n-1}, as
// sim/impact_run.cpp does; the ball moves by velocity Verlet against the patch at the step's
// end), from the spring pressed 10 um with all at rest: the relative change of ball + spring +
// plate energy after `steps`.
// `substeps` DEM steps per plate step (a multiple of them in `steps`); the ball's height at
// the end into `ball_height` when given.
Real staggered_contact_energy_drift(const ModalBasis& basis, Real contact_stiffness, Real dt,
                                    int steps, int substeps = 1, Real* ball_height = nullptr) {
    ModalPlate plate(basis, {}, CouplingGeometry{}, substeps, substeps);
    const Real ball_mass = 0.0084;
    Real ball_z = -1e-5, ball_v = 0.0;
    const auto spring_force = [&] {  // on the ball, up
        return contact_stiffness * (plate.kinematics().impact.displacement.z() - ball_z);
    };
    const auto energy = [&] {
        const PlateEnergy e = plate.energy();
        const Real squeeze = plate.kinematics().impact.displacement.z() - ball_z;
        return 0.5 * ball_mass * ball_v * ball_v + 0.5 * contact_stiffness * squeeze * squeeze +
               e.kinetic + e.strain;
    };
    const Real start = energy();
    Real force = spring_force(), previous = force;
    for (int s = 0; s < steps; ++s) {
        plate.advance(impact_load(-(1.5 * force - 0.5 * previous)), dt);
        previous = force;
        ball_v += 0.5 * dt * force / ball_mass;
        ball_z += dt * ball_v;
        force = spring_force();
        ball_v += 0.5 * dt * force / ball_mass;
    }
    if (ball_height != nullptr) {
        *ball_height = ball_z;
    }
    return std::abs(energy() - start) / start;
}

// The Hertz contact of the 12.7 mm ball at its largest overlap (about 8e6 N/m) at the
// automatic DEM step of the empty box (4.36 us): the layer's vector moves against the ball at
// dt sqrt(w^2 + k_c 140^2) = 4.1 radians a step, which the staggered coupling cannot follow;
// the bending modes at 0.002 and 0.05.
TEST(CoupledModes, LeaveOutTheVectorTooFastForTheCoupling) {
    const ModalBasis basis = basis_with_a_stiff_layer();
    const Real k_c = 8e6, dt = 4.36e-6;
    const CoupledModes band = coupled_modes(basis, k_c, dt);
    ASSERT_EQ(band.kept, (std::vector<Index>{0, 1}));
    ASSERT_EQ(band.left_out, (std::vector<Index>{2}));
    EXPECT_NEAR(band.coupling_rate(2), dt * std::sqrt(basis.eigenvalues(2) + k_c * 140.0 * 140.0),
                1e-12);
    EXPECT_GT(band.coupling_rate(2), 4.0);
    EXPECT_LT(band.coupling_rate(1), 0.1);
    // Its share of the patch's static compliance, phi^2 / w^2 of the three.
    const VecX compliance =
        basis.impact.row(2).transpose().array().square() / basis.eigenvalues.array();
    EXPECT_NEAR(band.static_compliance_share, compliance(2) / compliance.sum(), 1e-12);

    const ModalBasis coupled = coupled_basis(basis, band);
    ASSERT_EQ(coupled.mode_count(), 2);
    EXPECT_EQ(coupled.frequencies_hz(1), 1500.0);
    EXPECT_EQ(coupled.impact(2, 1), 1.0);
    EXPECT_EQ(coupled.container.cols(), 2);
    // Nothing too fast: the same basis.
    EXPECT_EQ(coupled_basis(basis, coupled_modes(basis, k_c, 1e-8)).mode_count(), 3);
    // At a tenth of a microsecond the ball's contact is followed (Omega 0.095).
    const CoupledModes fine = coupled_modes(basis, k_c, 1e-7);
    EXPECT_LT(fine.coupling_rate(2), 0.1);
    EXPECT_TRUE(fine.left_out.empty());
    // Without a limit nothing is left out, for studies of the coupling itself.
    EXPECT_TRUE(
        coupled_modes(basis, k_c, dt, std::numeric_limits<Real>::infinity()).left_out.empty());
}

// What leaving it out is for: the ball's contact rings on the plate for 2 ms (460 steps)
// exchanging energy with it. With the layer's vector the staggered coupling creates energy
// without bound; without it the pair's energy holds to the scheme's order.
TEST(CoupledModes, StaggeredContactConservesEnergyOnlyWithoutTheTooFastVector) {
    const ModalBasis basis = basis_with_a_stiff_layer();
    const Real k_c = 8e6, dt = 4.36e-6;
    const Real with_layer = staggered_contact_energy_drift(basis, k_c, dt, 460);
    const Real without = staggered_contact_energy_drift(
        coupled_basis(basis, coupled_modes(basis, k_c, dt)), k_c, dt, 460);
    EXPECT_GT(with_layer, 1e3) << "the layer's vector did not blow up";
    EXPECT_LT(without, 1e-2);
}

// The layer's vector in a plate step of 2 us (w H = 1.73) is past what the step's cubic Hermite
// follows ((w H)^4 / 384 = 2.3 % of its share within the step): it steps with the DEM, exactly,
// while the bending modes are sub-cycled. In free vibration from a static deflection every DEM
// step then reads the coupling points at the analytic sum of cosines, to the bending modes'
// interpolation error ((w H)^4 / 384 = 3e-10 at 1.5 kHz), where a plate step carrying the
// layer would be off by its 2.3 % of the layer's 0.8 % of the deflection.
TEST(ModalPlate, VectorsTooFastForThePlateStepStepWithTheDem) {
    ModalBasis basis = basis_with_a_stiff_layer();
    basis.container.row(2).setOnes();  // the container moves with every vector too
    const Real dt = 2e-7;
    const int substeps = 10;
    ModalPlate plate(basis, {}, {}, substeps, substeps);
    PlateLoads preload = impact_load(-50.0);
    preload.container.force = Vec3(0.0, 0.0, -1.0);
    plate.set_static_state(preload);
    const VecX q0 = plate.modal_coordinates();
    const VecX omega = basis.eigenvalues.cwiseSqrt();
    ASSERT_LT(omega(1) * substeps * dt, 0.02);
    ASSERT_GT(omega(2) * substeps * dt, 1.7);
    const Real z0 = plate.kinematics().impact.displacement.z();
    const Real energy0 = plate.energy().strain;
    Real largest_error = 0.0, largest_container_error = 0.0;
    for (int step = 1; step <= 40 * substeps; ++step) {
        plate.advance(PlateLoads{}, dt);
        const Real t = step * dt;
        const VecX q = q0.cwiseProduct((omega * t).array().cos().matrix());
        const Real impact = basis.impact.row(2).dot(q);
        const Real container = basis.container.row(2).dot(q);
        largest_error =
            std::max(largest_error, std::abs(plate.kinematics().impact.displacement.z() - impact));
        largest_container_error =
            std::max(largest_container_error,
                     std::abs(plate.kinematics().container.position.z() - container));
        ASSERT_NEAR(plate.sensors().center_displacement, basis.sensor.row(2).dot(q),
                    1e-8 * std::abs(z0))
            << "step " << step;
        if (step % substeps == 0) {  // every vector at the step's end: energy is conserved
            const PlateEnergy e = plate.energy();
            ASSERT_NEAR(e.kinetic + e.strain, energy0, 1e-12 * energy0) << "step " << step;
        }
    }
    EXPECT_EQ(plate.first_dem_step_vector(), 2);
    EXPECT_LT(largest_error, 1e-8 * std::abs(z0));
    EXPECT_LT(largest_container_error, 1e-8 * std::abs(basis.container.row(2).dot(q0)));
    // The layer's share, which a plate step carrying it would misplace by 2.3 % of itself.
    EXPECT_GT(std::abs(basis.impact(2, 2) * q0(2)), 1e-3 * std::abs(z0));
    // A plate that steps with the DEM carries every vector.
    ModalPlate every_step(basis, {}, {});
    every_step.advance(PlateLoads{}, dt);
    EXPECT_EQ(every_step.first_dem_step_vector(), 3);
}

// The ball held on the layer by the Hertz contact's tangent, undamped, in the plate step of
// 2 us: the contact exchanges energy with the layer's vector (w H = 1.73) over a contact's
// length as it does with a plate stepping with the DEM, and the ball ends where it does there.
TEST(ModalPlate, SubCycledPlateFollowsTheBallOnTheLayerAsTheDemStepDoes) {
    const ModalBasis basis = basis_with_a_stiff_layer();
    const Real k_c = 8e6, dt = 2e-7;
    const int steps = 1000;
    Real ball_sub_cycled = 0.0, ball_every_step = 0.0;
    const Real sub_cycled =
        staggered_contact_energy_drift(basis, k_c, dt, steps, 10, &ball_sub_cycled);
    const Real every_step =
        staggered_contact_energy_drift(basis, k_c, dt, steps, 1, &ball_every_step);
    // The staggered coupling's own drift (1 % over a contact's 200 us at Omega = 0.19), the
    // same with the bending modes sub-cycled; the ball's height to 1e-4 of its 8 um.
    EXPECT_NEAR(sub_cycled, every_step, 0.01 * every_step);
    EXPECT_NEAR(ball_sub_cycled, ball_every_step, 1e-4 * std::abs(ball_every_step));
}

// What limits the plate step is the loads: the ball on a contact spring of stiffness k_c
// oscillates against the patch at w_c = sqrt(k_c / m_ball) (the patch's modal mass of 1 kg
// barely moves), a contact of T_c = pi / w_c = 103 us. Each sub-step predicts its load held
// for the rest of the plate step, which creates energy growing steeply with w_c H: over three
// periods of a contact that never opens (a real one lasts half a period), little at a third
// of make_plate.hpp's limit H = T_c / pi (w_c H = 1), some per cent at it, most of the
// energy at three times it.
TEST(ModalPlate, PlateStepLongerThanTheContactsAllowCreatesEnergy) {
    const ModalBasis basis = toy_basis({90.0, 1500.0});
    const Real k_c = 8e6, dt = 1e-6;
    const int steps = 600;
    const Real w_c = std::sqrt(k_c / 0.0084);
    ASSERT_NEAR(w_c * 30 * dt, 0.93, 0.01);
    EXPECT_LT(staggered_contact_energy_drift(basis, k_c, dt, steps), 1e-4);
    EXPECT_LT(staggered_contact_energy_drift(basis, k_c, dt, steps, 10), 2e-3);  // w_c H 0.31
    EXPECT_LT(staggered_contact_energy_drift(basis, k_c, dt, steps, 30), 0.05);  // 0.93
    EXPECT_GT(staggered_contact_energy_drift(basis, k_c, dt, steps, 100), 0.3);  // 3.1
}

}  // namespace
}  // namespace pdamp
