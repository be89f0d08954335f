// pdamp sweep SWEEP_CONFIG: the parametric study of a sweep file (study/sweep_config.hpp).
// Runs its cases on a pool of worker threads, one folder each (case-NNNN, what `pdamp run`
// writes), and gathers them in sweep.csv (one row per run) and sweep_summary.csv (one row per
// parameter point, over its seeds) as they finish. --case I runs one case (a job array's task),
// --collect rebuilds both tables from the folders, --list prints the cases.

#include <algorithm>
#include <cstdio>
#include <memory>
#include <tuple>
#include <unistd.h>

#include <fmt/core.h>
#include <fmt/format.h>

#include "commands.hpp"
#include "option_checks.hpp"
#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/sim/case_checks.hpp"
#include "pdamp/study/mpi_session.hpp"
#include "pdamp/study/point_comparison.hpp"
#include "pdamp/study/sweep_config.hpp"
#include "pdamp/study/sweep_mpi.hpp"
#include "pdamp/study/sweep_results.hpp"
#include "pdamp/study/sweep_runner.hpp"
#include "pdamp/study/sweep_table.hpp"

namespace pdamp::app {
namespace {

std::string duration_text(Real seconds) {
    const auto s = static_cast<long>(seconds + 0.5);
    return s >= 60 ? fmt::format("{}m{:02d}s", s / 60, s % 60) : fmt::format("{}s", s);
}

void print_cases(const SweepConfig& sweep, const std::vector<SweepCase>& cases,
                 const std::filesystem::path& out) {
    std::vector<std::string> header = {"case"};
    for (const std::string& column : sweep_columns(sweep)) {
        header.push_back(column);
    }
    header.emplace_back("folder");
    std::vector<std::vector<std::string>> table;
    for (const SweepCase& c : cases) {
        std::vector<std::string> row = {std::to_string(c.index)};
        row.insert(row.end(), c.values.begin(), c.values.end());
        row.push_back(case_folder(out, c.index).string());
        table.push_back(std::move(row));
    }
    std::vector<std::size_t> width(header.size());
    for (std::size_t k = 0; k < header.size(); ++k) {
        width[k] = header[k].size();
        for (const auto& row : table) {
            width[k] = std::max(width[k], row[k].size());
        }
    }
    const auto print_row = [&](const std::vector<std::string>& row) {
        std::string line;
        for (std::size_t k = 0; k < row.size(); ++k) {
            line += fmt::format("{:<{}}", row[k], k + 1 < row.size() ? width[k] + 2 : 0);
        }
        fmt::print("{}\n", line);
    };
    if (!sweep.description.empty()) {
        fmt::print("{}\n", sweep.description);
    }
    fmt::print("{} cases ({}), {} points\n", cases.size(), to_string(sweep.combine),
               sweep_point_count(sweep));
    if (sweep.design) {
        fmt::print("design: {} points over {} ranges (design_seed {}){}\n",
                   sweep.design->point_count(), sweep.design->ranges.size(), sweep.design->seed,
                   sweep.axes.empty() ? "" : ", crossed with [vary]");
    }
    if (sweep.precision) {
        fmt::print(
            "precision-driven: each point runs {} to {} of these seeds, in order, until the "
            "95 % CI of its mean zeta_eq is within {} % of the mean\n",
            sweep.precision->min_seeds, sweep.precision->max_seeds,
            100.0 * sweep.precision->relative_half_width);
    }
    print_row(header);
    for (const auto& row : table) {
        print_row(row);
    }
}

/// One line per point of the plan: its ensemble and the mean damping ratio's interval.
void print_points(const SweepConfig& sweep, const SweepPlan& plan) {
    for (const PointPlan& p : plan.points) {
        const SampleSummary& z = p.zeta;
        std::string line = fmt::format("  point {}: {} seeds, {} completed", p.point,
                                       p.seeds_planned, p.completed);
        if (z.n >= 2) {
            line += fmt::format(", zeta_eq {:.4f} [{:.4f}, {:.4f}] (+-{:.1f} %)", z.mean, z.ci_low,
                                z.ci_high, 100.0 * z.relative_half_width());
        }
        if (sweep.precision && p.finished) {
            line += p.target_met.value_or(false) ? ", target met" : ", target not met";
        }
        fmt::print("{}{}\n", line, p.finished ? "" : " (incomplete)");
    }
}

/// One bar rewritten on a terminal; otherwise a line each time a case finishes.
std::function<void(const SweepProgress&)> progress_printer() {
    const bool terminal = ::isatty(::fileno(stderr)) != 0;
    auto last_done = std::make_shared<int>(-1);
    return [terminal, last_done](const SweepProgress& p) {
        const std::string left =
            p.remaining_s ? ", about " + duration_text(*p.remaining_s) + " left" : std::string();
        const std::string counts = fmt::format("{}/{} done, {} running, {} failed{}", p.done,
                                               p.total, p.running, p.failed, left);
        if (terminal) {
            const int filled = p.total > 0 ? 30 * p.done / p.total : 30;
            fmt::print(stderr, "\rsweep [{:<30}] {:<60}",
                       std::string(static_cast<std::size_t>(filled), '#'), counts);
            if (p.done == p.total) {
                fmt::print(stderr, "\n");
            }
        } else if (p.done != *last_done) {
            *last_done = p.done;
            fmt::print(stderr, "sweep: {} ({} elapsed)\n", counts, duration_text(p.elapsed_s));
        }
    };
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
    struct Options {
        std::string config;
        int jobs = 0;
        int only_case = 0;
        bool resume = false;
        bool list = false;
        bool collect = false;
        std::vector<int> compare;
        double rank_timeout_s = 60.0;
        CommonOptions common;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "sweep",
        "Runs the cases of a sweep file in parallel, one folder each, gathered in sweep.csv");
    command->add_option("SWEEP_CONFIG", options->config, "Sweep file (TOML)")->required();
    command
        ->add_option(
            "--jobs", options->jobs,
            "Worker threads (default: the core count, " + std::to_string(default_job_count()) + ")")
        ->check(whole_number_from(1));
    CLI::Option* resume = command->add_flag(
        "--resume", options->resume, "Skip the cases whose folder holds a completed summary.json");
    CLI::Option* only =
        command
            ->add_option("--case", options->only_case,
                         "Run only case I (a job array's task; sweep.csv is left to --collect)")
            ->check(whole_number_from(0));
    CLI::Option* list =
        command->add_flag("--list", options->list, "Print the cases and run nothing")
            ->excludes(resume)
            ->excludes(only);
    CLI::Option* collect =
        command
            ->add_flag("--collect", options->collect,
                       "Rebuild sweep.csv and sweep_summary.csv from the case folders and run "
                       "nothing")
            ->excludes(resume)
            ->excludes(only)
            ->excludes(list);
    command
        ->add_option("--compare", options->compare,
                     "Compare points I and J (sweep_summary.csv's point column) over their seeds: "
                     "differences of means with 95 % intervals; runs nothing")
        ->expected(2)
        ->check(whole_number_from(0))
        ->excludes(resume)
        ->excludes(only)
        ->excludes(list)
        ->excludes(collect);
    command
        ->add_option("--rank-timeout", options->rank_timeout_s,
                     "Under MPI: a rank silent this long, s, is taken for dead and its running "
                     "cases are marked interrupted (default 60)")
        ->check(positive_real("seconds"));
    add_common_options(*command, options->common,
                       set_option | out_option | quiet_option | force_option);
    command->callback([options, only, &exit_code] {
        // Under mpirun or srun: one rank coordinates, every rank runs cases (study/sweep_mpi.hpp).
        MpiSession mpi;
        const bool distributed = mpi.ranks() > 1;
        if (distributed && only->count() > 0) {
            throw InputError(
                "pdamp sweep --case runs one case in one process (a job array's "
                "task); under mpirun every rank would run it: drop --case, or run "
                "it without mpirun");
        }
        const SweepConfig sweep = load_sweep(options->config);
        const std::vector<SweepCase> cases = expand_sweep(sweep, options->common.overrides);
        const std::filesystem::path out = options->common.results_dir(options->config);
        exit_code = 0;
        if (distributed && mpi.rank() != 0 &&
            (options->list || options->collect || !options->compare.empty())) {
            return;  // rank 0 prints, collects or compares
        }
        if (options->list) {
            print_cases(sweep, cases, out);
            return;
        }
        if (!options->compare.empty()) {
            const std::vector<std::optional<SweepRow>> rows =
                read_current_results(sweep, cases, out, "--compare");
            const PointComparison c = compare_points(sweep, cases, rows, plan_sweep(sweep, rows),
                                                     options->compare[0], options->compare[1]);
            const std::filesystem::path file =
                out / fmt::format("compare-points-{}-{}.json", c.point_a, c.point_b);
            write_file_atomically(file, point_comparison_json(sweep, c).dump(2) + "\n");
            if (!options->common.quiet) {
                const std::vector<std::string> columns = point_columns(sweep);
                for (const auto& [name, index, values] : {std::tuple("A", c.point_a, c.values_a),
                                                          std::tuple("B", c.point_b, c.values_b)}) {
                    std::string text;
                    for (std::size_t k = 0; k < columns.size(); ++k) {
                        text += (k > 0 ? ", " : "") + columns[k] + " = " + values[k];
                    }
                    fmt::print("{}: point {} ({})\n", name, index, text);
                }
                fmt::print("{}wrote {}\n", ensemble_differences_table(c.differences),
                           file.string());
            }
            return;
        }
        if (options->collect) {
            const SweepCollection collected = collect_sweep(sweep, cases, out);
            fmt::print("{} of the study's {} cases have results; wrote {} and {}\n",
                       collected.tables.rows, collected.plan.included.size(),
                       collected.tables.csv.string(), collected.tables.summary.string());
            print_points(sweep, collected.plan);
            return;
        }

        // Every case is checked as `pdamp run` checks one, before any of them starts.
        check_cache_dir();
        for (const SweepCase& c : cases) {
            try {
                const CaseEstimate estimate = estimate_case(c.config, c.config.plate.model);
                if (!options->common.force) {
                    check_budget(estimate, WorkBudget{}, "the case");
                }
            } catch (const InputError& error) {
                throw InputError(fmt::format("case {} ({}): {}", c.index,
                                             fmt::join(c.overrides, " "), error.what()));
            }
        }

        SweepRunOptions run;
        run.jobs = options->jobs;
        run.resume = options->resume;
        if (only->count() > 0) {
            run.only_case = options->only_case;
        }
        const bool speaks = !options->common.quiet && mpi.rank() == 0;
        if (speaks) {
            run.progress = progress_printer();
            run.note = [](const std::string& line) { fmt::print(stderr, "{}\n", line); };
        }
        run.stop_requested = stop_on_interrupt();
        const SweepOutcome outcome =
            distributed ? run_sweep_on_ranks(sweep, cases, out, run, mpi,
                                             {.rank_timeout_s = options->rank_timeout_s})
                        : run_sweep(sweep, cases, out, run);
        if (distributed && mpi.rank() != 0) {
            exit_code = outcome.failed > 0 ? 1 : 0;  // only rank 0 reports
            return;
        }
        if (speaks) {
            fmt::print(
                "{} cases: {} run ({} completed, {} failed{}), {} already completed{} in "
                "{}\n",
                outcome.cases, outcome.run, outcome.completed, outcome.failed,
                outcome.rerun_changed > 0
                    ? fmt::format("; {} because their config changed", outcome.rerun_changed)
                    : std::string(),
                outcome.skipped,
                outcome.not_started > 0
                    ? fmt::format(", {} not started (stopped)", outcome.not_started)
                    : std::string(),
                duration_text(outcome.wall_time_s));
            if (outcome.csv.empty()) {
                fmt::print("wrote {}\n", case_folder(out, *run.only_case).string());
            } else {
                fmt::print("wrote {} and {}\n", outcome.csv.string(), outcome.summary.string());
                print_points(sweep, outcome.plan);
                if (sweep.precision) {
                    fmt::print(
                        "{} of {} points met the target (95 % CI of zeta_eq within {} % "
                        "of its mean)\n",
                        outcome.points_met, outcome.points,
                        100.0 * sweep.precision->relative_half_width);
                }
            }
        }
        exit_code = outcome.failed > 0 || outcome.not_started > 0 ? 1 : 0;
    });
}

}  // namespace pdamp::app
