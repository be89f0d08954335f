#include "commands.hpp"

namespace pdamp::app {

void add_compare_command(CLI::App& app, int& exit_code) {
    CLI::App* command = app.add_subcommand("compare", "run comparison (issue 6)");
    command->allow_extras();
    command->callback(
        [&exit_code] { exit_code = not_built_yet("compare", "run comparison (issue 6)"); });
}

}  // namespace pdamp::app
