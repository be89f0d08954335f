#include <algorithm>
#include <cmath>
#include <filesystem>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/analysis/mean_difference.hpp"
#include "pdamp/analysis/run_comparison.hpp"
#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/io/timeseries_csv.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

/// A results folder holding a completed run, a decaying 80 Hz ring of the given amplitude, of
/// particles.seed `seed` started from the settled bed `bed` (none when empty).
fs::path fake_run(const std::string& name, Real amplitude, Real zeta, Real wall_time_s,
                  int seed = 1, const std::string& bed = "",
                  const std::string& status = "completed", Real mass_ratio = 0.1) {
    const fs::path folder = fs::temp_directory_path() / "pdamp_compare_test" / name;
    RunSeries series;
    for (int i = 0; i <= 8000; ++i) {
        const Real t = 5e-5 * i;
        const Real omega = 2.0 * pi * 80.0;
        series.t_s.push_back(t);
        series.w_center_m.push_back(amplitude * std::exp(-zeta * omega * t) * std::sin(omega * t));
        for (auto* column :
             {&series.v_center_m_s, &series.impactor_height_m, &series.impactor_speed_m_s,
              &series.container_w_m, &series.particle_kinetic_j, &series.impact_force_n}) {
            column->push_back(0.0);
        }
    }
    write_timeseries_csv(folder / "timeseries.csv", series);
    nlohmann::json summary = {
        {"status", status},
        {"model", "modal"},
        {"peak_displacement_m", amplitude},
        {"equivalent_damping_ratio", zeta},
        {"dominant_frequency_hz", 80.0},
        {"wall_time_s", wall_time_s},
        {"config", {{"particles", {{"seed", seed}, {"mass_ratio", mass_ratio}}}}}};
    if (!bed.empty()) {
        summary["settled_bed_hash"] = bed;
    }
    write_file_atomically(folder / "summary.json", summary.dump());
    return folder;
}

TEST(RunComparison, ARunAgainstItselfDiffersInNothing) {
    const fs::path a = fake_run("same", 5e-4, 0.02, 2.0);
    const RunComparison c = compare_runs(a, a, 0.2);
    EXPECT_EQ(c.nrmse, 0.0);
    EXPECT_EQ(c.envelope_nrmse, 0.0);
    EXPECT_EQ(c.peak_rel_diff, 0.0);
    EXPECT_EQ(c.zeta_rel_diff, 0.0);
    EXPECT_EQ(c.wall_time_ratio, 1.0);
    EXPECT_EQ(c.window_end_s, 0.2);
}

TEST(RunComparison, ScaledRunDiffersByItsScale) {
    const fs::path a = fake_run("scaled", 1.01 * 5e-4, 0.02, 0.5);
    const fs::path b = fake_run("reference", 5e-4, 0.02, 50.0);
    const RunComparison c = compare_runs(a, b, 0.2);
    EXPECT_NEAR(c.nrmse, 0.01, 1e-9);
    EXPECT_NEAR(c.envelope_nrmse, 0.01, 1e-9);
    EXPECT_NEAR(c.peak_rel_diff, 0.01, 1e-12);
    EXPECT_NEAR(c.wall_time_ratio, 100.0, 1e-12);
    const nlohmann::json j = comparison_json(c, a, b);
    for (const char* key :
         {"nrmse", "peak_rel_diff", "zeta_rel_diff", "window_s", "wall_time_ratio"}) {
        EXPECT_TRUE(j.contains(key)) << key;
    }
}

TEST(RunComparison, MoreDampingShowsInTheEnvelope) {
    const fs::path a = fake_run("damped", 5e-4, 0.04, 1.0);
    const fs::path b = fake_run("lightly", 5e-4, 0.02, 1.0);
    const RunComparison c = compare_runs(a, b, 0.4);
    EXPECT_NEAR(c.zeta_rel_diff, 1.0, 1e-12);
    EXPECT_GT(c.envelope_nrmse, 0.2);
}

