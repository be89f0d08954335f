#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "pdamp/config/load.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/io/modes_output.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

CaseConfig small_config() {
    // A small plate with a box container and steel particles: fast, and every key has a value;
    // its eigenmodes alone, without the impact's modes.
    return load_case(fs::path(PDAMP_SOURCE_DIR) / "tests" / "data" / "modal_small_plate.toml",
                     {"modes.impact_modes=0"});
}

TEST(ModesOutput, JsonHasTheInterfaceKeysWithConsistentValues) {
    const CaseConfig config = small_config();
    const OfflineResult offline = compute_modes(config);
    const nlohmann::json j = modes_json(offline, config);
    for (const char* key :
         {"frequencies_hz", "modal_mass_center_kg", "k1_n_per_m", "m1_kg", "plate_mass_kg",
          "container_mass_kg", "nodes", "dofs", "elements", "eigensolver", "particle_count",
          "particle_mass_kg", "plate", "config"}) {
        EXPECT_TRUE(j.contains(key)) << key;
    }
    for (const char* key : {"name", "converged", "time_s"}) {
        EXPECT_TRUE(j["eigensolver"].contains(key)) << key;
    }
    for (const char* key :
         {"length", "width", "thickness", "density", "youngs_modulus", "poisson_ratio"}) {
        EXPECT_TRUE(j["plate"].contains(key)) << key;
    }
    ASSERT_EQ(j["frequencies_hz"].size(), 4U);
    const Real f1 = j["frequencies_hz"][0];
    const Real k1 = j["k1_n_per_m"];
    EXPECT_NEAR(Real(j["m1_kg"]), k1 / std::pow(2.0 * pi * f1, 2), 1e-12 * k1);
    EXPECT_NEAR(Real(j["plate_mass_kg"]), 1190.0 * 0.2 * 0.16 * 0.004, 1e-12);
    EXPECT_DOUBLE_EQ(Real(j["container_mass_kg"]), 0.02);
    EXPECT_EQ(Real(j["plate"]["youngs_modulus"]), 3.2e9);
    // N = round(lambda m1 / m_p), m_p = rho pi d^3 / 6.
    const Real m_p = 7850.0 * pi * std::pow(0.004, 3) / 6.0;
    const int n = j["particle_count"];
    EXPECT_EQ(n, static_cast<int>(std::lround(0.10 * Real(j["m1_kg"]) / m_p)));
    EXPECT_NEAR(Real(j["particle_mass_kg"]), n * m_p, 1e-15);
    EXPECT_GE(int(j["eigensolver"]["converged"]), 4);
    EXPECT_TRUE(j["config"].is_object());
    EXPECT_DOUBLE_EQ(Real(j["config"]["plate"]["length"]), 0.2);
}

TEST(ModesOutput, WritesTheThreeFilesAndTheBasisReadsBack) {
    const CaseConfig config = small_config();
    const OfflineResult offline = compute_modes(config);
    const fs::path dir = fs::temp_directory_path() / "pdamp_modes_output_test";
    fs::remove_all(dir);
    const ModesFiles files = write_modes_outputs(dir, offline, config);
    EXPECT_TRUE(fs::exists(files.json));
    EXPECT_TRUE(fs::exists(files.vtu));
    const BasisReadResult read = read_basis_file(files.basis, offline.basis.content_hash);
    ASSERT_EQ(read.status, BasisStatus::ok) << read.reason;
    EXPECT_EQ(read.basis->eigenvalues, offline.basis.eigenvalues);
    EXPECT_EQ(read.basis->container.rows(), 6);
    std::ifstream json(files.json);
    const nlohmann::json j = nlohmann::json::parse(json);
    EXPECT_EQ(j["basis"]["content_hash"], hash_hex(offline.basis.content_hash));
    const std::vector<PointField> fields = mode_shape_fields(offline);
    ASSERT_EQ(fields.size(), 4U);
    EXPECT_EQ(fields[0].values.cols(), offline.mesh.node_count());
    fs::remove_all(dir);
}

}  // namespace
}  // namespace pdamp
