#pragma once
// The sweep's runner: a pool of worker threads, each taking the next case, running it into its
// folder (study/case_run.hpp) and adding its row to sweep.csv (study/sweep_table.hpp), which is
// rewritten atomically after every case, rows in case order, so an interrupted sweep keeps
// every finished case and --resume runs only the others.
//
// Shared work is done once. Before the pool starts, the offline basis of every distinct plate
// and container (one content hash, modal/offline_stage.hpp) is loaded or computed, serially:
// the workers then only read the cache, and CHOLMOD and the BLAS run on one thread. Cases whose
// settled bed has the same hash (sim/settled_bed.hpp: they differ only after the settling)
// wait for the first of them to settle and write it, then read it; no two workers settle or
// write the same bed. A fresh and a cached bed or basis give the same results bit for bit, and
// a case owns its own DEM world and plate, so the results do not depend on the job count.
//
// A case that fails (an input its run refuses, a blow-up, an offline stage that fails) is a
// row with its status and error; the others run on.
//
//     SweepOutcome outcome = run_sweep(sweep, expand_sweep(sweep), "results/fig5", {.jobs = 2});

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pdamp/core/types.hpp"
#include "pdamp/study/sweep_config.hpp"

namespace pdamp {

struct SweepProgress {
    int total = 0;  ///< cases this call runs (without those resumed)
    int done = 0;   ///< of those, finished (whatever their status)
    int running = 0;
    int failed = 0;   ///< finished with a status other than completed
    int skipped = 0;  ///< already completed (--resume)
    Real elapsed_s = 0.0;
    std::optional<Real> remaining_s;  ///< estimated from the cases finished so far
};

struct SweepRunOptions {
    int jobs = 0;  ///< worker threads; 0: std::thread::hardware_concurrency()
    /// Skip the cases whose folder already holds a completed summary.json.
    bool resume = false;
    /// Run only this case, and leave sweep.csv alone (a job array's task: gather the rows
    /// afterwards with rebuild_sweep_csv).
    std::optional<int> only_case;
    /// Called (from any worker, one call at a time) when a case starts or finishes.
    std::function<void(const SweepProgress&)> progress;
    /// Hears the shared work done before the pool starts ("basis 1/2: computing ...").
    std::function<void(const std::string&)> note;
    /// Set to stop: running cases end after their current step (status interrupted), no new
    /// case starts.
    const std::atomic<bool>* stop_requested = nullptr;
};

struct SweepOutcome {
    int cases = 0;        ///< in the sweep
    int run = 0;          ///< run by this call
    int completed = 0;    ///< of those
    int failed = 0;       ///< of those: failed or interrupted
    int skipped = 0;      ///< already completed
    int not_started = 0;  ///< left when a stop was requested
    Real wall_time_s = 0.0;
    std::filesystem::path csv;  ///< empty for a single case
};

[[nodiscard]] int default_job_count();

/// Runs the sweep's cases into sweep_dir/case-NNNN. InputError for a case index out of range;
/// every failure of a case is recorded in its row.
[[nodiscard]] SweepOutcome run_sweep(const SweepConfig& sweep, const std::vector<SweepCase>& cases,
                                     const std::filesystem::path& sweep_dir,
                                     const SweepRunOptions& options = {});

}  // namespace pdamp
