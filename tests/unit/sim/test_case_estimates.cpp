#include <cmath>

#include <gtest/gtest.h>

#include "pdamp/config/load.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/sim/case_estimates.hpp"

namespace pdamp {
namespace {

const std::filesystem::path config_dir = std::filesystem::path(PDAMP_SOURCE_DIR) / "configs";

TEST(ThinPlate, ClampedAcrylicPlateByHand) {
    // E = 3.2 GPa, nu = 0.35, rho = 1190, 400 x 400 x 5 mm:
    // D = 3.2e9 * 0.005^3 / (12 * 0.8775) = 37.987 N m,
    // f1 = 35.985 / (2 pi 0.16) * sqrt(37.987 / 5.95) = 90.444 Hz, k1 = D / (0.0056 * 0.16).
    const CaseConfig config = load_case(config_dir / "plate_bare.toml");
    const auto estimate =
        thin_plate_estimate(config.plate, config.materials.material(config.plate.material));
    ASSERT_TRUE(estimate.has_value());
    EXPECT_NEAR(estimate->flexural_rigidity, 37.987, 1e-3);
    EXPECT_NEAR(estimate->f1_hz, 90.444, 1e-3);
    EXPECT_NEAR(estimate->k1_n_per_m, 42396.0, 1.0);
    const Real omega = 2.0 * pi * estimate->f1_hz;
    EXPECT_NEAR(estimate->m1_kg * omega * omega, estimate->k1_n_per_m, 1e-9 * estimate->k1_n_per_m);
    EXPECT_NEAR(plate_mass(config.plate, config.materials.material("acrylic")), 0.952, 1e-9);
}

TEST(ThinPlate, FrequencyScalesAsThicknessOverSpanSquared) {
    const CaseConfig thin = load_case(config_dir / "plate_bare.toml");
    const CaseConfig thick =
        load_case(config_dir / "plate_bare.toml",
                  {"plate.thickness=0.01", "plate.length=0.8", "plate.width=0.8"});
    const Material& acrylic = thin.materials.material("acrylic");
    // f ~ h / a^2: twice the thickness over four times the area is half the frequency.
    EXPECT_NEAR(thin_plate_estimate(thick.plate, acrylic)->f1_hz,
                0.5 * thin_plate_estimate(thin.plate, acrylic)->f1_hz, 1e-9);
    const CaseConfig rectangle = load_case(config_dir / "plate_bare.toml", {"plate.width=0.3"});
    EXPECT_FALSE(thin_plate_estimate(rectangle.plate, acrylic).has_value());
}

TEST(CaseEstimates, ImpactSpeedOfTheStudysDrop) {
    const CaseConfig config = load_case(config_dir / "fig8b.toml");
    EXPECT_NEAR(impact_speed(config.impactor), std::sqrt(2.0 * 9.80665 * 0.99), 1e-12);
    EXPECT_NEAR(impact_speed(config.impactor), 4.407, 1e-3);
}

}  // namespace
}  // namespace pdamp
