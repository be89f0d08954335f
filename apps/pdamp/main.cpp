// pdamp: particle-damper plate impact simulations (see README.md).
//
// Exit codes: 0 success, 1 failure while running, 2 bad command line or bad config, 3 an
// internal error (a bug: core/error.hpp's PDAMP_VERIFY).

#include <csignal>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "commands.hpp"
#include "pdamp/core/error.hpp"

namespace pdamp::app {

std::filesystem::path CommonOptions::results_dir(const std::filesystem::path& config,
                                                 std::string_view suffix) const {
    if (!out_dir.empty()) {
        return out_dir;
    }
    return std::filesystem::path("results") / (config.stem().string() + std::string(suffix));
}

void add_common_options(CLI::App& command, CommonOptions& options, unsigned which) {
    if (which & set_option) {
        command
            .add_option("--set", options.overrides,
                        "Override a config value: KEY=VALUE with a dotted TOML key (repeatable)")
            ->take_all()
            ->allow_extra_args(false);
    }
    if (which & out_option) {
        command.add_option("--out", options.out_dir,
                           "Results folder (default: results/<config stem>)");
    }
    if (which & quiet_option) {
        command.add_flag("--quiet", options.quiet, "No progress output");
    }
    if (which & force_option) {
        command.add_flag("--force", options.force,
                         "Run even beyond the step budget or the machine's memory");
    }
}

namespace {

Provenance this_invocation;
std::atomic<bool> stop_requested{false};

extern "C" void request_stop(int) {
    stop_requested.store(true);
}

}  // namespace

const Provenance& invocation() {
    return this_invocation;
}

void record_invocation(int argc, char** argv) {
    this_invocation = command_provenance(argc, argv);
}

const std::atomic<bool>* stop_on_interrupt() {
    stop_requested.store(false);
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
    return &stop_requested;
}

std::function<void(const RunProgress&)> run_progress_printer() {
    const bool terminal = ::isatty(::fileno(stderr)) != 0;
    auto last_decile = std::make_shared<std::map<std::string, int>>();
    return [terminal, last_decile](const RunProgress& progress) {
        if (terminal) {
            const int filled = static_cast<int>(progress.fraction * 40.0);
            fmt::print(stderr, "\r{:<8} [{:<40}] {:5.1f} %", progress.phase,
                       std::string(static_cast<std::size_t>(filled), '#'),
                       100.0 * progress.fraction);
            if (progress.fraction >= 1.0) {
                fmt::print(stderr, "\n");
            }
            return;
        }
        const int decile = static_cast<int>(progress.fraction * 10.0);
        auto [entry, inserted] = last_decile->try_emplace(progress.phase, -1);
        if (decile > entry->second) {
            entry->second = decile;
            fmt::print(stderr, "{}: {} %\n", progress.phase, 10 * decile);
        }
    };
}

int not_built_yet(const std::string& command, const std::string& what) {
    fmt::print(stderr, "pdamp {}: {} is not built yet; nothing was run\n", command, what);
    return 1;
}

}  // namespace pdamp::app

int main(int argc, char** argv) {
    CLI::App app{"pdamp: a clamped plate with a particle damper, struck by a falling ball"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "pdamp " + std::string(pdamp::pdamp_version()));
    pdamp::app::record_invocation(argc, argv);

    int exit_code = 0;
    pdamp::app::add_check_command(app, exit_code);
    pdamp::app::add_modes_command(app, exit_code);
    pdamp::app::add_run_command(app, exit_code);
    pdamp::app::add_shake_command(app, exit_code);
    pdamp::app::add_compare_command(app, exit_code);
    pdamp::app::add_sweep_command(app, exit_code);
    pdamp::app::add_contact_command(app, exit_code);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        const int code = app.exit(error);
        return code == 0 ? 0 : 2;
    } catch (const pdamp::InputError& error) {
        fmt::print(stderr, "error: {}\n", error.what());
        return 2;
    } catch (const pdamp::InternalError& error) {
        fmt::print(stderr, "{}\n", error.what());
        return 3;
    } catch (const std::exception& error) {
        fmt::print(stderr, "failed: {}\n", error.what());
        return 1;
    }
    return exit_code;
}
