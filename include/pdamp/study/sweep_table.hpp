#pragma once
// sweep.csv (docs/interface.md, "Outputs"), one row a case in case-index order: the varied keys
// (sweep_columns), then particle_count, mass_ratio, equivalent_damping_ratio, settling_time_s,
// peak_displacement_m, rms_displacement_m, wall_time_s, status, then the case index and the
// error of a case that did not complete.
//
// A row is read back from its case's folder, never from memory: from summary.json (what
// `pdamp run` writes, analysis/run_outputs.hpp), or from failure.json for a case that could
// not run at all. So the file written as the cases finish and the one rebuilt from the folders
// afterwards (a job array's cases, each run alone) are the same bytes.
//
//     results/fig5_mass_ratio/sweep.csv
//     results/fig5_mass_ratio/case-0000/summary.json, timeseries.csv, damping_per_cycle.csv

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pdamp/core/types.hpp"
#include "pdamp/study/sweep_config.hpp"

namespace pdamp {

/// The folder of case `index` in the sweep's results folder: "case-0007".
[[nodiscard]] std::filesystem::path case_folder(const std::filesystem::path& sweep_dir, int index);

/// The folder holds a summary.json whose status is "completed".
[[nodiscard]] bool case_completed(const std::filesystem::path& folder);

/// Records a case that could not run (its basis, its particles or its time step refused) as
/// failure.json: {"status": "failed", "error": ..., "config_hash": ...}. Atomic.
void write_case_failure(const std::filesystem::path& folder, const std::string& error,
                        const std::string& config_hash);

/// Removes what an earlier run of the case left, so the folder says what this run did.
void clear_case_results(const std::filesystem::path& folder);

struct SweepRow {
    int index = 0;
    std::string status;              ///< "completed", "interrupted" or "failed"
    std::vector<std::string> cells;  ///< one per sweep_csv_header() column
    /// The row's numbers by column (particle_count, ..., wall_time_s); a metric the run could
    /// not give is absent.
    std::map<std::string, Real> numbers;
    std::string config_hash;  ///< of the case that made it (summary.json); empty if unknown
    std::string settled_bed;  ///< summary.json "settled_bed_hash"; empty without one

    [[nodiscard]] bool completed() const { return status == "completed"; }
    /// The column's number, NaN when absent.
    [[nodiscard]] Real number(const std::string& column) const;
};

/// The metrics a sweep summarises over seeds, in sweep.csv's order.
[[nodiscard]] const std::vector<std::string>& sweep_metric_columns();

/// The row of a case that failed with `error` and left nothing readable in its folder.
[[nodiscard]] SweepRow failed_sweep_row(const SweepCase& sweep_case, const std::string& error);

/// The row of a case that was running on an executor that died (an MPI rank that stopped
/// answering): interrupted, with `reason`; --resume runs it again. Also written to the case's
/// folder as failure.json (status interrupted), so that --collect sees the same.
[[nodiscard]] SweepRow interrupted_sweep_row(const SweepCase& sweep_case,
                                             const std::filesystem::path& folder,
                                             const std::string& reason);

/// The case's row from its folder; nullopt when the case has not run (no summary.json and no
/// failure.json). An unreadable summary gives a row with status "failed" and the reason.
[[nodiscard]] std::optional<SweepRow> read_sweep_row(const SweepCase& sweep_case,
                                                     const std::filesystem::path& folder);

[[nodiscard]] std::vector<std::string> sweep_csv_header(const SweepConfig& sweep);

/// One CSV line of cells, each quoted as RFC 4180 asks when it holds a comma, a quote or a
/// line break.
[[nodiscard]] std::string csv_line(const std::vector<std::string>& cells);

/// The header and the rows, sorted by case index; cells quoted as RFC 4180 asks.
[[nodiscard]] std::string sweep_csv_text(const SweepConfig& sweep, std::vector<SweepRow> rows);

}  // namespace pdamp
