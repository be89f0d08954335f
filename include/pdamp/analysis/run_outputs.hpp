#pragma once
// The results folder of `pdamp run` (docs/interface.md, "Outputs"):
//
//   case.toml               the resolved case, runnable as is (config/standalone_case.hpp)
//   summary.json            every key docs/interface.md lists, the fit window, the status, and
//                           how the run was made (pdamp_version, command_line, started_at,
//                           config_hash)
//   timeseries.csv          io/timeseries_csv.hpp
//   damping_per_cycle.csv   time_s, amplitude_m, damping_ratio: one row a cycle of the
//                           centre displacement (particle damping depends on the amplitude)
//   damping_vs_amplitude.csv  the robust zeta(A): one row per window of several cycles
//                           (analysis/amplitude_damping.hpp)
//
// Each file is written atomically; a run that stopped early still writes them all, with its
// status and error in the summary.
//
//     RunFiles files = write_run_outputs("results/fig8b", config, run_impact(config));

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "pdamp/analysis/response_metrics.hpp"
#include "pdamp/config/case_config.hpp"
#include "pdamp/core/version.hpp"
#include "pdamp/sim/impact_run.hpp"

namespace pdamp {

/// The metrics of the centre displacement, or the reason they could not be computed (a record
/// too short or too quiet).
struct RunMetrics {
    std::optional<ResponseMetrics> metrics;
    std::string unavailable;
};

[[nodiscard]] RunMetrics run_metrics(const RunResult& result);

[[nodiscard]] nlohmann::json run_summary_json(const CaseConfig& config, const RunResult& result,
                                              const RunMetrics& metrics,
                                              const Provenance& provenance = {});

struct RunFiles {
    std::filesystem::path summary, timeseries, damping_per_cycle, damping_vs_amplitude;
    RunMetrics metrics;
};

RunFiles write_run_outputs(const std::filesystem::path& folder, const CaseConfig& config,
                           const RunResult& result, const Provenance& provenance = {});

}  // namespace pdamp
