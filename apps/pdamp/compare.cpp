// pdamp compare DIR_A DIR_B: run A's centre displacement against the reference run B;
// writes compare.json (in DIR_A unless --out) and prints a table. With --ensemble-a/-b (more
// realisations of A and B, other particle seeds), also the ensemble means: compare.json's
// "ensemble" object and ensemble_envelopes.csv.

#include <memory>
#include <vector>

#include <fmt/core.h>

#include "commands.hpp"
#include "pdamp/analysis/run_comparison.hpp"
#include "pdamp/core/atomic_file.hpp"

namespace pdamp::app {

void add_compare_command(CLI::App& app, int& exit_code) {
    struct Options {
        std::string run_a, run_b;
        std::vector<std::string> more_a, more_b;
        bool paired = false;
        double window_s = 0.2;
        CommonOptions common;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "compare",
        "Compare two runs' centre displacement (A against the reference B); writes "
        "compare.json");
    command->add_option("DIR_A", options->run_a, "Results folder of the run judged")->required();
    command->add_option("DIR_B", options->run_b, "Results folder of the reference run")->required();
    command->add_option("--window", options->window_s, "End of the comparison window, s")
        ->check(CLI::PositiveNumber);
    command->add_option("--ensemble-a", options->more_a,
                        "Further realisations of A (other seeds): compare the ensemble means");
    command->add_option("--ensemble-b", options->more_b, "Further realisations of B");
    command->add_flag("--paired", options->paired,
                      "The ensembles' members pair up in order (each pair shares a seed)");
    add_common_options(*command, options->common);
    command->callback([options, &exit_code] {
        const RunComparison c = compare_runs(options->run_a, options->run_b, options->window_s);
        const std::filesystem::path out = options->common.out_dir.empty()
                                              ? std::filesystem::path(options->run_a)
                                              : std::filesystem::path(options->common.out_dir);
        nlohmann::json json = comparison_json(c, options->run_a, options->run_b);
        const bool ensemble = !options->more_a.empty() || !options->more_b.empty();
        EnsembleComparison e;
        if (ensemble) {
            std::vector<std::filesystem::path> runs_a{options->run_a}, runs_b{options->run_b};
            runs_a.insert(runs_a.end(), options->more_a.begin(), options->more_a.end());
            runs_b.insert(runs_b.end(), options->more_b.begin(), options->more_b.end());
            e = compare_ensembles(runs_a, runs_b, options->window_s, options->paired);
            json["ensemble"] = ensemble_json(e, runs_a, runs_b);
            write_file_atomically(out / "ensemble_envelopes.csv",
                                  ensemble_envelopes_csv(e.envelopes));
        }
        write_file_atomically(out / "compare.json", json.dump(2) + "\n");
        if (!options->common.quiet) {
            fmt::print("{} against {}, {:.3f} to {:.3f} s\n", options->run_a, options->run_b,
                       c.window_begin_s, c.window_end_s);
            fmt::print("  NRMSE of w             {:8.3f} %\n", 100.0 * c.nrmse);
            fmt::print("  NRMSE of the envelope  {:8.3f} %\n", 100.0 * c.envelope_nrmse);
            fmt::print("  peak displacement      {:+8.3f} %\n", 100.0 * c.peak_rel_diff);
            fmt::print("  damping ratio          {:+8.3f} %\n", 100.0 * c.zeta_rel_diff);
            fmt::print("  dominant frequency     {:+8.3f} %\n", 100.0 * c.frequency_rel_diff);
            fmt::print("  wall time B / A        {:8.2f}\n", c.wall_time_ratio);
            if (ensemble) {
                fmt::print("means of {} against {} realisations{}, {:.3f} to {:.3f} s\n", e.size_a,
                           e.size_b, e.paired ? " (paired by seed)" : "", e.window_begin_s,
                           e.window_end_s);
                fmt::print(
                    "  NRMSE of the envelope  {:8.3f} %  (chance alone {:.3f} %; seed "
                    "scatter A {:.3f} %, B {:.3f} %)\n",
                    100.0 * e.envelope_nrmse, 100.0 * e.envelope_noise,
                    100.0 * e.envelope_scatter_a, 100.0 * e.envelope_scatter_b);
                fmt::print("  peak displacement      {:+8.3f} %  (chance alone {:.3f} %)\n",
                           100.0 * e.peak_rel_diff, 100.0 * e.peak_noise);
                fmt::print("  damping ratio          {:+8.3f} %  (chance alone {:.3f} %)\n",
                           100.0 * e.zeta_rel_diff, 100.0 * e.zeta_noise);
            }
            fmt::print("wrote {}\n", (out / "compare.json").string());
        }
        exit_code = 0;
    });
}

}  // namespace pdamp::app
