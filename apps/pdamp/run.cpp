#include "commands.hpp"

namespace pdamp::app {

void add_run_command(CLI::App& app, int& exit_code) {
    CLI::App* command = app.add_subcommand("run", "the online stage (issue 5)");
    command->allow_extras();
    command->callback(
        [&exit_code] { exit_code = not_built_yet("run", "the online stage (issue 5)"); });
}

}  // namespace pdamp::app