// A decaying sinusoid's cycle amplitude about a centre c is A exp(-sigma c) times
// sqrt(sinh(sigma T) / (sigma T)) = 1 + (sigma T)^2 / 12 + ... (the decay weighted over one
// period T): 0.13 % at zeta = 0.02.
TEST(CycleEnvelope, OfADecayingSinusoidIsItsAmplitude) {
    const Real f = 80.0, zeta = 0.02, amplitude = 5e-4;
    const Real omega = 2.0 * pi * f, sigma = zeta * omega;
    std::vector<Real> t, w;
    for (int i = 0; i <= 8000; ++i) {
        t.push_back(5e-5 * i);
        w.push_back(amplitude * std::exp(-sigma * t.back()) * std::sin(omega * t.back()));
    }
    const std::vector<Peak> envelope = cycle_envelope(t, w);
    ASSERT_GT(envelope.size(), 50U);
    const Real bias = std::sqrt(std::sinh(sigma / f) / (sigma / f));
    for (const Peak& p : envelope) {
        EXPECT_NEAR(p.value / (amplitude * std::exp(-sigma * p.time_s) * bias), 1.0, 2e-3)
            << p.time_s;
    }
}

// Two modes, the second at r = 5.3 times the frequency and 0.4 of the amplitude of the first: a
// raw peak of |w| is a1 +- a2 by the phase of the second, the cycle amplitude about it
// sqrt(a1^2 + a2^2) up to the modes' cross term over one period of the first, at most
// a1 a2 (1 / (r - 1) + 1 / (r + 1)) / pi, 2.2 % of the amplitude here, and the second mode's
// decay over that period (0.3 %).
TEST(CycleEnvelope, SeesAHigherModeInQuadratureNotAsBeating) {
    const Real f1 = 80.0, f2 = 5.3 * f1, a1 = 5e-4, a2 = 0.4 * a1, zeta = 0.01;
    const Real omega1 = 2.0 * pi * f1, omega2 = 2.0 * pi * f2;
    const auto amplitude1 = [&](Real time) { return a1 * std::exp(-zeta * omega1 * time); };
    const auto amplitude2 = [&](Real time) { return a2 * std::exp(-zeta * omega2 * time); };
    std::vector<Real> t, w;
    for (int i = 0; i <= 8000; ++i) {
        const Real time = 2.5e-5 * i;
        t.push_back(time);
        w.push_back(amplitude1(time) * std::sin(omega1 * time) +
                    amplitude2(time) * std::sin(omega2 * time + 0.7));
    }
    Real worst_cycle = 0.0, worst_peak = 0.0;
    for (const Peak& p : cycle_envelope(t, w)) {
        const Real expected = std::hypot(amplitude1(p.time_s), amplitude2(p.time_s));
        worst_cycle = std::max(worst_cycle, std::abs(p.value / expected - 1.0));
        // The raw peak at the same centre, against the same amplitude.
        const std::size_t i = static_cast<std::size_t>(std::lround(p.time_s / 2.5e-5));
        worst_peak = std::max(worst_peak, std::abs(std::abs(w[i]) / expected - 1.0));
    }
    EXPECT_LT(worst_cycle, 0.035);
    EXPECT_GT(worst_peak, 0.15);
}

