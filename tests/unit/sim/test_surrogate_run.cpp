// `pdamp run --model surrogate` (sim/impact_run.hpp with plate/surrogate_plate.hpp) on a
// coarse fig8b: its table measured by the shaker once and read back, a bed that only rides
// acting as the added mass it is, and a preloaded plate that stays at rest.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/analysis/response_metrics.hpp"
#include "pdamp/config/load.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/sim/effective_field_cache.hpp"
#include "pdamp/sim/impact_run.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

/// fig8b on a coarse plate with a small shaker table (two seeds, few cycles), cached in a
/// folder of its own.
CaseConfig coarse_surrogate(std::vector<std::string> overrides) {
    static const bool cache_set = [] {
        const fs::path cache = fs::temp_directory_path() / "pdamp_test_surrogate_cache";
        ::setenv("PDAMP_CACHE_DIR", cache.c_str(), 1);
        return true;
    }();
    (void)cache_set;
    overrides.insert(overrides.begin(), {"mesh.nx=10", "mesh.ny=10", "mesh.nz=1", "modes.count=24",
                                         "plate.model=surrogate", "shake.cycles=4",
                                         "shake.discard_cycles=3", "shake.seeds=[1, 2]"});
    return load_case(fs::path(PDAMP_SOURCE_DIR) / "configs" / "fig8b.toml", overrides);
}

TEST(SurrogateRun, BedThatOnlyRidesIsAnAddedMassAndItsTableIsCached) {
    // A table measured at Gamma 0.5 only: M' = M_p and M'' = 0 wherever the plate takes it (its
    // edge is held), so the plate rings at f1 / sqrt(1 + lambda) with its own Rayleigh ratio.
    const CaseConfig config = coarse_surrogate({"shake.acceleration=[0.5]", "time.duration=0.2"});
    const RunResult first = run_impact(config);
    ASSERT_EQ(first.status, RunStatus::completed) << first.error;
    ASSERT_TRUE(first.surrogate.has_value());
    EXPECT_EQ(first.model, "surrogate");
    EXPECT_EQ(first.surrogate->frequencies_hz.size(), 2u);
    const ResponseMetrics m = analyse_response(first.series.t_s, first.series.w_center_m);
    const Real riding_hz = first.f1_hz / std::sqrt(1.0 + first.mass_ratio);
    EXPECT_NEAR(m.dominant_frequency_hz, riding_hz, 0.01 * riding_hz);
    const Real zeta1 = (*config.damping.zeta)[0];
    EXPECT_NEAR(m.equivalent_damping_ratio, zeta1, 0.1 * zeta1);
    EXPECT_GT(first.surrogate->largest_gamma, 0.5);
    EXPECT_LT(first.energy.balance_relative_error, 1e-2);

    // The second run reads the table back and gives the same answer to the bit.
    const RunResult second = run_impact(config);
    ASSERT_TRUE(second.surrogate.has_value());
    EXPECT_TRUE(second.surrogate->table_from_cache);
    EXPECT_EQ(first.series.w_center_m, second.series.w_center_m);
}

TEST(SurrogateRun, PreloadedPlateStaysAtRestUnderTheBedsWeight) {
    const CaseConfig config = coarse_surrogate(
        {"shake.acceleration=[0.5]", "impactor.enabled=false", "time.duration=0.01"});
    const RunResult run = run_impact(config);
    ASSERT_EQ(run.status, RunStatus::completed) << run.error;
    EXPECT_NEAR(run.preload.force.z(), -run.particle_count * run.particle_mass_kg * 9.80665, 1e-12);
    Real drift = 0.0;
    for (const Real w : run.series.w_center_m) {
        drift = std::max(drift, std::abs(w));
    }
    EXPECT_LT(drift, 1e-9);
}

TEST(SurrogateRun, RefusesACaseWithoutParticles) {
    EXPECT_THROW((void)run_impact(coarse_surrogate({"particles.mass_ratio=0"})), InputError);
}

/// fig8b's damper as the shaker sees it (its count realised, its frequencies given), with
/// `overrides`, and the content hash of its table.
std::uint64_t table_hash(std::vector<std::string> overrides) {
    overrides.insert(overrides.begin(), {"mesh.nx=10", "mesh.ny=10", "mesh.nz=1"});
    CaseConfig config = load_case(fs::path(PDAMP_SOURCE_DIR) / "configs" / "fig8b.toml", overrides);
    config.particles.count = 144;
    config.particles.mass_ratio.reset();
    config.shake.frequency_hz = {64.0, 76.0};
    return effective_field_hash(config, 144);
}

TEST(EffectiveFieldCache, HashFollowsWhatTheShakersAnswerDependsOn) {
    const std::uint64_t base = table_hash({});
    for (const char* changed : {"shake.cycles=12", "shake.acceleration=[0.5, 2.0]",
                                "shake.seeds=[4, 5, 6]", "container.inner_height=9 mm",
                                "particles.diameter=3.9 mm", "container.wall_material=steel"}) {
        EXPECT_NE(table_hash({changed}), base) << changed;
    }
    // What only the plate or the ball sees leaves the table as it is.
    for (const char* same : {"damping.zeta=[0.02, 0.02]", "plate.model=surrogate",
                             "time.duration=0.1 s", "mesh.nx=12"}) {
        EXPECT_EQ(table_hash({same}), base) << same;
    }
}

TEST(EffectiveFieldCache, ReadsBackExactlyAndRefusesAnotherHashOrADamagedFile) {
    const EffectiveFieldTable table{.frequencies_hz = {64.0, 76.0},
                                    .gammas = {0.5, 2.0, 5.0},
                                    .real_over_mp = {1.0, 0.9, 0.4, 1.0, 0.8, 1.0 / 3.0},
                                    .imag_over_mp = {0.0, 0.2, 0.1, 0.01, 0.3, 0.2},
                                    .bed_mass_kg = 0.0482};
    const fs::path path = fs::temp_directory_path() / "pdamp_test_effective_field.txt";
    write_effective_field(path, 42, table, 12.5);
    const auto read = read_effective_field(path, 42);
    ASSERT_TRUE(read.has_value());
    EXPECT_EQ(read->first.real_over_mp, table.real_over_mp);
    EXPECT_EQ(read->first.imag_over_mp, table.imag_over_mp);
    EXPECT_EQ(read->first.gammas, table.gammas);
    EXPECT_EQ(read->first.bed_mass_kg, table.bed_mass_kg);
    EXPECT_EQ(read->second, 12.5);
    EXPECT_FALSE(read_effective_field(path, 43).has_value());
    // One digit of M' changed: the checksum no longer matches.
    std::stringstream text;
    text << std::ifstream(path).rdbuf();
    std::string damaged = text.str();
    const auto at = damaged.find("real_over_mp=") + 14;
    damaged[at] = damaged[at] == '1' ? '2' : '1';
    std::ofstream(path) << damaged;
    EXPECT_FALSE(read_effective_field(path, 42).has_value());
    fs::remove(path);
}

}  // namespace
}  // namespace pdamp
