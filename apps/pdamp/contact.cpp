#include "commands.hpp"

namespace pdamp::app {

void add_contact_command(CLI::App& app, int& exit_code) {
    CLI::App* command = app.add_subcommand("contact", "the DEM contact calibration (issue 4)");
    command->allow_extras();
    command->callback([&exit_code] { exit_code = not_built_yet("contact", "the DEM contact calibration (issue 4)"); });
}

}  // namespace pdamp::app
