#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "pdamp/analysis/run_comparison.hpp"
#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/io/timeseries_csv.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

/// A results folder holding a decaying 80 Hz ring of the given amplitude.
fs::path fake_run(const std::string& name, Real amplitude, Real zeta, Real wall_time_s) {
    const fs::path folder = fs::temp_directory_path() / "pdamp_compare_test" / name;
    RunSeries series;
    for (int i = 0; i <= 8000; ++i) {
        const Real t = 5e-5 * i;
        const Real omega = 2.0 * pi * 80.0;
        series.t_s.push_back(t);
        series.w_center_m.push_back(amplitude * std::exp(-zeta * omega * t) * std::sin(omega * t));
        for (auto* column :
             {&series.v_center_m_s, &series.impactor_height_m, &series.impactor_speed_m_s,
              &series.container_w_m, &series.particle_kinetic_j}) {
            column->push_back(0.0);
        }
    }
    write_timeseries_csv(folder / "timeseries.csv", series);
    const nlohmann::json summary = {{"peak_displacement_m", amplitude},
                                    {"equivalent_damping_ratio", zeta},
                                    {"dominant_frequency_hz", 80.0},
                                    {"wall_time_s", wall_time_s}};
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

TEST(RunComparison, MissingFolderIsAnInputError) {
    EXPECT_THROW((void)compare_runs("/nonexistent/a", "/nonexistent/b", 0.2), InputError);
}

}  // namespace
}  // namespace pdamp
