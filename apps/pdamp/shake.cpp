// pdamp shake CONFIG [--jobs N]: the case's damper alone on a virtual shaker. Settles the bed
// of every seed as `run` does, drives the container at every frequency x Gamma of [shake]
// and writes shake.csv, shake_summary.csv, shake_waveform.csv and shake.json.

#include <memory>
#include <string>

#include <fmt/core.h>

#include "commands.hpp"
#include "pdamp/analysis/shake_outputs.hpp"
#include "pdamp/config/load.hpp"
#include "pdamp/core/staged_folder.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/sim/shake_run.hpp"
#include "pdamp/study/sweep_runner.hpp"

namespace pdamp::app {
namespace {

void print_summary(const ShakeRunResult& result, const ShakeFiles& files) {
    fmt::print(
        "shake along {}: {} particles ({:.4g} kg), {} frequencies x {} accelerations x "
        "{} seeds on {} threads, {:.1f} s\n",
        to_string(result.direction), result.particle_count, bed_mass_kg(result),
        result.frequencies_hz.size(), result.accelerations.size(), result.beds.size(), result.jobs,
        result.wall_time_s);
    fmt::print("{:>10} {:>7} {:>5} {:>9} {:>9} {:>8} {:>8} {:>9}\n", "f (Hz)", "Gamma", "seed",
               "M'/M_p", "M''/M_p", "eta", "flight", "dE/E");
    for (const ShakeRow& row : result.rows) {
        if (!row.measurement) {
            fmt::print("{:>10.4g} {:>7.3g} {:>5} {}: {}\n", row.frequency_hz, row.gamma, row.seed,
                       to_string(row.status), row.error);
            continue;
        }
        const ShakeMeasurement& m = *row.measurement;
        fmt::print("{:>10.4g} {:>7.3g} {:>5} {:>9.4f} {:>9.4f} {:>8.4f} {:>8.3f} {:>9.2e}\n",
                   row.frequency_hz, row.gamma, row.seed,
                   m.apparent_mass_kg.real() / m.particle_mass_kg,
                   m.apparent_mass_kg.imag() / m.particle_mass_kg, m.loss_factor(),
                   m.flight_fraction, m.drive_ledger_relative_difference());
    }
    fmt::print("wrote {}\n", files.json.parent_path().string());
}

}  // namespace

void add_shake_command(CLI::App& app, int& exit_code) {
    struct Options {
        std::string config;
        int jobs = 0;
        CommonOptions common;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "shake",
        "The damper alone on a virtual shaker: apparent mass, loss factor and flight fraction "
        "against frequency and Gamma; writes shake.csv and shake_summary.csv");
    command->add_option("CONFIG", options->config, "Case file (TOML) with its [shake] table")
        ->required();
    command
        ->add_option(
            "--jobs", options->jobs,
            "Worker threads (default: the core count, " + std::to_string(default_job_count()) + ")")
        ->check(CLI::PositiveNumber);
    add_common_options(*command, options->common, set_option | out_option | quiet_option);
    command->callback([options, &exit_code] {
        const CaseConfig config = load_case(options->config, options->common.overrides);
        ShakeRunOptions run;
        run.jobs = options->jobs > 0 ? options->jobs : default_job_count();
        if (!options->common.quiet) {
            run.progress = run_progress_printer();
        }
        run.stop_requested = stop_on_interrupt();
        const std::filesystem::path folder = options->common.results_dir(options->config, "-shake");
        check_results_folder(folder, "--out");
        check_cache_dir();
        const ShakeRunResult result = run_shake(config, run);
        const ShakeFiles files = write_shake_outputs(folder, config, result);
        if (!options->common.quiet) {
            print_summary(result, files);
        }
        if (result.status != RunStatus::completed) {
            fmt::print(stderr, "shake {}: {}; the results so far are in {}\n",
                       to_string(result.status), result.error, folder.string());
            exit_code = 1;
            return;
        }
        exit_code = 0;
    });
}

}  // namespace pdamp::app
