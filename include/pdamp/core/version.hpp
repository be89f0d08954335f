#pragma once
// What made a result: the build's version and the command that ran (every results folder
// records them, docs/interface.md).

#include <string>
#include <string_view>

namespace pdamp {

/// `git describe` of the checkout the program was built from, at build time
/// (cmake/WriteVersion.cmake): "0.1.0-g1a2b3c4", "-dirty" for uncommitted changes.
[[nodiscard]] std::string_view pdamp_version();

/// How a result was made, besides its case (config_hash).
struct Provenance {
    std::string pdamp_version;
    std::string command_line;  ///< the arguments, each shell-quoted where it needs to be
    std::string started_at;    ///< ISO 8601, UTC, to the second: "2025-01-31T14:05:09Z"
};

/// The provenance of a command started now with these arguments.
[[nodiscard]] Provenance command_provenance(int argc, const char* const* argv);

/// `argument` as a POSIX shell reads it back: unchanged when it needs no quoting, else in
/// single quotes.
[[nodiscard]] std::string shell_quoted(std::string_view argument);

}  // namespace pdamp
