#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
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

// Thin-plate references for the clamped square plate of side a: f_i = lambda_i^2 /
// (2 pi a^2) sqrt(D / (rho h)), D = E h^3 / (12 (1 - nu^2)), lambda_i^2 from Leissa (1969);
// centre stiffness under a point load D / (0.00560 a^2) (Timoshenko & Woinowsky-Krieger).
struct ThinPlate {
    Real a, h;
    Material material;
    [[nodiscard]] Real rigidity() const {
        const Real nu = material.poisson_ratio;
        return material.youngs_modulus * h * h * h / (12.0 * (1.0 - nu * nu));
    }
    [[nodiscard]] Real frequency(Real lambda_squared) const {
        return lambda_squared / (2.0 * pi * a * a) * std::sqrt(rigidity() / (material.density * h));
    }
    [[nodiscard]] Real centre_stiffness() const { return rigidity() / (0.00560 * a * a); }
};

constexpr Real leissa_lambda_squared[6] = {35.985, 73.394, 73.394, 108.22, 131.58, 132.20};

ThinPlate thin_plate_of(const CaseConfig& config) {
    return {config.plate.length, config.plate.thickness,
            config.materials.material(config.plate.material)};
}

// configs/plate_bare.toml as shipped (its mesh, the default grading), six modes.
TEST(PlatePhysics, PlateBareMatchesThinPlateTheory) {
    const CaseConfig config =
        load_case(source_dir / "configs" / "plate_bare.toml",
                  {"modes.count=6", "damping.zeta_modes=[1, 6]", "modes.enrichment=none",
                   "modes.impact_modes=0", "modes.impact_residual=false"});
    const OfflineResult offline = compute_modes(config);
    const ThinPlate thin = thin_plate_of(config);
    const VecX& f = offline.basis.frequencies_hz;
    ASSERT_EQ(f.size(), 6);
    EXPECT_NEAR(f(0) / thin.frequency(leissa_lambda_squared[0]), 1.0, 0.01);
    for (int i = 1; i < 6; ++i) {
        EXPECT_NEAR(f(i) / thin.frequency(leissa_lambda_squared[i]), 1.0, 0.02) << "mode " << i + 1;
    }
    // The (1,2)/(2,1) pair of the symmetric mesh is degenerate, and both are found.
    EXPECT_NEAR(f(2) / f(1), 1.0, 1e-8);
    EXPECT_NEAR(offline.basis.k1_n_per_m / thin.centre_stiffness(), 1.0, 0.03);
    EXPECT_NEAR(offline.basis.m1_kg, offline.basis.k1_n_per_m / std::pow(2.0 * pi * f(0), 2),
                1e-12);
    EXPECT_NEAR(offline.basis.plate_mass_kg, 1190.0 * 0.4 * 0.4 * 0.005, 1e-9);
    EXPECT_EQ(offline.basis.container_mass_kg, 0.0);
    EXPECT_EQ(offline.basis.container.size(), 0);
    EXPECT_EQ(offline.particles.count, 0);
    EXPECT_LT(offline.eigen.residuals.maxCoeff(), 1e-6);
    EXPECT_LT(offline.eigen.orthogonality_error, 1e-8);
    // The first mode's modal mass at the centre: for the thin clamped plate's first mode
    // about 0.16 of the plate's mass (int phi^2 dA / phi_c^2 ~ 0.165 a^2 for the beam-function
    // mode); a band wide enough for the 3D mode shape, narrow enough to catch a wrong scaling.
    EXPECT_NEAR(offline.basis.modal_mass_center_kg(0) / offline.basis.plate_mass_kg, 0.165, 0.01);
}

// f1 over a mesh sequence: errors against thin-plate theory shrink monotonically.
TEST(PlatePhysics, FirstFrequencyConvergesUnderMeshRefinement) {
    const int sizes[] = {12, 16, 24, 32};
    std::vector<Real> errors;
    std::printf("%6s %6s %8s %12s %10s\n", "nx=ny", "nz", "DOFs", "f1 (Hz)", "vs thin");
    for (const int n : sizes) {
        const CaseConfig config =
            load_case(source_dir / "configs" / "plate_bare.toml",
                      {"modes.count=2", "damping.zeta_modes=[1, 2]", "mesh.nx=" + std::to_string(n),
                       "mesh.ny=" + std::to_string(n), "mesh.nz=2"});
        const OfflineResult offline = compute_modes(config);
        const Real f1 = offline.basis.frequencies_hz(0);
        const Real thin = thin_plate_of(config).frequency(leissa_lambda_squared[0]);
        errors.push_back(f1 / thin - 1.0);
        std::printf("%6d %6d %8ld %12.4f %+9.3f%%\n", n, 2, static_cast<long>(offline.basis.dofs),
                    f1, 100.0 * errors.back());
    }
    for (std::size_t i = 1; i < errors.size(); ++i) {
        EXPECT_LT(errors[i], errors[i - 1]) << "f1 does not decrease from mesh " << i;
        // A conforming displacement model converges from above (Rayleigh-Ritz bound) to a
        // 3D limit about 0.2 % under thin-plate theory (docs/design.md).
        EXPECT_GT(errors[i], -0.004);
    }
    EXPECT_LT(errors.back(), 0.006);
}

