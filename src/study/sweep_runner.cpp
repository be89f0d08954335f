#include "pdamp/study/sweep_runner.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/timing.hpp"
#include "pdamp/modal/modal_basis.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/sim/settled_bed.hpp"
#include "pdamp/sim/time_step_choice.hpp"
#include "pdamp/study/case_run.hpp"
#include "pdamp/study/sweep_table.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int no_case = -1;

/// What the serial preparation found for a case.
struct CasePlan {
    std::string error;                 ///< its offline stage failed: it fails without running
    std::optional<std::uint64_t> bed;  ///< its settled bed's hash, when it has particles
    int waits_for = no_case;           ///< the case that settles its bed first
};

void say(const SweepRunOptions& options, const std::string& line) {
    if (options.note) {
        options.note(line);
    }
}

/// Loads or computes the basis of every distinct plate and container once, in the calling
/// thread, and finds which cases share a settled bed. One plan a case, by index.
std::vector<CasePlan> prepare(const std::vector<SweepCase>& cases, const std::vector<int>& runs,
                              const SweepRunOptions& options) {
    std::vector<CasePlan> plans(cases.size());
    std::map<std::uint64_t, std::vector<int>> by_basis;
    for (const int i : runs) {
        try {
            by_basis[fnv1a64(basis_hash_key(cases[static_cast<std::size_t>(i)].config, {}))]
                .push_back(i);
        } catch (const std::exception& error) {
            plans[static_cast<std::size_t>(i)].error = error.what();
        }
    }
    std::map<std::uint64_t, int> bed_settler;
    int basis_number = 0;
    for (const auto& [hash, members] : by_basis) {
        const CaseConfig& first = cases[static_cast<std::size_t>(members.front())].config;
        say(options,
            fmt::format("basis {}/{} (cases {}{}): {}", ++basis_number, by_basis.size(),
                        members.front(), members.size() > 1 ? ", ..." : "", hash_hex(hash)));
        Real m1_kg = 0.0;
        try {
            m1_kg = load_or_compute_basis(first).basis.m1_kg;
        } catch (const std::exception& error) {
            for (const int i : members) {
                plans[static_cast<std::size_t>(i)].error =
                    std::string("offline stage: ") + error.what();
            }
            continue;
        }
        for (const int i : members) {
            const CaseConfig& config = cases[static_cast<std::size_t>(i)].config;
            CasePlan& plan = plans[static_cast<std::size_t>(i)];
            try {
                const int count = particle_load(config.particles, config.materials, m1_kg).count;
                if (count > 0 && config.container) {
                    plan.bed = settled_bed_hash(config, count, choose_time_step(config).dt_s);
                }
            } catch (const std::exception&) {
                // The case's own run reports what it refuses.
            }
        }
    }
    for (const int i : runs) {
        CasePlan& plan = plans[static_cast<std::size_t>(i)];
        if (!plan.bed || fs::exists(settled_bed_cache_path(*plan.bed))) {
            continue;
        }
        const auto [settler, first] = bed_settler.try_emplace(*plan.bed, i);
        if (!first) {
            plan.waits_for = settler->second;
        }
    }
    return plans;
}

}  // namespace

