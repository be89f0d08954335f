#include "commands.hpp"

namespace pdamp::app {

void add_check_command(CLI::App& app, int& exit_code) {
    CLI::App* command = app.add_subcommand("check", "the config check (issue 2)");
    command->allow_extras();
    command->callback(
        [&exit_code] { exit_code = not_built_yet("check", "the config check (issue 2)"); });
}

}  // namespace pdamp::app
