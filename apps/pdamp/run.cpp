// pdamp run CONFIG [--model modal|full|rigid]: the online stage. Fills and settles the bed,
// preloads the plate, drops the ball and integrates the coupled plate and DEM; writes
// summary.json, timeseries.csv and damping_per_cycle.csv in the results folder.

#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

#include <fmt/core.h>

#include "commands.hpp"
#include "pdamp/config/load.hpp"
#include "pdamp/core/staged_folder.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/sim/case_checks.hpp"
#include "pdamp/study/case_run.hpp"

namespace pdamp::app {
namespace {

void print_summary(const RunResult& result, const RunFiles& files) {
    fmt::print(
        "model {}: {} particles (lambda = {:.2f} %), m1 = {:.4f} kg, f1 = {:.2f} Hz, {} "
        "modes\n",
        result.model, result.particle_count, 100.0 * result.mass_ratio, result.m1_kg, result.f1_hz,
        result.mode_count);
    fmt::print("dt = {:.4g} s, {} steps; rebound speed {}\n", result.dt_s, result.steps,
               result.rebound_speed_m_s ? fmt::format("{:.3f} m/s", *result.rebound_speed_m_s)
                                        : std::string("(no rebound)"));
    if (files.metrics.metrics) {
        const ResponseMetrics& m = *files.metrics.metrics;
        fmt::print(
            "peak {:.4g} mm, zeta_eq {:.4f} (log decrement {:.4f}) over {:.3f}-{:.3f} s, "
            "f {:.2f} Hz, settling {:.4g} s, rms {:.4g} mm\n",
            m.peak_displacement_m * 1e3, m.equivalent_damping_ratio, m.log_decrement,
            m.window_begin_s, m.window_end_s, m.dominant_frequency_hz, m.settling_time_s,
            m.rms_displacement_m * 1e3);
    } else {
        fmt::print("metrics unavailable: {}\n", files.metrics.unavailable);
    }
    const RunEnergy& e = result.energy;
    fmt::print(
        "energy: input {:.4g} J; dissipated contact {:.4g}, friction {:.4g}, damping "
        "{:.4g}; into the truncated band {:.4g}; balance error {:.2e}\n",
        e.input_j, e.dissipated_contact_j, e.dissipated_friction_j, e.dissipated_rayleigh_j,
        e.truncated_band_j, e.balance_relative_error);
    const auto impact = result.phase_times_s.find("impact");
    const Real impact_s = impact != result.phase_times_s.end() ? impact->second : 0.0;
    fmt::print("wall {:.2f} s (impact {:.2f} s, plate {:.1f} %), {:.3g} particle-steps/s\n",
               result.wall_time_s, impact_s,
               impact_s > 0 ? 100.0 * result.plate_time_s / impact_s : 0.0,
               result.particle_steps_per_s);
    fmt::print("wrote {}\n", files.summary.parent_path().string());
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
    struct Options {
        std::string config;
        std::string model;
        CommonOptions common;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command =
        app.add_subcommand("run",
                           "Online stage: the ball's impact on the plate with its damper; writes "
                           "summary.json and timeseries.csv");
    command->add_option("CONFIG", options->config, "Case file (TOML)")->required();
    command->add_option("--model", options->model, "Plate model (default: plate.model)")
        ->check(CLI::IsMember({"modal", "full", "rigid", "surrogate"}));
    add_common_options(*command, options->common,
                       set_option | out_option | quiet_option | force_option);
    command->callback([options, &exit_code] {
        // --model is plate.model, so that the resolved config (summary.json, config_hash)
        // says which model ran, as a sweep varying plate.model does.
        std::vector<std::string> overrides = options->common.overrides;
        if (!options->model.empty()) {
            overrides.push_back("plate.model=" + options->model);
        }
        const CaseConfig config = load_case(options->config, overrides);
        const std::filesystem::path folder = options->common.results_dir(options->config);
        check_results_folder(folder, "--out");
        check_cache_dir();
        RunOptions run_options;
        // Everything that can be refused is refused now, before the basis (sim/case_checks.hpp).
        const CaseEstimate estimate = estimate_case(config, config.plate.model);
        if (!options->common.force) {
            check_budget(estimate, WorkBudget{}, "pdamp run");
        }
        std::function<void(const std::string&)> note;
        if (!options->common.quiet) {
            run_options.progress = run_progress_printer();
            note = [](const std::string& line) { fmt::print(stderr, "{}\n", line); };
        }
        run_options.stop_requested = stop_on_interrupt();

        const CaseRun run = run_case(config, folder, run_options, note, invocation());
        const RunResult& result = run.result;
        const RunFiles& files = run.files;
        if (!options->common.quiet) {
            print_summary(result, files);
        }
        for (const std::string& warning : result.warnings) {
            fmt::print(stderr, "warning: {}\n", warning);
        }
        if (result.status != RunStatus::completed) {
            fmt::print(stderr, "run {}: {}; the results so far are in {}\n",
                       to_string(result.status), result.error,
                       files.summary.parent_path().string());
            exit_code = 1;
            return;
        }
        exit_code = 0;
    });
}

}  // namespace pdamp::app
