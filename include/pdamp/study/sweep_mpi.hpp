#pragma once
// A sweep on the ranks of an MPI job (`mpirun -n N pdamp sweep ...`): rank 0 prepares it as
// the thread pool does (every basis computed once, study/sweep_case.hpp) and hands its cases
// out one at a time, costliest first, to every rank's worker threads, its own included; each
// case runs into its folder on the shared file system exactly as it would on one machine, so
// sweep.csv, sweep_summary.csv and every case's files are those of `pdamp sweep --jobs 1`
// (summary.json's run_by and wall times aside). Precision-driven seeding is planned on rank 0
// as each result arrives (study/sweep_plan.hpp), so it works across ranks unchanged.
//
// Protocol (one integer per message, study/mpi_session.hpp): a worker rank sends `request`
// for each idle thread; rank 0 answers `assign` (a case index), `wait` (nothing free yet: ask
// again shortly) or `stop` (the sweep is over, or a stop was asked for); the worker answers
// each assigned case with `result` when its folder is written, and rank 0 reads the row from
// the folder. Both sides send `heartbeat` every second. A rank silent for longer than
// `rank_timeout_s` is taken for dead: its running cases become interrupted rows (and
// failure.json in their folders), the rest of the sweep goes on, and `--resume` reruns only
// those. A worker that hears nothing from rank 0 for as long stops its cases and exits.
// (Open MPI's mpirun aborts the whole job when a rank dies unless started with
// --enable-recovery; then every rank's running cases end interrupted and the tables say so.)

#include <filesystem>
#include <vector>

#include "pdamp/study/mpi_session.hpp"
#include "pdamp/study/sweep_runner.hpp"

namespace pdamp {

struct DistributedSweepOptions {
    /// A rank silent this long is taken for dead, s.
    Real rank_timeout_s = 60.0;
};

/// Runs the sweep on every rank of `mpi` (all ranks call it with the same sweep and cases).
/// On rank 0: the sweep's outcome, its tables written. On the others: what that rank ran.
[[nodiscard]] SweepOutcome run_sweep_on_ranks(const SweepConfig& sweep,
                                              const std::vector<SweepCase>& cases,
                                              const std::filesystem::path& sweep_dir,
                                              const SweepRunOptions& options, MpiSession& mpi,
                                              const DistributedSweepOptions& distributed = {});

}  // namespace pdamp