/// tests/unit/mesh/data/plate.geo meshed by Gmsh at the given element size (m) into the test
/// temporary folder; std::runtime_error when Gmsh fails.
fs::path gmsh_plate_mesh(const std::string& name, Real size) {
    const fs::path msh = fs::path(::testing::TempDir()) / name;
    const std::string command =
        "/usr/bin/gmsh -3 -order 2 -format msh41 " +
        (source_dir / "tests" / "unit" / "mesh" / "data" / "plate.geo").string() +
        " -setnumber size " + std::to_string(size) + " -o " + msh.string() + " > /dev/null 2>&1";
    if (std::system(command.c_str()) != 0) {
        throw std::runtime_error("failed: " + command);
    }
    return msh;
}

/// The bare plate case on a Gmsh mesh: `length` as configured (the mesh is 400 mm), and
/// `modes` the lines of its [modes] table.
CaseConfig gmsh_plate_case(const fs::path& msh, const std::string& length,
                           const std::string& modes) {
    return parse_case(R"(
materials_file = "../../configs/materials.toml"
[plate]
length = ")" + length + R"("
width = "400 mm"
thickness = "5 mm"
material = "acrylic"
[mesh]
source = "gmsh"
file = ")" + msh.string() +
                          R"("
[modes]
)" + modes + R"(
[impactor]
material = "steel"
diameter = "12.7 mm"
drop_height = "990 mm"
[time]
duration = "0.5 s"
output_interval = "50 us"
settle_time = "0.3 s"
)",
                      source_dir / "tests" / "data" / "gmsh_plate.toml");
}

// The same plate meshed by Gmsh (unstructured TET10, tests/unit/mesh/data/plate.geo) and by
// the structured generator: two different discretisations of one problem agree on f1.
TEST(PlatePhysics, GmshMeshGivesTheStructuredF1) {
    if (!fs::exists("/usr/bin/gmsh")) {
        GTEST_SKIP() << "gmsh is not installed";
    }
    const fs::path msh = gmsh_plate_mesh("plate_modal_test.msh", 0.009);
    const CaseConfig gmsh = gmsh_plate_case(msh, "400 mm", "count = 2");
    const CaseConfig structured = load_case(
        source_dir / "configs" / "plate_bare.toml",
        {"modes.count=2", "damping.zeta_modes=[1, 2]", "mesh.nx=32", "mesh.ny=32", "mesh.nz=2"});
    const OfflineResult a = compute_modes(gmsh);
    const OfflineResult b = compute_modes(structured);
    const Real fa = a.basis.frequencies_hz(0), fb = b.basis.frequencies_hz(0);
    std::printf("f1: gmsh %.4f Hz (%ld DOFs), structured %.4f Hz (%ld DOFs), %+.3f %%\n", fa,
                static_cast<long>(a.basis.dofs), fb, static_cast<long>(b.basis.dofs),
                100.0 * (fa / fb - 1.0));
    EXPECT_NEAR(fa / fb, 1.0, 0.005);
    EXPECT_NEAR(a.basis.plate_mass_kg, b.basis.plate_mass_kg, 1e-9);
}

// A Gmsh plate that is not the configured one where pdamp puts it (centred, top at +h/2) is
// refused: its patches would be placed on the wrong nodes.
TEST(PlatePhysics, GmshMeshOfAnotherPlateIsRefused) {
    if (!fs::exists("/usr/bin/gmsh")) {
        GTEST_SKIP() << "gmsh is not installed";
    }
    const fs::path msh = gmsh_plate_mesh("plate_placement_test.msh", 0.05);
    const auto with_length = [&](const std::string& length) {
        return gmsh_plate_case(msh, length, "count = 2\nenrichment = \"none\"");
    };
    EXPECT_NO_THROW((void)compute_modes(with_length("400 mm")));
    try {
        (void)compute_modes(with_length("500 mm"));
        FAIL() << "a 400 mm mesh of a 500 mm plate was accepted";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("mesh.file"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("centred"), std::string::npos) << error.what();
    }
}

}  // namespace
}  // namespace pdamp
