#include "pdamp/core/version.hpp"

#include <chrono>
#include <ctime>

namespace pdamp {

std::string shell_quoted(std::string_view argument) {
    const bool plain =
        !argument.empty() && argument.find_first_not_of(
                                 "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                 "0123456789_-+=/.,:@%") == std::string_view::npos;
    if (plain) {
        return std::string(argument);
    }
    std::string quoted = "'";
    for (const char c : argument) {
        quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return quoted + "'";
}

Provenance command_provenance(int argc, const char* const* argv) {
    Provenance provenance;
    provenance.pdamp_version = std::string(pdamp_version());
    for (int i = 0; i < argc; ++i) {
        provenance.command_line += (i > 0 ? " " : "") + shell_quoted(argv[i]);
    }
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &utc);
    provenance.started_at = text;
    return provenance;
}

}  // namespace pdamp