// Ensemble A: two realisations at 0.98 and 1.02 of an amplitude, B: two at 1.01. The means
// differ by 1 - 1 / 1.01; A's members lie 2 % about its mean, so its scatter is
// sqrt((0.02^2 + 0.02^2) / (2 - 1)), and the standard error of the difference of the means
// is that over sqrt(2), relative to B's mean.
TEST(EnsembleComparison, MeansScatterAndNoiseOfScaledRealisations) {
    const Real a0 = 5e-4;
    const std::vector<fs::path> a = {fake_run("ens_a1", 0.98 * a0, 0.02, 1.0),
                                     fake_run("ens_a2", 1.02 * a0, 0.02, 1.0)};
    const std::vector<fs::path> b = {fake_run("ens_b1", 1.01 * a0, 0.02, 1.0),
                                     fake_run("ens_b2", 1.01 * a0, 0.02, 1.0)};
    const EnsembleComparison e = compare_ensembles(a, b, 0.2);
    EXPECT_EQ(e.size_a, 2);
    EXPECT_EQ(e.size_b, 2);
    EXPECT_NEAR(e.envelope_nrmse, 1.0 - 1.0 / 1.01, 1e-9);
    EXPECT_NEAR(e.envelope_scatter_a, std::sqrt(2.0) * 0.02, 1e-9);
    EXPECT_NEAR(e.envelope_scatter_b, 0.0, 1e-12);
    EXPECT_NEAR(e.envelope_noise, 0.02 / 1.01, 1e-9);
    EXPECT_NEAR(e.peak_rel_diff, 1.0 / 1.01 - 1.0, 1e-12);
    EXPECT_NEAR(e.peak_scatter_a, std::sqrt(2.0) * 0.02, 1e-12);
    EXPECT_NEAR(e.peak_noise, 0.02 / 1.01, 1e-12);
    EXPECT_NEAR(e.zeta_rel_diff, 0.0, 1e-12);
    // The window is where every member's envelope is drawn: from the first whole cycle on.
    EXPECT_GT(e.window_begin_s, 0.5 / 80.0);
    EXPECT_LE(e.window_end_s, 0.2);
    ASSERT_EQ(e.envelopes.members_a.size(), 2U);
    EXPECT_EQ(e.envelopes.t_s.size(), e.envelopes.mean_b.size());
    const nlohmann::json j = ensemble_json(e, a, b);
    for (const char* key : {"envelope_nrmse", "envelope_noise", "envelope_scatter_a",
                            "peak_rel_diff", "zeta_rel_diff", "window_s", "runs_a"}) {
        EXPECT_TRUE(j.contains(key)) << key;
    }
    // A single realisation has no scatter to tell.
    const EnsembleComparison one = compare_ensembles(std::span(a).first(1), b, 0.2);
    EXPECT_TRUE(std::isnan(one.envelope_scatter_a));
    EXPECT_NEAR(one.envelope_nrmse, 1.0 - 0.98 / 1.01, 1e-9);
}

// Paired by seed, A = {0.98, 1.02} and B = {0.97, 1.01} of an amplitude differ member by member
// by the same 0.01: the difference of the means, 0.01 / 0.99, is then certain (no chance part),
// while unpaired the members' scatter would blur it.
// B's members are listed in the other order: they pair by their settled beds, not by position.
TEST(EnsembleComparison, PairedMembersCancelTheirCommonScatter) {
    const Real a0 = 5e-4;
    const std::vector<fs::path> a = {fake_run("pair_a1", 0.98 * a0, 0.02, 1.0, 1, "bed1"),
                                     fake_run("pair_a2", 1.02 * a0, 0.02, 1.0, 2, "bed2")};
    const std::vector<fs::path> b = {fake_run("pair_b2", 1.01 * a0, 0.02, 1.0, 2, "bed2"),
                                     fake_run("pair_b1", 0.97 * a0, 0.02, 1.0, 1, "bed1")};
    const EnsembleComparison paired = compare_ensembles(a, b, 0.2, Pairing::required);
    const EnsembleComparison unpaired = compare_ensembles(a, b, 0.2, Pairing::never);
    EXPECT_TRUE(paired.paired);
    EXPECT_TRUE(compare_ensembles(a, b, 0.2).paired);  // automatic
    EXPECT_NEAR(paired.envelope_nrmse, 0.01 / 0.99, 1e-9);
    EXPECT_NEAR(paired.envelope_noise, 0.0, 1e-9);
    EXPECT_NEAR(paired.peak_noise, 0.0, 1e-12);
    EXPECT_NEAR(paired.peak_rel_diff, 0.01 / 0.99, 1e-12);
    // The difference of the peaks is exactly 0.01 a0 pair by pair: an interval of width zero.
    const MeanDifference& peak = paired.differences.metrics[1].difference;
    EXPECT_EQ(paired.differences.metrics[1].metric, "peak_displacement_m");
    EXPECT_TRUE(peak.paired);
    EXPECT_NEAR(peak.difference, 0.01 * a0, 1e-15);
    EXPECT_NEAR(peak.ci_high - peak.ci_low, 0.0, 1e-15);
    // Unpaired, each side's members lie 0.02 about its mean, s = sqrt(2) 0.02 a side.
    EXPECT_NEAR(unpaired.envelope_noise, std::sqrt(2.0) * 0.02 / 0.99, 1e-9);
    EXPECT_EQ(paired.envelope_scatter_a, unpaired.envelope_scatter_a);
    const MeanDifference& welch = unpaired.differences.metrics[1].difference;
    EXPECT_FALSE(welch.paired);
    const std::vector<Real> peaks_a = {0.98 * a0, 1.02 * a0}, peaks_b = {1.01 * a0, 0.97 * a0};
    EXPECT_EQ(welch.ci_low, welch_difference(peaks_a, peaks_b).ci_low);
    EXPECT_FALSE(welch.significant());
    // One member of B has no partner: automatic pairing falls back to Welch, required refuses.
    EXPECT_FALSE(compare_ensembles(a, std::span(b).first(1), 0.2).paired);
    EXPECT_THROW((void)compare_ensembles(a, std::span(b).first(1), 0.2, Pairing::required),
                 InputError);
}

