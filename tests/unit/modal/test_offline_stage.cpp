#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/config/load.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/modal/offline_stage.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

const fs::path source_dir = PDAMP_SOURCE_DIR;

CaseConfig small_plate(const std::vector<std::string>& overrides = {}) {
    return load_case(source_dir / "tests" / "data" / "modal_small_plate.toml", overrides);
}

TEST(OfflineStage, ContainerLowersF1AndStiffensThePatch) {
    const CaseConfig with = small_plate();
    const CaseConfig without = small_plate({"particles.mass_ratio=0", "container.mass=1e-9 kg"});
    const OfflineResult a = compute_modes(with);
    const OfflineResult b = compute_modes(without);
    EXPECT_LT(a.basis.frequencies_hz(0), b.basis.frequencies_hz(0));
    EXPECT_EQ(a.basis.container.rows(), 6);
    // On the plate's mirrored mesh the patch's centroid is the bottom face's centre.
    EXPECT_NEAR((a.basis.container_reference - Vec3(0, 0, -0.002)).norm(), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(a.basis.container_mass_kg, 0.02);
    // k1 is static: the container's mass does not change it.
    EXPECT_NEAR(a.basis.k1_n_per_m / b.basis.k1_n_per_m, 1.0, 1e-9);
    // Adding a mass m at the centre: m1 grows by about m (the first mode hardly changes shape
    // under a compact rigid mass), within 15 %.
    EXPECT_NEAR((a.basis.m1_kg - b.basis.m1_kg) / 0.02, 1.0, 0.15);
    // The modes seen by the container: unit translation z ~ the sensor's u_z for mode 1.
    EXPECT_NEAR(a.basis.container(2, 0) / a.basis.sensor(2, 0), 1.0, 0.05);
}

TEST(OfflineStage, ParticleCountFollowsTheMassRatio) {
    const CaseConfig config = small_plate();
    const OfflineResult offline = compute_modes(config);
    const Real m_p = 7850.0 * pi * std::pow(0.004, 3) / 6.0;
    EXPECT_NEAR(offline.particles.particle_mass_kg, m_p, 1e-15);
    EXPECT_EQ(offline.particles.count, std::lround(0.10 * offline.basis.m1_kg / m_p));
    EXPECT_NEAR(offline.particles.mass_ratio, offline.particles.count * m_p / offline.basis.m1_kg,
                1e-12);
    EXPECT_NEAR(offline.particles.mass_ratio, 0.10, 0.5 * m_p / offline.basis.m1_kg + 1e-12);

    ParticlesConfig given = config.particles;
    given.mass_ratio.reset();
    given.count = 37;
    const ParticleLoad load = particle_load(given, config.materials, 0.2);
    EXPECT_EQ(load.count, 37);
    EXPECT_NEAR(load.total_mass_kg, 37 * m_p, 1e-15);
    EXPECT_NEAR(load.mass_ratio, 37 * m_p / 0.2, 1e-12);
}

TEST(OfflineStage, HashKeyNamesEveryInputAndChangesWithThem) {
    const CaseConfig base = small_plate();
    const OfflineOptions options;
    const std::string key = basis_hash_key(base, options);
    EXPECT_EQ(key, basis_hash_key(small_plate(), options));
    for (const char* name : {"plate.thickness=", "plate.youngs_modulus=", "mesh.nx=",
                             "container.mass=", "modes.count=", "modes.shift=", "impactor.x="}) {
        EXPECT_NE(key.find(name), std::string::npos) << name;
    }
    for (const char* change : {"plate.thickness=5 mm", "mesh.nx=14", "modes.count=5",
                               "container.mass=30 g", "modes.shift=-100", "impactor.x=10 mm"}) {
        EXPECT_NE(basis_hash_key(small_plate({change}), options), key) << change;
    }
    // What the basis does not depend on leaves the hash alone.
    EXPECT_EQ(basis_hash_key(small_plate({"particles.mass_ratio=20 %"}), options), key);
    EXPECT_NE(basis_hash_key(small_plate({"mesh.edge_grading=0.3"}), options), key);
}

TEST(OfflineStage, BasisCacheIsReusedAndRecomputedWhenStale) {
    const fs::path dir = fs::temp_directory_path() / "pdamp_basis_cache_test";
    fs::remove_all(dir);
    ::setenv("PDAMP_CACHE_DIR", dir.c_str(), 1);
    const CaseConfig config = small_plate();
    const CachedBasis first = load_or_compute_basis(config);
    EXPECT_FALSE(first.from_cache);
    EXPECT_EQ(first.path.parent_path(), dir);
    EXPECT_TRUE(fs::exists(first.path));
    const CachedBasis second = load_or_compute_basis(config);
    EXPECT_TRUE(second.from_cache);
    EXPECT_EQ(second.basis.eigenvalues, first.basis.eigenvalues);
    EXPECT_EQ(second.basis.impact, first.basis.impact);

    // Another input: another file.
    const CachedBasis other = load_or_compute_basis(small_plate({"modes.count=3"}));
    EXPECT_FALSE(other.from_cache);
    EXPECT_NE(other.path, first.path);

    // A damaged file is recomputed and replaced, not trusted and not a crash.
    {
        std::ofstream damage(first.path, std::ios::binary | std::ios::in | std::ios::out);
        damage.seekp(200);
        damage.put('\x7f');
    }
    const CachedBasis again = load_or_compute_basis(config);
    EXPECT_FALSE(again.from_cache);
    EXPECT_NE(again.reason.find("checksum"), std::string::npos) << again.reason;
    EXPECT_EQ(again.basis.eigenvalues, first.basis.eigenvalues);
    EXPECT_TRUE(load_or_compute_basis(config).from_cache);
    ::unsetenv("PDAMP_CACHE_DIR");
    fs::remove_all(dir);
}

}  // namespace
}  // namespace pdamp
