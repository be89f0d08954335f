// Rayleigh damping: its modal ratios, the pair that gives two ratios, the case's damping
// resolved against a basis, and the trapezoidal rule's coefficients and dissipation, which
// must satisfy the scheme's energy identity.

#include <cmath>

#include <gtest/gtest.h>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/plate/rayleigh.hpp"

namespace pdamp {
namespace {

TEST(RayleighDamping, FromTwoRatiosReproducesThem) {
    const Real w1 = 2.0 * pi * 90.0, w6 = 2.0 * pi * 330.0;
    const RayleighDamping damping = RayleighDamping::from_ratios(w1, 0.015, w6, 0.015);
    EXPECT_NEAR(damping.ratio(w1), 0.015, 1e-15);
    EXPECT_NEAR(damping.ratio(w6), 0.015, 1e-15);
    EXPECT_GT(damping.alpha, 0.0);
    EXPECT_GT(damping.beta, 0.0);
    // Between the two frequencies the ratio dips below the target, above them it grows.
    EXPECT_LT(damping.ratio(2.0 * pi * 170.0), 0.015);
    EXPECT_GT(damping.ratio(2.0 * pi * 3000.0), 0.05);
    EXPECT_THROW(static_cast<void>(RayleighDamping::from_ratios(w1, 0.01, w1, 0.02)), InputError);
}

TEST(RayleighDamping, ResolvesTheCaseAgainstTheBasisFrequencies) {
    ModalBasis basis;
    basis.eigenvalues.resize(3);
    basis.eigenvalues << std::pow(2.0 * pi * 90.0, 2), std::pow(2.0 * pi * 180.0, 2),
        std::pow(2.0 * pi * 330.0, 2);
    CaseConfig config;
    config.damping.alpha = 3.0;
    config.damping.beta = 2e-6;
    const RayleighDamping given = rayleigh_damping(config, basis);
    EXPECT_EQ(given.alpha, 3.0);
    EXPECT_EQ(given.beta, 2e-6);

    config.damping.zeta = std::array<Real, 2>{0.02, 0.01};
    config.damping.zeta_modes = {1, 3};
    const RayleighDamping fitted = rayleigh_damping(config, basis);
    EXPECT_NEAR(fitted.ratio(std::sqrt(basis.eigenvalues(0))), 0.02, 1e-14);
    EXPECT_NEAR(fitted.ratio(std::sqrt(basis.eigenvalues(2))), 0.01, 1e-14);

    config.damping.zeta_modes = {1, 4};
    EXPECT_THROW(static_cast<void>(rayleigh_damping(config, basis)), InputError);
}

TEST(RayleighDamping, TrapezoidalStepLosesWhatItBooksAsDissipated) {
    // One oscillator m u'' + c u' + k u = 0, c = alpha m + beta k, stepped by the trapezoidal
    // rule through its effective stiffness: E1 - E0 = -du c du / H exactly, and after many
    // steps the amplitude follows the damped oscillator's exp(-zeta w t).
    const Real m = 0.7, k = 2.0e5, h = 1e-5;
    const RayleighDamping damping{4.0, 3e-6};
    const auto [k_coefficient, m_coefficient] = damping.trapezoidal_coefficients(h);
    Real u = 1e-3, v = 0.0, dissipated = 0.0;
    const auto energy = [&] { return 0.5 * m * v * v + 0.5 * k * u * u; };
    const Real e0 = energy();
    const int steps = 2000;
    for (int s = 0; s < steps; ++s) {
        const Real du =
            (-2.0 * k * u + (4.0 / h) * m * v) / (k_coefficient * k + m_coefficient * m);
        const Real e_before = energy();
        dissipated += damping.dissipated_over_step(du * m * du, du * k * du, h);
        u += du;
        v = 2.0 * du / h - v;
        EXPECT_NEAR(e_before - energy(), damping.dissipated_over_step(du * m * du, du * k * du, h),
                    1e-12 * e0);
    }
    EXPECT_NEAR(e0 - energy(), dissipated, 1e-10 * e0);
    const Real omega = std::sqrt(k / m), zeta = damping.ratio(omega);
    const Real expected = e0 * std::exp(-2.0 * zeta * omega * steps * h);
    EXPECT_NEAR(energy(), expected, 0.02 * expected);
}

}  // namespace
}  // namespace pdamp
