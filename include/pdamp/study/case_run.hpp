#pragma once
// One case run into its results folder, as `pdamp run` does it and every case of a sweep
// does: the online stage (sim/impact_run.hpp), with VTK frames (io/run_vtk.hpp) when
// output.vtk_interval > 0, then case.toml, summary.json, timeseries.csv and
// damping_per_cycle.csv (analysis/run_outputs.hpp).
//
//     CaseRun run = run_case(load_case("configs/fig8b.toml"), "results/fig8b", {});
//     if (run.result.status != RunStatus::completed) { /* run.result.error; files written */ }

#include <filesystem>
#include <functional>
#include <string>

#include "pdamp/analysis/run_outputs.hpp"
#include "pdamp/config/case_config.hpp"
#include "pdamp/sim/impact_run.hpp"

namespace pdamp {

struct CaseRun {
    RunResult result;
    RunFiles files;
};

/// Runs the case and writes its folder, replacing what it held (core/staged_folder.hpp; check
/// it with check_results_folder first). `options.frame` is set here when the case asks for VTK
/// frames; `note` hears what takes time before the run starts (may be empty); `provenance` goes
/// into summary.json and case.toml. Exceptions of run_impact (InputError for a case that cannot
/// run) pass through, with the folder as it was.
[[nodiscard]] CaseRun run_case(const CaseConfig& config, const std::filesystem::path& folder,
                               RunOptions options,
                               const std::function<void(const std::string&)>& note = {},
                               const Provenance& provenance = {});

}  // namespace pdamp
