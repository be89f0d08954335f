#include "commands.hpp"

namespace pdamp::app {

void add_sweep_command(CLI::App& app, int& exit_code) {
    CLI::App* command = app.add_subcommand("sweep", "the parametric sweep (issue 7)");
    command->allow_extras();
    command->callback(
        [&exit_code] { exit_code = not_built_yet("sweep", "the parametric sweep (issue 7)"); });
}

}  // namespace pdamp::app
