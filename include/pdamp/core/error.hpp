#pragma once
// Error types and checks. Two kinds of failure reach the user (deal.II's Assert / AssertThrow
// split): InputError for a bad command line or config (exit code 2) and RunError for a run that
// fails midway (exit code 1). PDAMP_ASSERT guards programming errors in debug builds only.

#include <cassert>
#include <stdexcept>
#include <string>

namespace pdamp {

/// Where a value came from: a file and a 1-based line and column (0 when unknown), or a label
/// such as "--set" for a command-line override.
struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;

    /// "file:line:column", "file:line" or "file", as much as is known.
    [[nodiscard]] std::string to_string() const;
};

class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Bad input the user can fix: a config value, a file, a command-line option.
class InputError : public Error {
  public:
    using Error::Error;

    /// "<where>: key '<key>': <what>", the form every config error takes.
    InputError(const SourceLocation& where, const std::string& key, const std::string& what);
};

/// A failure while running: a solver that does not converge, a blow-up, an I/O error.
class RunError : public Error {
  public:
    using Error::Error;
};

}  // namespace pdamp

#ifdef NDEBUG
#define PDAMP_ASSERT(condition) static_cast<void>(0)
#else
#define PDAMP_ASSERT(condition) assert(condition)
#endif
