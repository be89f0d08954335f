#include "commands.hpp"

namespace pdamp::app {

void add_modes_command(CLI::App& app, int& exit_code) {
    CLI::App* command = app.add_subcommand("modes", "the offline modal stage (issue 3)");
    command->allow_extras();
    command->callback([&exit_code] { exit_code = not_built_yet("modes", "the offline modal stage (issue 3)"); });
}

}  // namespace pdamp::app
