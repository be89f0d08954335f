#pragma once
// The subcommands of `pdamp`, one file each. A subcommand parses its own options and calls the
// library; it holds no physics.

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "pdamp/core/version.hpp"
#include "pdamp/sim/impact_run.hpp"

namespace pdamp::app {

/// Options most subcommands take (docs/interface.md, "Commands"), each where it means something.
struct CommonOptions {
    std::vector<std::string> overrides;  ///< --set KEY=VALUE, in order
    std::string out_dir;                 ///< --out DIR; empty: results/<config stem>
    bool quiet = false;                  ///< --quiet: no progress output
    bool force = false;                  ///< --force: run beyond the work or memory budget

    /// The results folder for a config file: --out, or results/<config stem><suffix>.
    [[nodiscard]] std::filesystem::path results_dir(const std::filesystem::path& config,
                                                    std::string_view suffix = "") const;
};

/// Which of the common options a subcommand takes.
enum CommonOption : unsigned { set_option = 1, out_option = 2, quiet_option = 4, force_option = 8 };

void add_common_options(CLI::App& command, CommonOptions& options, unsigned which);

/// Each adds its subcommand to `app`; when the subcommand runs, it stores its exit code in
/// `exit_code` (0 success, 1 failure while running). Bad input throws pdamp::InputError.
void add_check_command(CLI::App& app, int& exit_code);
void add_modes_command(CLI::App& app, int& exit_code);
void add_run_command(CLI::App& app, int& exit_code);
void add_shake_command(CLI::App& app, int& exit_code);
void add_compare_command(CLI::App& app, int& exit_code);
void add_sweep_command(CLI::App& app, int& exit_code);
void add_contact_command(CLI::App& app, int& exit_code);

/// This command's version, command line and start (set by main before the subcommand runs).
[[nodiscard]] const Provenance& invocation();
void record_invocation(int argc, char** argv);

/// A flag that SIGINT and SIGTERM set from now on, so a run stops after its current step and
/// keeps what it has.
[[nodiscard]] const std::atomic<bool>* stop_on_interrupt();

/// A progress bar per phase on a terminal, a line every 10 % of a phase otherwise.
[[nodiscard]] std::function<void(const RunProgress&)> run_progress_printer();

/// For a subcommand whose stage is not built yet: says so on stderr and returns exit code 1.
int not_built_yet(const std::string& command, const std::string& what);

}  // namespace pdamp::app