TEST(EnsembleComparison, RefusesInterruptedRunsAndEnsemblesThatDifferInMoreThanTheSeed) {
    const fs::path one = fake_run("mixed_1", 5e-4, 0.02, 1.0, 1);
    const fs::path two = fake_run("mixed_2", 5e-4, 0.02, 1.0, 2);
    const fs::path other = fake_run("mixed_3", 5e-4, 0.02, 1.0, 3, "", "completed", 0.2);
    const fs::path stopped = fake_run("mixed_4", 5e-4, 0.02, 1.0, 4, "", "interrupted");
    const std::vector<fs::path> same = {one, two}, mixed = {one, two, other}, cut = {one, stopped};
    EXPECT_NO_THROW(check_one_ensemble(same, "A"));
    try {
        check_one_ensemble(mixed, "A");
        ADD_FAILURE() << "an ensemble mixing two mass ratios was accepted";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("particles.mass_ratio = 0.1"), std::string::npos)
            << error.what();
    }
    EXPECT_THROW(check_one_ensemble(cut, "A"), InputError);
    EXPECT_THROW((void)compare_runs(stopped, one, 0.2), InputError);
    EXPECT_THROW((void)compare_ensembles(mixed, same, 0.2), InputError);
}

TEST(EnsembleComparison, AFolderOfRunsIsAnEnsemble) {
    const fs::path folder = fs::temp_directory_path() / "pdamp_compare_test" / "folder_of_runs";
    fs::remove_all(folder);
    fake_run("folder_of_runs/case-0001", 5e-4, 0.02, 1.0, 2);
    fake_run("folder_of_runs/case-0000", 5e-4, 0.02, 1.0, 1);
    fs::create_directories(folder / "not-a-run");
    EXPECT_EQ(ensemble_runs(folder),
              (std::vector<fs::path>{folder / "case-0000", folder / "case-0001"}));
    EXPECT_EQ(ensemble_runs(folder / "case-0001"), (std::vector<fs::path>{folder / "case-0001"}));
    EXPECT_THROW((void)ensemble_runs(folder / "not-a-run"), InputError);
}

TEST(RunComparison, AWindowTooShortNamesTheOptionAndAMissingWallTimeGivesNoRatio) {
    const fs::path a = fake_run("no_wall_time", 5e-4, 0.02, 0.0);
    try {
        (void)compare_runs(a, a, 1e-9);
        ADD_FAILURE() << "a window of 1e-9 s was accepted";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("--window"), std::string::npos) << error.what();
    }
    EXPECT_TRUE(std::isnan(compare_runs(a, a, 0.2).wall_time_ratio));
}

TEST(EnsembleComparison, EmptyEnsembleIsAnInputError) {
    const std::vector<fs::path> b = {fake_run("ens_only", 5e-4, 0.02, 1.0)};
    EXPECT_THROW((void)compare_ensembles({}, b, 0.2), InputError);
}

TEST(RunComparison, MissingFolderIsAnInputError) {
    EXPECT_THROW((void)compare_runs("/nonexistent/a", "/nonexistent/b", 0.2), InputError);
}

}  // namespace
}  // namespace pdamp
