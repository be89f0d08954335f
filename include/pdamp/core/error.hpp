#pragma once
// Error types and checks. Two kinds of failure reach the user: InputError for a bad command
// line, config or input file (exit code 2), raised where the input is read and checked, and
// RunError for a run that fails midway (exit code 1). A third is a bug: an invariant that no
// checked input can break, tested by PDAMP_VERIFY in every build (MFEM's MFEM_VERIFY) and, where
// the test is too costly outside a debug build, by PDAMP_ASSERT (MFEM_ASSERT). A failed
// PDAMP_VERIFY throws InternalError, which says where and asks for a report; a library function
// that receives an impossible argument is such a bug, since every user-facing value has been
// refused already with its file, line and key.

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

/// A broken invariant: a bug in pdamp, not bad input (PDAMP_VERIFY).
class InternalError : public Error {
  public:
    using Error::Error;
};

namespace detail {

/// Throws InternalError: "internal error at FILE:LINE: CONDITION failed: MESSAGE".
[[noreturn]] void verify_failed(const char* condition, const char* file, int line,
                                const std::string& message);

}  // namespace detail

}  // namespace pdamp

/// Checks an invariant in every build; `message` (anything a std::string is made from) is
/// evaluated only when the check fails.
#define PDAMP_VERIFY(condition, message)                                               \
    do {                                                                               \
        if (!(condition)) [[unlikely]] {                                               \
            ::pdamp::detail::verify_failed(#condition, __FILE__, __LINE__, (message)); \
        }                                                                              \
    } while (false)

#ifdef NDEBUG
#define PDAMP_ASSERT(condition) static_cast<void>(0)
#else
#define PDAMP_ASSERT(condition) assert(condition)
#endif
