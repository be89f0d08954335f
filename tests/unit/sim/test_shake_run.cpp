// `pdamp shake` as a whole (sim/shake_run.hpp, analysis/shake_outputs.hpp) on a small damper:
// the bed of every seed settled as `run` settles it, the points on any number of threads with
// the same results, a bed below Gamma = 1 that rides with the container.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/analysis/shake_outputs.hpp"
#include "pdamp/config/load.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/sim/shake_run.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

/// 20 steel spheres of 4 mm in a 20 mm x 20 mm box 8.5 mm high, given by count and shaken
/// at a given frequency, so no basis is needed.
CaseConfig small_damper(std::vector<std::string> overrides = {}) {
    static const bool cache_set = [] {
        const fs::path cache = fs::temp_directory_path() / "pdamp_test_shake_cache";
        ::setenv("PDAMP_CACHE_DIR", cache.c_str(), 1);
        return true;
    }();
    (void)cache_set;
    const std::string text = R"(
[plate]
length = 0.4
width = 0.4
thickness = 0.005
material = "acrylic"
[container]
shape = "box"
inner_length = "20 mm"
inner_width = "20 mm"
inner_height = "8.5 mm"
wall_material = "aluminium"
mass = "10 g"
[particles]
material = "steel"
diameter = "4 mm"
count = 20
[time]
duration = 0.1
settle_time = 0.15
[shake]
frequency = [60.0]
acceleration = [0.5, 3.0]
cycles = 6
discard_cycles = 4
seeds = [1, 2]
)";
    return parse_case(text, fs::path(PDAMP_SOURCE_DIR) / "configs" / "small_damper.toml",
                      overrides);
}

/// shake.csv without its wall_time_s column, the one thing that may differ between runs.
std::string without_wall_times(const std::string& csv) {
    std::istringstream in(csv);
    std::string line, out;
    std::getline(in, line);
    std::size_t column = 0;
    for (std::size_t at = 0, next = 0; (next = line.find(',', at)) != std::string::npos;
         at = next + 1, ++column) {
        if (line.substr(at, next - at) == "wall_time_s") {
            break;
        }
    }
    do {
        std::string kept;
        std::size_t c = 0;
        for (std::size_t at = 0;; ++c) {
            const std::size_t next = line.find(',', at);
            if (c != column) {
                kept += line.substr(at, next - at) + ",";
            }
            if (next == std::string::npos) {
                break;
            }
            at = next + 1;
        }
        out += kept + "\n";
    } while (std::getline(in, line));
    return out;
}

TEST(ShakeRun, ResultsDoNotDependOnTheThreadCount) {
    const CaseConfig config = small_damper();
    ShakeRunOptions options;
    options.jobs = 1;
    const ShakeRunResult one = run_shake(config, options);
    options.jobs = 2;
    const ShakeRunResult two = run_shake(config, options);
    ASSERT_EQ(one.status, RunStatus::completed) << one.error;
    ASSERT_EQ(one.rows.size(), 4u);
    EXPECT_EQ(two.jobs, 2);
    EXPECT_EQ(without_wall_times(shake_csv_text(one)), without_wall_times(shake_csv_text(two)));
    EXPECT_EQ(shake_summary_csv_text(one), shake_summary_csv_text(two));
    EXPECT_EQ(shake_waveform_csv_text(one), shake_waveform_csv_text(two));
    // The two seeds settled two different beds, each once (the second run read them back).
    EXPECT_TRUE(two.beds[0].from_cache && two.beds[1].from_cache);
    EXPECT_NE(one.rows[2].measurement->dissipated_ledger_j,
              one.rows[3].measurement->dissipated_ledger_j);
}

TEST(ShakeRun, BedBelowGammaOneRidesWithTheContainer) {
    const ShakeRunResult result = run_shake(small_damper({"shake.acceleration=[0.5]"}));
    ASSERT_EQ(result.status, RunStatus::completed) << result.error;
    EXPECT_EQ(result.particle_count, 20);
    EXPECT_FALSE(result.m1_kg.has_value());  // a count and a frequency: no basis
    for (const ShakeRow& row : result.rows) {
        const ShakeMeasurement& m = *row.measurement;
        EXPECT_NEAR(m.apparent_mass_kg.real() / bed_mass_kg(result), 1.0, 0.02);
        EXPECT_LT(m.apparent_mass_kg.imag() / bed_mass_kg(result), 0.02);
    }
    // One summary row per point, with the seeds' interval about the mean.
    const std::string summary = shake_summary_csv_text(result);
    EXPECT_NE(summary.find("apparent_mass_real_over_mp_ci95_low"), std::string::npos);
    EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 2);
}

TEST(ShakeRun, RefusesADamperWithoutParticles) {
    EXPECT_THROW((void)run_shake(small_damper({"particles.count=0"})), InputError);
}

}  // namespace
}  // namespace pdamp
