// The enriched basis converges faster on the impact than the plain one: the bare
// plate struck at the centre, on a coarse mesh (12 x 12 x 1, 5.6k DOFs) so that a plain basis
// of 300 modes is a converged reference, over the first 50 ms.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/config/load.hpp"
#include "pdamp/sim/impact_run.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

RunResult bare_run(const std::vector<std::string>& modes) {
    static const bool cache_set = [] {
        const fs::path cache = fs::temp_directory_path() / "pdamp_test_enrichment_cache";
        ::setenv("PDAMP_CACHE_DIR", cache.c_str(), 1);
        return true;
    }();
    (void)cache_set;
    // The enrichment alone: without the impact's modes and residual (their own tests).
    std::vector<std::string> overrides{"mesh.nx=12", "mesh.ny=12", "time.duration=0.05",
                                       "modes.impact_modes=0", "modes.impact_residual=false"};
    overrides.insert(overrides.end(), modes.begin(), modes.end());
    const RunResult run = run_impact(
        load_case(fs::path(PDAMP_SOURCE_DIR) / "configs" / "plate_bare.toml", overrides));
    EXPECT_EQ(run.status, RunStatus::completed) << run.error;
    return run;
}

struct Errors {
    Real first_peak = 0.0;  ///< relative
    Real nrmse = 0.0;       ///< rms(w - w_ref) / rms(w_ref)
};

/// Both series sample the same output instants from the impact on.
Errors errors(const RunResult& run, const RunResult& reference) {
    const std::vector<Real>& w = run.series.w_center_m;
    const std::vector<Real>& r = reference.series.w_center_m;
    EXPECT_EQ(w.size(), r.size());
    const std::size_t n = std::min(w.size(), r.size());
    Real difference = 0.0, size = 0.0;
    Real peak = 0.0, reference_peak = 0.0;
    bool peak_done = false, reference_done = false;
    for (std::size_t i = 0; i < n; ++i) {
        difference += (w[i] - r[i]) * (w[i] - r[i]);
        size += r[i] * r[i];
        // The first peak: the largest |w| before w first changes sign.
        if (!peak_done) {
            peak_done = i > 0 && w[i] * w[i - 1] < 0.0;
            peak = peak_done ? peak : std::max(peak, std::abs(w[i]));
        }
        if (!reference_done) {
            reference_done = i > 0 && r[i] * r[i - 1] < 0.0;
            reference_peak =
                reference_done ? reference_peak : std::max(reference_peak, std::abs(r[i]));
        }
    }
    return {peak / reference_peak - 1.0, std::sqrt(difference / size)};
}

TEST(EnrichmentConvergence, EnrichedBasisOfThirtyVectorsBeatsThePlainOne) {
    const RunResult reference = bare_run({"modes.count=300", "modes.enrichment=none"});
    // 30 vectors each: 30 eigenmodes; 24 eigenmodes + the 3 static vectors of the impact
    // patch + 3 further Ritz blocks of its normal load.
    const std::vector<std::string> ritz{"modes.enrichment=ritz", "modes.ritz_blocks=4"};
    const auto with = [&](std::vector<std::string> a, const std::vector<std::string>& b) {
        a.insert(a.end(), b.begin(), b.end());
        return a;
    };
    const Errors plain = errors(bare_run({"modes.count=30", "modes.enrichment=none"}), reference);
    const Errors enriched = errors(bare_run(with({"modes.count=24"}, ritz)), reference);
    std::printf("30 vectors: plain first peak %+.2f %%, NRMSE %.2f %%; ritz %+.2f %%, %.2f %%\n",
                100 * plain.first_peak, 100 * plain.nrmse, 100 * enriched.first_peak,
                100 * enriched.nrmse);
    // Measured: plain +6.8 % on the first peak, 6.8 % NRMSE; ritz +1.6 %, 1.7 %.
    EXPECT_GT(std::abs(plain.first_peak), 0.04);
    EXPECT_LT(std::abs(enriched.first_peak), std::abs(plain.first_peak) / 3.0);
    EXPECT_LT(enriched.nrmse, plain.nrmse / 3.0);
    EXPECT_LT(enriched.nrmse, 0.025);
    // And both converge: 80 vectors of either are closer than 30 plain ones.
    const Errors plain80 = errors(bare_run({"modes.count=80", "modes.enrichment=none"}), reference);
    const Errors enriched80 = errors(bare_run(with({"modes.count=74"}, ritz)), reference);
    std::printf("80 vectors: plain first peak %+.2f %%, NRMSE %.2f %%; ritz %+.2f %%, %.2f %%\n",
                100 * plain80.first_peak, 100 * plain80.nrmse, 100 * enriched80.first_peak,
                100 * enriched80.nrmse);
    // Measured: plain +2.2 %, 2.4 %; ritz +0.8 %, 0.8 %.
    EXPECT_LT(plain80.nrmse, plain.nrmse);
    EXPECT_LT(enriched80.nrmse, enriched.nrmse);
    EXPECT_LT(enriched80.nrmse, 0.01);
    EXPECT_LT(enriched80.nrmse, plain80.nrmse / 2.0);
}

}  // namespace
}  // namespace pdamp
