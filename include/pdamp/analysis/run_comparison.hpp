#pragma once
// Two runs' centre displacements compared (`pdamp compare`, INTERFACE.md): A is judged against
// the reference B (a reduced run against the full one, say).
//
//   nrmse            rms(w_A - w_B) / rms(w_B) over the window (B interpolated onto A's times)
//   envelope_nrmse   the same of the two envelopes (|w| peaks, interpolated), for runs whose
//                    particles make the phase chaotic while the decay is not
//   peak_rel_diff    (peak_A - peak_B) / peak_B of the largest |w|
//   zeta_rel_diff    (zeta_A - zeta_B) / zeta_B of the fitted equivalent damping ratios
//   frequency_rel_diff  of the dominant frequencies
//   wall_time_ratio  wall_time_B / wall_time_A: how many times faster A ran
//
//     RunComparison c = compare_runs("results/reduced", "results/full", 0.2);

#include <filesystem>

#include <nlohmann/json.hpp>

#include "pdamp/core/types.hpp"

namespace pdamp {

struct RunComparison {
    Real window_begin_s = 0.0;
    Real window_end_s = 0.0;
    Real nrmse = 0.0;
    Real envelope_nrmse = 0.0;
    Real peak_rel_diff = 0.0;
    Real zeta_rel_diff = 0.0;  ///< NaN when either run has no fitted damping
    Real frequency_rel_diff = 0.0;
    Real wall_time_ratio = 0.0;
};

/// Reads both folders' timeseries.csv and summary.json. The window is [0, window_s] cut to the
/// records' common length. InputError for a missing or malformed file.
[[nodiscard]] RunComparison compare_runs(const std::filesystem::path& run_a,
                                         const std::filesystem::path& run_b, Real window_s);

/// compare.json's content: the keys above, window_s = [begin, end], and the two folders.
[[nodiscard]] nlohmann::json comparison_json(const RunComparison& comparison,
                                             const std::filesystem::path& run_a,
                                             const std::filesystem::path& run_b);

}  // namespace pdamp