int default_job_count() {
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

SweepOutcome run_sweep(const SweepConfig& sweep, const std::vector<SweepCase>& cases,
                       const fs::path& sweep_dir, const SweepRunOptions& options) {
    const auto start = Clock::now();
    SweepOutcome outcome;
    outcome.cases = static_cast<int>(cases.size());
    const bool write_csv = !options.only_case.has_value();
    if (write_csv) {
        outcome.csv = sweep_dir / "sweep.csv";
    }

    std::vector<int> selected;
    if (options.only_case) {
        if (*options.only_case < 0 || *options.only_case >= outcome.cases) {
            throw InputError(fmt::format("--case {}: the sweep {} has cases 0 to {}",
                                         *options.only_case, sweep.file.string(),
                                         outcome.cases - 1));
        }
        selected.push_back(*options.only_case);
    } else {
        for (int i = 0; i < outcome.cases; ++i) {
            selected.push_back(i);
        }
    }
    std::vector<std::optional<SweepRow>> rows(cases.size());
    std::vector<int> runs;
    for (const int i : selected) {
        const fs::path folder = case_folder(sweep_dir, i);
        if (options.resume && case_completed(folder)) {
            rows[static_cast<std::size_t>(i)] =
                read_sweep_row(cases[static_cast<std::size_t>(i)], folder);
            ++outcome.skipped;
        } else {
            runs.push_back(i);
        }
    }
    std::vector<CasePlan> plans = prepare(cases, runs, options);

    std::mutex mutex;
    std::condition_variable changed;
    std::vector<int> pending = runs;
    std::vector<bool> finished(cases.size(), false);
    SweepProgress progress;
    progress.total = static_cast<int>(runs.size());
    progress.skipped = outcome.skipped;
    std::string csv_error;
    const auto pool_start = Clock::now();
    const auto stopping = [&] {
        return options.stop_requested != nullptr && options.stop_requested->load();
    };
    const auto report = [&] {  // with the mutex held
        progress.elapsed_s = seconds_since(pool_start);
        if (progress.done > 0) {
            progress.remaining_s = progress.elapsed_s / progress.done *
                                   static_cast<Real>(progress.total - progress.done);
        }
        if (options.progress) {
            options.progress(progress);
        }
    };
    const auto write_rows = [&] {  // with the mutex held
        if (!write_csv) {
            return;
        }
        std::vector<SweepRow> present;
        for (const std::optional<SweepRow>& row : rows) {
            if (row) {
                present.push_back(*row);
            }
        }
        try {
            write_file_atomically(outcome.csv, sweep_csv_text(sweep, std::move(present)));
        } catch (const RunError& error) {
            csv_error = error.what();
        }
    };

    const auto run_one = [&](int i) {
        const SweepCase& c = cases[static_cast<std::size_t>(i)];
        const fs::path folder = case_folder(sweep_dir, i);
        const CasePlan& plan = plans[static_cast<std::size_t>(i)];
        try {
            clear_case_results(folder);
            if (!plan.error.empty()) {
                write_case_failure(folder, plan.error);
            } else {
                try {
                    RunOptions run_options;
                    run_options.stop_requested = options.stop_requested;
                    (void)run_case(c.config, folder, run_options);
                } catch (const std::exception& error) {
                    write_case_failure(folder, error.what());
                }
            }
            if (std::optional<SweepRow> row = read_sweep_row(c, folder)) {
                return *row;
            }
            return failed_sweep_row(c, "no summary.json written in " + folder.string());
        } catch (const std::exception& error) {
            return failed_sweep_row(c, error.what());
        }
    };

    const auto worker = [&] {
        std::unique_lock<std::mutex> lock(mutex);
        while (!stopping()) {
            const auto next = std::find_if(pending.begin(), pending.end(), [&](int i) {
                const int settler = plans[static_cast<std::size_t>(i)].waits_for;
                return settler == no_case || finished[static_cast<std::size_t>(settler)];
            });
            if (next == pending.end()) {
                if (pending.empty() || progress.running == 0) {
                    break;
                }
                // Every case left waits for a bed being settled; look again when a case ends
                // (or a stop is asked for).
                changed.wait_for(lock, std::chrono::milliseconds(200));
                continue;
            }
            const int i = *next;
            pending.erase(next);
            ++progress.running;
            report();
            lock.unlock();
            SweepRow row = run_one(i);
            lock.lock();
            --progress.running;
            ++progress.done;
            finished[static_cast<std::size_t>(i)] = true;
            if (row.status == "completed") {
                ++outcome.completed;
            } else {
                ++progress.failed;
            }
            // A case that ended before leaving its bed: the next case waiting for that bed
            // settles it, the others wait for that one.
            if (const CasePlan& plan = plans[static_cast<std::size_t>(i)];
                plan.bed && !fs::exists(settled_bed_cache_path(*plan.bed))) {
                int successor = no_case;
                for (const int p : pending) {
                    if (plans[static_cast<std::size_t>(p)].waits_for == i) {
                        plans[static_cast<std::size_t>(p)].waits_for = successor;
                        successor = successor == no_case ? p : successor;
                    }
                }
            }
            rows[static_cast<std::size_t>(i)] = std::move(row);
            write_rows();
            report();
            changed.notify_all();
        }
        changed.notify_all();
    };

    const int jobs = std::min(options.jobs > 0 ? options.jobs : default_job_count(),
                              std::max(1, static_cast<int>(runs.size())));
    std::vector<std::thread> threads;
    for (int k = 0; k < jobs; ++k) {
        threads.emplace_back(worker);
    }
    for (std::thread& thread : threads) {
        thread.join();
    }
    write_rows();
    if (!csv_error.empty()) {
        throw RunError("sweep.csv: " + csv_error);
    }
    outcome.run = progress.done;
    outcome.failed = progress.failed;
    outcome.not_started = static_cast<int>(pending.size());
    outcome.wall_time_s = seconds_since(start);
    return outcome;
}

}  // namespace pdamp
