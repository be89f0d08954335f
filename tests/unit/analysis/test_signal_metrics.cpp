#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/analysis/signal_metrics.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"

namespace pdamp {
namespace {

std::vector<Real> times(Real dt, int n) {
    std::vector<Real> t(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        t[static_cast<std::size_t>(i)] = dt * i;
    }
    return t;
}

TEST(Rms, OfASineOverWholePeriodsIsAmplitudeOverRootTwo) {
    const std::vector<Real> t = times(1e-4, 10001);
    std::vector<Real> w;
    for (const Real time : t) {
        w.push_back(2.0 * std::sin(2.0 * pi * 20.0 * time));
    }
    EXPECT_NEAR(rms(t, w, 0.0, 1.0), 2.0 / std::sqrt(2.0), 1e-6);
    EXPECT_THROW((void)rms(t, w, 0.5, 0.5), RunError);
}

TEST(Nrmse, IsZeroForIdenticalAndEpsilonForScaled) {
    const std::vector<Real> t = times(1e-4, 2001);
    std::vector<Real> b, a;
    for (const Real time : t) {
        b.push_back(std::sin(2.0 * pi * 30.0 * time));
        a.push_back(1.01 * b.back());
    }
    EXPECT_EQ(normalised_rms_error(t, b, t, b, 0.0, 0.2), 0.0);
    EXPECT_NEAR(normalised_rms_error(t, a, t, b, 0.0, 0.2), 0.01, 1e-12);
}

TEST(Nrmse, InterpolatesTheReferenceOntoTheOtherGrid) {
    const std::vector<Real> fine = times(1e-5, 20001);
    const std::vector<Real> coarse = times(1e-4, 2001);
    const auto f = [](Real time) { return std::sin(2.0 * pi * 30.0 * time); };
    std::vector<Real> w_fine, w_coarse;
    for (const Real time : fine) {
        w_fine.push_back(f(time));
    }
    for (const Real time : coarse) {
        w_coarse.push_back(f(time));
    }
    // Linear interpolation of a 30 Hz sine sampled at 100 kHz errs by about
    // (w dt)^2 / 8 = 2e-5 of the amplitude.
    EXPECT_LT(normalised_rms_error(coarse, w_coarse, fine, w_fine, 0.0, 0.2), 3e-5);
}

TEST(Nrmse, ZeroReferenceIsARunError) {
    const std::vector<Real> t = times(1e-3, 11);
    const std::vector<Real> zero(11, 0.0), one(11, 1.0);
    EXPECT_THROW((void)normalised_rms_error(t, one, t, zero, 0.0, 1.0), RunError);
}

TEST(SettlingTime, FirstSampleAfterTheLastExcursion) {
    const std::vector<Real> t = times(1.0, 6);
    const std::vector<Real> w = {1.0, -0.5, 0.2, -0.01, 0.05, 0.0};
    EXPECT_EQ(settling_time(t, w, 1.0, 0.1), 3.0);
    EXPECT_EQ(settling_time(t, w, 1.0, 0.6), 1.0);
    // Ending on the way down from an exceedance is not settled.
    const std::vector<Real> cut = {1.0, -0.5, 0.2, -0.01, 0.5, 0.0};
    EXPECT_TRUE(std::isinf(settling_time(t, cut, 1.0, 0.1)));
    const std::vector<Real> ringing(6, 1.0);
    EXPECT_TRUE(std::isinf(settling_time(t, ringing, 1.0, 0.1)));
}

TEST(Interpolate, IsLinearAndClamped) {
    const std::vector<Real> t = {0.0, 1.0, 3.0};
    const std::vector<Real> w = {0.0, 2.0, 6.0};
    EXPECT_EQ(interpolate(t, w, 0.5), 1.0);
    EXPECT_EQ(interpolate(t, w, 2.0), 4.0);
    EXPECT_EQ(interpolate(t, w, -1.0), 0.0);
    EXPECT_EQ(interpolate(t, w, 5.0), 6.0);
}

}  // namespace
}  // namespace pdamp
