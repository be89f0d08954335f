// The checks a case gets before any expensive work (sim/case_checks.hpp): every refusal names
// the key at fault and the figure it would need, and the default case passes.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pdamp/config/load.hpp"
#include "pdamp/core/input_file.hpp"
#include "pdamp/dem/container.hpp"
#include "pdamp/dem/fill.hpp"
#include "pdamp/sim/case_checks.hpp"

namespace pdamp {
namespace {

using ::testing::HasSubstr;

/// The checks run without a cached basis: estimates, not the FEM.
class CaseChecks : public ::testing::Test {
  protected:
    void SetUp() override {
        m_cache = std::filesystem::temp_directory_path() /
                  ("pdamp-case-checks-" + std::to_string(::getpid()));
        ::setenv("PDAMP_CACHE_DIR", m_cache.c_str(), 1);
    }
    void TearDown() override {
        ::unsetenv("PDAMP_CACHE_DIR");
        std::filesystem::remove_all(m_cache);
    }

    /// configs/default.toml with `mass_ratio` replaced by `particles_line` (when given) and the
    /// overrides applied.
    static CaseConfig default_case(const std::vector<std::string>& overrides = {},
                                   const std::string& particles_line = "") {
        std::string text = read_input_file(PDAMP_SOURCE_DIR "/configs/default.toml", "case file",
                                           max_text_file_bytes);
        if (!particles_line.empty()) {
            const auto at = text.find("mass_ratio = ");
            text.replace(at, text.find('\n', at) - at, particles_line);
        }
        return parse_case(text, PDAMP_SOURCE_DIR "/configs/default.toml", overrides);
    }

    /// The message of the InputError estimate_case (and, given a budget, check_budget) throws.
    static std::string refusal(const std::vector<std::string>& overrides,
                               PlateModelKind model = PlateModelKind::modal,
                               const WorkBudget* budget = nullptr,
                               const std::string& particles_line = "") {
        try {
            const CaseEstimate estimate =
                estimate_case(default_case(overrides, particles_line), model);
            if (budget) {
                check_budget(estimate, *budget, "pdamp run");
            }
        } catch (const InputError& error) {
            return error.what();
        }
        return "(accepted)";
    }

  private:
    std::filesystem::path m_cache;
};

TEST_F(CaseChecks, DefaultCaseIsEstimatedAndWithinTheBudget) {
    const CaseEstimate e = estimate_case(default_case(), PlateModelKind::modal);
    EXPECT_FALSE(e.m1_from_basis);
    // The thin-plate m1 with the 60 g container, against the FEM's 0.202 kg.
    EXPECT_NEAR(e.m1_kg, 0.20, 0.02);
    EXPECT_NEAR(static_cast<Real>(e.particle_count), 144.0, 15.0);
    EXPECT_EQ(e.particle_capacity,
              fill_capacity(ContainerGeometry::box(0.06, 0.06, 0.0085), 0.002));
    // 44 x 44 x 1 boxes of TET10: 87 x 87 x 3 nodes off the clamped faces.
    EXPECT_EQ(e.dofs, 3 * 87 * 87 * 3);
    EXPECT_NEAR(e.dt_s, 2.29e-7, 0.01e-7);
    EXPECT_EQ(e.impact_steps, static_cast<Index>(std::ceil(0.5 / e.dt_s)));
    EXPECT_GT(e.settle_steps, 0);
    EXPECT_NO_THROW(check_budget(e, WorkBudget{}, "pdamp run"));
}

TEST_F(CaseChecks, CountBeyondTheLatticeIsRefusedWithTheCapacity) {
    const Index capacity = fill_capacity(ContainerGeometry::box(0.06, 0.06, 0.0085), 0.002);
    const std::string message = refusal({}, PlateModelKind::modal, nullptr, "count = 500");
    EXPECT_THAT(message, HasSubstr("key 'particles.count': 500 spheres of 4 mm; at most " +
                                   std::to_string(capacity) + " fit"));
    EXPECT_EQ(refusal({}, PlateModelKind::modal, nullptr, "count = " + std::to_string(capacity)),
              "(accepted)");
}

TEST_F(CaseChecks, MassRatioThatCannotFitIsRefusedBeforeTheBasis) {
    // 90 % of m1 ~ 0.2 kg is some 690 spheres of 4 mm; the cavity holds fewer.
    EXPECT_THAT(refusal({"particles.mass_ratio=0.9"}),
                HasSubstr("key 'particles.mass_ratio': lambda = 90 % of m1 = "));
    EXPECT_THAT(refusal({"particles.mass_ratio=0.9"}), HasSubstr("thin-plate estimate"));
}

TEST_F(CaseChecks, TinySpheresAreRefusedWithTheCountTheyNeed) {
    // Formerly an int overflow: a negative particle count and a run that "completed".
    const std::string message = refusal({"particles.diameter=1e-6"});
    EXPECT_THAT(message, HasSubstr("key 'particles.mass_ratio'"));
    EXPECT_THAT(message, HasSubstr("e+12 spheres of 0.001 mm (particles.diameter)"));
    EXPECT_THAT(message, HasSubstr("pdamp fills at most 10000000"));
}

TEST_F(CaseChecks, PlateStepsTheModelCannotTakeAreRefusedBeforeTheBasis) {
    // The modal plate shortens a plate step its contacts are too short for.
    EXPECT_EQ(refusal({"time.modal_dt=1e-3"}), "(accepted)");
    EXPECT_EQ(refusal({"time.modal_dt=1e-3"}, PlateModelKind::full), "(accepted)");
    EXPECT_THAT(refusal({"time.full_dt=3e-7"}, PlateModelKind::full),
                HasSubstr("key 'time.full_dt': a FEM step of one DEM step is unstable"));
    EXPECT_EQ(refusal({"time.full_dt=3e-7"}), "(accepted)");
}

TEST_F(CaseChecks, ShiftFarFromTheModesIsRefusedWithItsBounds) {
    EXPECT_THAT(refusal({"modes.shift=-1e12"}),
                HasSubstr("key 'modes.shift': -1e+12 rad^2/s^2 is so far below the modes"));
    // f1 is near 80 Hz: (2 pi 80)^2 = 2.5e5 rad^2/s^2.
    EXPECT_THAT(refusal({"modes.shift=3e5"}),
                HasSubstr("key 'modes.shift': 3e+05 rad^2/s^2 lies too close to or above"));
    EXPECT_EQ(refusal({"modes.shift=-1e4"}), "(accepted)");
}

TEST_F(CaseChecks, WorkBeyondTheBudgetIsRefusedUnlessForced) {
    const WorkBudget budget;
    EXPECT_THAT(refusal({"time.duration=1e9"}, PlateModelKind::modal, &budget),
                HasSubstr("of memory"));
    EXPECT_THAT(
        refusal({"time.duration=50", "time.output_interval=0.1"}, PlateModelKind::modal, &budget),
        HasSubstr("DEM steps of 2.29e-07 s"));
    EXPECT_THAT(
        refusal({"time.duration=50", "time.output_interval=0.1"}, PlateModelKind::modal, &budget),
        HasSubstr("--force runs it anyway"));
    EXPECT_THAT(refusal({"mesh.nx=2000", "mesh.ny=2000"}, PlateModelKind::modal, &budget),
                HasSubstr("of memory (143928009 plate DOFs"));
    // The same cases pass the checks that do not depend on the budget.
    EXPECT_EQ(refusal({"mesh.nx=2000", "mesh.ny=2000"}), "(accepted)");
}

}  // namespace
}  // namespace pdamp
