// Damping metrics against the analytic free decay of a linear SDOF oscillator,
// w(t) = exp(-zeta w_n t) sin(w_d t), w_d = w_n sqrt(1 - zeta^2).

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/analysis/decay_fit.hpp"
#include "pdamp/analysis/dominant_frequency.hpp"
#include "pdamp/analysis/response_metrics.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"

namespace pdamp {
namespace {

struct Signal {
    std::vector<Real> t, w;
};

struct Sdof {
    Real frequency_hz = 90.0;
    Real zeta = 0.02;
    [[nodiscard]] Real omega_n() const { return 2.0 * pi * frequency_hz; }
    [[nodiscard]] Real omega_d() const { return omega_n() * std::sqrt(1.0 - zeta * zeta); }
    [[nodiscard]] Real operator()(Real t) const {
        return 1e-3 * std::exp(-zeta * omega_n() * t) * std::sin(omega_d() * t);
    }
};

template <class F>
Signal sample(F&& f, Real duration_s, Real dt_s) {
    Signal signal;
    const auto n = static_cast<std::size_t>(std::llround(duration_s / dt_s));
    for (std::size_t i = 0; i <= n; ++i) {
        const Real t = static_cast<Real>(i) * dt_s;
        signal.t.push_back(t);
        signal.w.push_back(f(t));
    }
    return signal;
}

class SdofDecay : public ::testing::TestWithParam<Real> {};

TEST_P(SdofDecay, FitRecoversTheDampingRatio) {
    const Sdof sdof{90.0, GetParam()};
    const Signal signal = sample(sdof, 1.0, 5e-5);
    ResponseMetricsOptions options;
    options.window_end_fraction = 0.02;
    const ResponseMetrics m = analyse_response(signal.t, signal.w, options);

    EXPECT_NEAR(m.equivalent_damping_ratio, sdof.zeta, 2e-3 * sdof.zeta);
    const Real delta = 2.0 * pi * sdof.zeta / std::sqrt(1.0 - sdof.zeta * sdof.zeta);
    EXPECT_NEAR(m.log_decrement, delta, 2e-3 * delta);
    const Real f_d = sdof.omega_d() / (2.0 * pi);
    EXPECT_NEAR(m.dominant_frequency_hz, f_d, 1e-3 * f_d);

    // The first extreme of exp(-a t) sin(w_d t) is at tan(w_d t) = w_d / a.
    const Real t1 = std::atan(sdof.omega_d() / (sdof.zeta * sdof.omega_n())) / sdof.omega_d();
    EXPECT_NEAR(m.first_peak_time_s, t1, 1e-6);
    EXPECT_NEAR(m.first_peak_m, sdof(t1), 1e-5 * sdof(t1));
    EXPECT_NEAR(m.peak_displacement_m, sdof(t1), 1e-3 * sdof(t1));

    // Settling to 10 %: the envelope's ln 10 / (zeta w_n) after the first peak, within half a
    // period (the last crossing of the threshold is on some half cycle).
    const Real expected_settling = t1 + std::log(10.0) / (sdof.zeta * sdof.omega_n());
    EXPECT_NEAR(m.settling_time_s, expected_settling, 0.5 / f_d);

    for (const CycleDamping& cycle : m.cycles) {
        if (cycle.amplitude > 1e-3 * std::abs(m.first_peak_m)) {
            EXPECT_NEAR(cycle.damping_ratio, sdof.zeta, 5e-3 * sdof.zeta) << cycle.time_s;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(DampingRatios, SdofDecay, ::testing::Values(0.005, 0.02, 0.05, 0.1));

TEST(ResponseMetrics, WindowEndsWhereTheEnvelopeFallsToTheStatedFraction) {
    const Sdof sdof;
    const Signal signal = sample(sdof, 1.0, 5e-5);
    const ResponseMetrics m = analyse_response(signal.t, signal.w);  // 5 % by default
    const Real expected = m.first_peak_time_s + std::log(20.0) / (sdof.zeta * sdof.omega_n());
    EXPECT_NEAR(m.window_end_s, expected, 0.5 / sdof.frequency_hz);
    EXPECT_EQ(m.window_begin_s, m.first_peak_time_s);
}

TEST(ResponseMetrics, AMoreDampedHigherModeDoesNotBiasTheFittedRatio) {
    // The struck plate's centre: the first mode (77 Hz, zeta 1.5 %) plus a symmetric mode at
    // 3.66 f1 with 30 % of its amplitude and more damping (Rayleigh above the second
    // reference mode). Peaks of |w| are a1 + a_k early and a1 later, so a fit of the peaks
    // themselves reads the faster decay of a_k as damping of the first mode; the cycle
    // amplitudes see a_k only in quadrature.
    const Sdof first{77.0, 0.015};
    const Sdof higher{3.66 * 77.0, 0.02};
    const Signal signal =
        sample([&](Real t) { return first(t) + 0.3 * higher(t + 1.3e-3); }, 0.3, 5e-5);
    const ResponseMetrics m = analyse_response(signal.t, signal.w);
    EXPECT_NEAR(m.equivalent_damping_ratio, first.zeta, 0.015 * first.zeta);

    const DecayFit of_peaks =
        fit_decay(m.envelope, m.window_begin_s, m.window_end_s, m.dominant_frequency_hz);
    EXPECT_GT(of_peaks.equivalent_damping_ratio - first.zeta, 0.03 * first.zeta);
}

TEST(DecayFit, CycleAmplitudeOfASineIsItsAmplitude) {
    const Real f = 50.0;
    const Signal signal =
        sample([&](Real t) { return 2e-3 * std::sin(2.0 * pi * f * t); }, 0.2, 1e-5);
    const std::vector<Real> centres = {0.005, 0.05, 0.1, 0.195};
    const std::vector<Peak> amplitudes = cycle_amplitudes(signal.t, signal.w, centres, 1.0 / f);
    ASSERT_EQ(amplitudes.size(), 2u);  // the first and last cycles are not wholly recorded
    for (const Peak& a : amplitudes) {
        EXPECT_NEAR(a.value, 2e-3, 1e-3 * 2e-3);  // trapezoidal rule at the window ends
    }
}

TEST(ResponseMetrics, UnsettledRecordHasInfiniteSettlingTime) {
    const Signal signal = sample(Sdof{90.0, 0.001}, 0.2, 5e-5);
    EXPECT_TRUE(std::isinf(analyse_response(signal.t, signal.w).settling_time_s));
}

TEST(ResponseMetrics, FrictionLikeDecayDampsMoreAtSmallAmplitude) {
    // A Coulomb-damped oscillator decays linearly: the same amplitude loss each cycle is a
    // larger fraction of a smaller amplitude, so the equivalent ratio grows as it decays.
    const Real f = 90.0;
    const Signal signal =
        sample([&](Real t) { return std::max(0.0, 1.0 - 4.0 * t) * std::sin(2.0 * pi * f * t); },
               0.24, 2e-5);
    const ResponseMetrics m = analyse_response(signal.t, signal.w);
    ASSERT_GT(m.cycles.size(), 10u);
    for (std::size_t i = 1; i < m.cycles.size(); ++i) {
        EXPECT_LT(m.cycles[i].amplitude, m.cycles[i - 1].amplitude);
        EXPECT_GT(m.cycles[i].damping_ratio, m.cycles[i - 1].damping_ratio);
    }
}

TEST(ResponseMetrics, EveryMetricIsOfTheFreeDecayBeforeTheNextImpact) {
    // The ball strikes again at 0.3 s and sets the plate ringing at the first peak's size.
    const Sdof sdof{90.0, 0.02};
    const Signal signal =
        sample([&](Real t) { return sdof(t) + (t >= 0.3 ? sdof(t - 0.3) : 0.0); }, 0.6, 5e-5);
    ResponseMetricsOptions options;
    options.window_end_limit_s = 0.3;
    const ResponseMetrics m = analyse_response(signal.t, signal.w, options);
    const Real expected_settling =
        m.first_peak_time_s + std::log(10.0) / (sdof.zeta * sdof.omega_n());
    EXPECT_NEAR(m.settling_time_s, expected_settling, 0.5 / sdof.frequency_hz);
    EXPECT_NEAR(m.equivalent_damping_ratio, sdof.zeta, 0.01 * sdof.zeta);
    for (const CycleDamping& cycle : m.cycles) {
        EXPECT_LT(cycle.time_s, 0.3);
        EXPECT_GT(cycle.damping_ratio, 0.0);
    }
    // Without the limit the second strike counts: settling waits for its ring to decay too.
    EXPECT_NEAR(analyse_response(signal.t, signal.w).settling_time_s, 0.3 + expected_settling,
                0.5 / sdof.frequency_hz);
}

TEST(ResponseMetrics, TooShortADecayLeavesOnlyTheDampingUnknown) {
    const Sdof sdof;
    const Signal signal = sample(sdof, 0.5, 5e-5);
    ResponseMetricsOptions options;
    options.window_end_limit_s = 0.012;  // one cycle: two extremes, no fit
    const ResponseMetrics m = analyse_response(signal.t, signal.w, options);
    EXPECT_TRUE(std::isnan(m.equivalent_damping_ratio));
    EXPECT_FALSE(m.fit_unavailable.empty());
    EXPECT_GT(m.peak_displacement_m, 0.0);
    EXPECT_LT(m.first_peak_time_s, 0.004);
}

TEST(DominantFrequency, PicksTheStrongestComponent) {
    const Signal signal = sample(
        [](Real t) { return std::sin(2.0 * pi * 91.3 * t) + 0.3 * std::sin(2.0 * pi * 250.0 * t); },
        0.5, 5e-5);
    EXPECT_NEAR(dominant_frequency(signal.w, 5e-5), 91.3, 0.05);
    // Below the cut-off the strongest component is ignored.
    EXPECT_NEAR(dominant_frequency(signal.w, 5e-5, 150.0), 250.0, 0.1);
}

TEST(DominantFrequency, IgnoresAStaticOffset) {
    const Signal signal =
        sample([](Real t) { return 5.0 + 0.01 * std::sin(2.0 * pi * 40.0 * t); }, 0.5, 1e-4);
    EXPECT_NEAR(dominant_frequency(signal.w, 1e-4), 40.0, 0.05);
}

TEST(DecayFit, TooFewPeaksIsARunError) {
    const std::vector<Peak> peaks = {{0.01, 1.0}, {0.02, -0.5}};
    EXPECT_THROW((void)fit_decay(peaks, 0.0, 1.0, 50.0), RunError);
}

TEST(Envelope, OnePeakPerHalfCycleAtTheSinePeaks) {
    const Signal signal = sample([](Real t) { return std::sin(2.0 * pi * 50.0 * t); }, 0.1, 1e-4);
    const std::vector<Peak> peaks = envelope_peaks(signal.t, signal.w, 0.35 / 50.0);
    ASSERT_EQ(peaks.size(), 10u);
    for (std::size_t k = 0; k < peaks.size(); ++k) {
        EXPECT_NEAR(peaks[k].time_s, (0.25 + 0.5 * static_cast<Real>(k)) / 50.0, 1e-6);
        EXPECT_NEAR(peaks[k].value, k % 2 == 0 ? 1.0 : -1.0, 1e-6);
    }
}

TEST(Envelope, RippleAtTheZeroCrossingsMakesNoExtraHalfCycles) {
    // A 50 Hz decay carrying 5 % of 2 kHz ripple crosses zero several times near each node.
    const Signal signal = sample(
        [](Real t) {
            return std::exp(-5.0 * t) * std::sin(2.0 * pi * 50.0 * t) +
                   0.05 * std::sin(2.0 * pi * 2000.0 * t);
        },
        0.2, 1e-5);
    const std::vector<Peak> peaks = envelope_peaks(signal.t, signal.w, 0.35 / 50.0);
    ASSERT_EQ(peaks.size(), 20u);
    for (std::size_t k = 0; k < peaks.size(); ++k) {
        EXPECT_NEAR(peaks[k].time_s, (0.25 + 0.5 * static_cast<Real>(k)) / 50.0, 0.3e-3);
        EXPECT_EQ(peaks[k].value > 0.0, k % 2 == 0);
    }
}

}  // namespace
}  // namespace pdamp
