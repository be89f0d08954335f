// The surrogate plate (plate/surrogate_plate.hpp) on a one-mode plate against the analytic
// oscillator with the bed's effective field added at the container,
//     (1 + M' phi^2) q'' + M'' w_t phi^2 q' + w0^2 q = 0,
// phi the container's motion per unit q and w_t the table's drive frequency: the frequency
// shift of the apparent mass, the decay of its loss, the dissipation the bed books, stability
// far beyond the container's own mass; and the table and describing function it reads.

#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/plate/effective_field.hpp"
#include "pdamp/plate/surrogate_plate.hpp"
#include "toy_basis.hpp"

namespace pdamp {
namespace {

constexpr Real f0_hz = 90.0;
constexpr Real phi = 2.0;  ///< container z per unit q: a local mass of 1 / phi^2 = 0.25 kg

/// A field constant in f and Gamma: M' / M_p and M'' / M_p at the one frequency f_t.
EffectiveFieldTable constant_field(Real bed_mass_kg, Real real_over_mp, Real imag_over_mp,
                                   Real table_hz) {
    return {.frequencies_hz = {table_hz},
            .gammas = {1e-9, 1e9},
            .real_over_mp = {real_over_mp, real_over_mp},
            .imag_over_mp = {imag_over_mp, imag_over_mp},
            .bed_mass_kg = bed_mass_kg};
}

SurrogatePlate surrogate(const EffectiveFieldTable& table) {
    const ModalBasis basis = toy_basis({f0_hz}, (Vec6() << 0, 0, phi, 0, 0, 0).finished());
    SurrogatePlate plate(
        ModalPlate(basis, {}, {}), table,
        DescribingFunction(table.frequencies_hz.front(), table.frequencies_hz.front(),
                           table.frequencies_hz.back()));
    return plate;
}

/// Released at rest from 1 mm above the bed's static deflection (an impact-patch load held and
/// dropped), the free decay of the sensor about that deflection: the times of its upward
/// zero crossings and its peaks.
struct Decay {
    std::vector<Real> up_crossings_s, peaks_m;
    Real dissipated_viscous_j = 0.0;  ///< int c v^2 dt along the run, trapezoidal
};

Decay free_decay(SurrogatePlate& plate, Real dt, int steps, Real damping_n_s_per_m) {
    const Real omega2 = std::pow(2.0 * pi * f0_hz, 2);
    PlateLoads lift;
    lift.impact_force.z() = 1e-3 * omega2;  // q0 = 1 mm above the rest position
    plate.set_static_state(lift);
    const Real rest = plate.sensors().center_displacement - 1e-3;
    Decay decay;
    Real previous = 1e-3, before = 1e-3;
    Real v_previous = 0.0;
    for (int s = 1; s <= steps; ++s) {
        plate.advance({}, dt);
        const Real w = plate.sensors().center_displacement - rest;
        const Real v = plate.kinematics().container.velocity.z();
        decay.dissipated_viscous_j +=
            0.5 * damping_n_s_per_m * (v * v + v_previous * v_previous) * dt;
        v_previous = v;
        if (previous < 0.0 && w >= 0.0) {
            decay.up_crossings_s.push_back((s - 1 + previous / (previous - w)) * dt);
        }
        if (previous > before && previous >= w) {
            decay.peaks_m.push_back(previous);
        }
        before = previous;
        previous = w;
    }
    return decay;
}

TEST(SurrogatePlate, ApparentMassLowersTheFrequencyAsAnAddedMass) {
    // M' = M_p = 0.1 kg on a 0.25 kg local mass: w = w0 / sqrt(1 + 0.4).
    SurrogatePlate plate = surrogate(constant_field(0.1, 1.0, 0.0, f0_hz));
    const Real dt = 2e-6;
    const Decay decay = free_decay(plate, dt, 100'000, 0.0);
    ASSERT_GE(decay.up_crossings_s.size(), 10u);
    const Real period = (decay.up_crossings_s.back() - decay.up_crossings_s.front()) /
                        static_cast<Real>(decay.up_crossings_s.size() - 1);
    const Real expected = std::sqrt(1.0 + 0.1 * phi * phi) / f0_hz;
    EXPECT_NEAR(period / expected, 1.0, 1e-4);
    // Without M'' nothing is lost over 15 cycles: the implicit added mass does not damp.
    EXPECT_NEAR(decay.peaks_m.back() / decay.peaks_m.front(), 1.0, 1e-3);
}

class SurrogateLoss : public ::testing::TestWithParam<Real> {};

TEST_P(SurrogateLoss, DecaysAsTheViscousFieldAndTheBedBooksIt) {
    // At the DEM's step and at the 50 us stride the surrogate takes while the ball is away.
    const Real dt = GetParam();
    const Real m_p = 0.1, table_hz = 80.0, imag_over_mp = 0.3;
    SurrogatePlate plate = surrogate(constant_field(m_p, 1.0, imag_over_mp, table_hz));
    const Real c = imag_over_mp * m_p * 2.0 * pi * table_hz;  // N s/m at the container
    const Real modal_mass = 1.0 + m_p * phi * phi;
    const Real omega = 2.0 * pi * f0_hz / std::sqrt(modal_mass);
    const Real zeta = c * phi * phi / (2.0 * omega * modal_mass);
    const Decay decay = free_decay(plate, dt, static_cast<int>(std::llround(0.12 / dt)), c);
    ASSERT_GE(decay.peaks_m.size(), 6u);
    // Logarithmic decrement over five cycles: 2 pi zeta / sqrt(1 - zeta^2) per cycle.
    const Real delta = std::log(decay.peaks_m[0] / decay.peaks_m[5]) / 5.0;
    const Real measured = delta / std::sqrt(4.0 * pi * pi + delta * delta);
    EXPECT_NEAR(measured / zeta, 1.0, 5e-3) << "zeta " << zeta;
    // What the bed books as dissipated is the viscous work c int v^2 dt.
    EXPECT_NEAR(plate.bed_energy().dissipated / decay.dissipated_viscous_j, 1.0, 2e-3);
}
INSTANTIATE_TEST_SUITE_P(Steps, SurrogateLoss, ::testing::Values(2e-6, 5e-5));

TEST(SurrogatePlate, StaysStableWithAnApparentMassFortyTimesTheLocalMass) {
    // An explicit apparent mass (the last step's acceleration) diverges past the local mass;
    // the implicit one gives the heavy oscillator's frequency w0 / sqrt(41).
    SurrogatePlate plate = surrogate(constant_field(10.0, 1.0, 0.0, f0_hz));
    const Decay decay = free_decay(plate, 2e-6, 300'000, 0.0);
    ASSERT_GE(decay.up_crossings_s.size(), 4u);
    const Real period = (decay.up_crossings_s.back() - decay.up_crossings_s.front()) /
                        static_cast<Real>(decay.up_crossings_s.size() - 1);
    EXPECT_NEAR(period * f0_hz / std::sqrt(41.0), 1.0, 1e-3);
    for (const Real peak : decay.peaks_m) {
        EXPECT_LT(peak, 1.001e-3);
    }
}

/// The largest gap between the surrogate's sensor and the exact free vibration of the plate
/// with the bed's mass fixed rigidly to the container, M q'' + K q = 0, M = I + M_p c c^T (c the
/// container's z per unit q), released from rest at the static deflection of a load on the
/// impact patch: the modal superposition of the generalised eigenproblem K v = w^2 M v, an
/// independent solution of the "riding bed" limit. Relative to the initial deflection.
Real added_mass_error(Real dt, Real duration_s) {
    const std::vector<Real> frequencies_hz{90.0, 250.0, 600.0};
    ModalBasis basis = toy_basis(frequencies_hz);
    const Eigen::Vector3d c(2.0, -1.5, 1.0);
    basis.container.row(2) = c.transpose();
    const Real m_p = 0.1;
    SurrogatePlate plate(ModalPlate(basis, {}, {}), constant_field(m_p, 1.0, 0.0, 90.0),
                         DescribingFunction(90.0, 90.0, 90.0));
    PlateLoads lift;
    lift.impact_force.z() = 500.0;
    plate.set_static_state(lift);
    const Eigen::Vector3d omega2 = basis.eigenvalues;
    // Released about the equilibrium under the bed's weight alone.
    const Eigen::Vector3d x0 = (lift.impact_force.z() / omega2.array()).matrix();
    const Eigen::Matrix3d mass = Eigen::Matrix3d::Identity() + m_p * c * c.transpose();
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> modes(
        Eigen::Matrix3d(omega2.asDiagonal()), mass);
    const Eigen::Matrix3d v = modes.eigenvectors();  // v^T M v = I
    const Eigen::Vector3d amplitudes = v.transpose() * mass * x0;
    const Real weight_offset = plate.sensors().center_displacement - x0.sum();
    const Real scale = x0.sum();
    Real error = 0.0;
    const int steps = static_cast<int>(std::llround(duration_s / dt));
    for (int s = 1; s <= steps; ++s) {
        plate.advance({}, dt);
        const Real t = s * dt;
        Real exact = 0.0;
        for (int j = 0; j < 3; ++j) {
            exact +=
                v.col(j).sum() * amplitudes(j) * std::cos(std::sqrt(modes.eigenvalues()(j)) * t);
        }
        error =
            std::max(error, std::abs(plate.sensors().center_displacement - weight_offset - exact));
    }
    return error / scale;
}

TEST(SurrogatePlate, RidingBedIsThePlateWithTheBedsMassFixedToTheContainer) {
    // Three modes coupled through the container by the added mass: the coupled eigenproblem's
    // frequencies and shapes, over 0.1 s (nine periods of the lowest), at the DEM's step and
    // at the surrogate's stride while the ball is away (50 us: the output interval).
    EXPECT_LT(added_mass_error(2e-6, 0.1), 1e-5);
    EXPECT_LT(added_mass_error(5e-5, 0.1), 5e-3);
}

TEST(SurrogatePlate, RefusesASubCycledPlateAndABadTable) {
    const ModalBasis basis = toy_basis({f0_hz}, (Vec6() << 0, 0, phi, 0, 0, 0).finished());
    const EffectiveFieldTable table = constant_field(0.1, 1.0, 0.0, f0_hz);
    const DescribingFunction describing(f0_hz, f0_hz, f0_hz);
    EXPECT_THROW(SurrogatePlate(ModalPlate(basis, {}, {}, 4, 4), table, describing), RunError);
    EffectiveFieldTable short_table = table;
    short_table.imag_over_mp.pop_back();
    EXPECT_THROW(SurrogatePlate(ModalPlate(basis, {}, {}), short_table, describing), RunError);
}

TEST(EffectiveFieldTable, InterpolatesBilinearlyAndHoldsItsEdges) {
    const EffectiveFieldTable table{.frequencies_hz = {50.0, 100.0},
                                    .gammas = {1.0, 2.0, 4.0},
                                    .real_over_mp = {1.0, 0.8, 0.4, 1.0, 0.6, 0.2},
                                    .imag_over_mp = {0.0, 0.2, 0.1, 0.0, 0.3, 0.2},
                                    .bed_mass_kg = 0.05};
    EXPECT_DOUBLE_EQ(table.at(50.0, 2.0).real(), 0.8);
    EXPECT_DOUBLE_EQ(table.at(100.0, 4.0).imag(), 0.2);
    EXPECT_DOUBLE_EQ(table.at(75.0, 3.0).real(), 0.25 * (0.8 + 0.4 + 0.6 + 0.2));
    EXPECT_DOUBLE_EQ(table.at(75.0, 3.0).imag(), 0.25 * (0.2 + 0.1 + 0.3 + 0.2));
    EXPECT_DOUBLE_EQ(table.at(10.0, 9.0).real(), 0.4);   // both edges held
    EXPECT_DOUBLE_EQ(table.at(200.0, 1.5).real(), 0.8);  // 100 Hz, halfway
    // Below its first Gamma the bed rides: M' held, M'' falling to nothing at rest.
    const EffectiveFieldTable lossy{.frequencies_hz = {50.0},
                                    .gammas = {0.5, 2.0},
                                    .real_over_mp = {1.0, 0.5},
                                    .imag_over_mp = {0.04, 0.4},
                                    .bed_mass_kg = 0.05};
    EXPECT_DOUBLE_EQ(lossy.at(50.0, 0.25).real(), 1.0);
    EXPECT_DOUBLE_EQ(lossy.at(50.0, 0.25).imag(), 0.02);
    EXPECT_DOUBLE_EQ(lossy.at(50.0, 0.0).imag(), 0.0);
}

TEST(DescribingFunction, ReadsTheFrequencyAndGammaOfASineOncePerHalfCycle) {
    const Real f = 70.0, amplitude = 1e-4, dt = 1e-5;
    const Real omega = 2.0 * pi * f, omega2 = omega * omega;
    DescribingFunction df(50.0, 40.0, 120.0);
    Real gamma_after_two_cycles = 0.0;
    for (int s = 1; s <= 3000; ++s) {
        const Real t = s * dt;
        // A decaying sine: each half cycle's amplitude is e^{-0.1} of the last's.
        const Real rate = 0.2 * f;
        const Real envelope = amplitude * std::exp(-rate * t);
        df.observe(t, envelope * std::sin(omega * t),
                   envelope * (omega * std::cos(omega * t) - rate * std::sin(omega * t)));
        if (s == static_cast<int>(2.0 / f / dt) + 2) {  // just past the crossing at 2 / f
            gamma_after_two_cycles = df.gamma();
        }
    }
    EXPECT_NEAR(df.frequency_hz(), f, 0.02 * f);
    EXPECT_EQ(df.clamped_half_periods(), 0);
    // At t = 2 / f (a crossing) Gamma is the last half cycle's largest amplitude: |v| / w at
    // its start t = 1.5 / f, the envelope's there.
    const Real largest = amplitude * std::exp(-0.2 * 1.5);
    EXPECT_NEAR(gamma_after_two_cycles, omega2 * largest / standard_gravity,
                0.01 * gamma_after_two_cycles);
    // An impulse (the ball's): the velocity jumps, the displacement is still zero, and Gamma
    // is the harmonic motion's that velocity starts at once.
    DescribingFunction struck(f, 40.0, 120.0);
    struck.observe(dt, 0.0, omega * amplitude);
    EXPECT_NEAR(struck.gamma(), omega2 * amplitude / standard_gravity, 1e-12);
    // Ripple about zero shorter than a quarter of the shortest period is no half cycle.
    DescribingFunction rippled(50.0, 40.0, 120.0);
    const Real ripple = 1e-3, ripple_omega = 2.0 * pi * 3000.0;
    for (int s = 1; s <= 3000; ++s) {
        const Real t = s * dt;
        rippled.observe(t, amplitude * (std::sin(omega * t) + ripple * std::sin(ripple_omega * t)),
                        amplitude * (omega * std::cos(omega * t) +
                                     ripple * ripple_omega * std::cos(ripple_omega * t)));
    }
    EXPECT_NEAR(rippled.frequency_hz(), f, 0.05 * f);
    // (the ripple's velocity adds its own 4 % to the amplitude)
    EXPECT_NEAR(rippled.gamma(), omega2 * amplitude / standard_gravity,
                0.06 * omega2 * amplitude / standard_gravity);
    // A frequency outside the table's range is clamped to its edge, and counted.
    DescribingFunction slow(50.0, 60.0, 120.0);
    const Real slow_omega = 2.0 * pi * 40.0;
    for (int s = 1; s <= 3000; ++s) {
        const Real t = s * dt;
        slow.observe(t, amplitude * std::sin(slow_omega * t),
                     amplitude * slow_omega * std::cos(slow_omega * t));
    }
    EXPECT_EQ(slow.frequency_hz(), 60.0);
    EXPECT_GT(slow.clamped_half_periods(), 0);
    EXPECT_EQ(slow.clamped_half_periods(), slow.half_periods());
    EXPECT_NEAR(slow.lowest_measured_hz(), 40.0, 0.5);
}

}  // namespace
}  // namespace pdamp
