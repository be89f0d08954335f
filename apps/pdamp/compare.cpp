// pdamp compare DIR_A DIR_B: run A's centre displacement against the reference run B;
// writes compare.json (in DIR_A unless --out) and prints a table.

#include <memory>

#include <fmt/core.h>

#include "commands.hpp"
#include "pdamp/analysis/run_comparison.hpp"
#include "pdamp/core/atomic_file.hpp"

namespace pdamp::app {

void add_compare_command(CLI::App& app, int& exit_code) {
    struct Options {
        std::string run_a, run_b;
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
    add_common_options(*command, options->common);
    command->callback([options, &exit_code] {
        const RunComparison c = compare_runs(options->run_a, options->run_b, options->window_s);
        const std::filesystem::path out = options->common.out_dir.empty()
                                              ? std::filesystem::path(options->run_a)
                                              : std::filesystem::path(options->common.out_dir);
        write_file_atomically(out / "compare.json",
                              comparison_json(c, options->run_a, options->run_b).dump(2) + "\n");
        if (!options->common.quiet) {
            fmt::print("{} against {}, {:.3f} to {:.3f} s\n", options->run_a, options->run_b,
                       c.window_begin_s, c.window_end_s);
            fmt::print("  NRMSE of w             {:8.3f} %\n", 100.0 * c.nrmse);
            fmt::print("  NRMSE of the envelope  {:8.3f} %\n", 100.0 * c.envelope_nrmse);
            fmt::print("  peak displacement      {:+8.3f} %\n", 100.0 * c.peak_rel_diff);
            fmt::print("  damping ratio          {:+8.3f} %\n", 100.0 * c.zeta_rel_diff);
            fmt::print("  dominant frequency     {:+8.3f} %\n", 100.0 * c.frequency_rel_diff);
            fmt::print("  wall time B / A        {:8.2f}\n", c.wall_time_ratio);
            fmt::print("wrote {}\n", (out / "compare.json").string());
        }
        exit_code = 0;
    });
}

}  // namespace pdamp::app
