#include "pdamp/core/error.hpp"

#include <string_view>

namespace pdamp {

std::string SourceLocation::to_string() const {
    std::string text = file.empty() ? std::string("<input>") : file;
    if (line > 0) {
        text += ':' + std::to_string(line);
        if (column > 0) {
            text += ':' + std::to_string(column);
        }
    }
    return text;
}

InputError::InputError(const SourceLocation& where, const std::string& key, const std::string& what)
    : Error(where.to_string() + ": key '" + key + "': " + what) {}

namespace detail {

void verify_failed(const char* condition, const char* file, int line, const std::string& message) {
    // The path from the repository's src/ or include/ on, not the build machine's.
    std::string_view path(file);
    for (const std::string_view root : {"/src/", "/include/", "/tests/"}) {
        if (const auto at = path.rfind(root); at != std::string_view::npos) {
            path.remove_prefix(at + 1);
            break;
        }
    }
    throw InternalError("internal error at " + std::string(path) + ":" + std::to_string(line) +
                        ": " + condition + " failed: " + message +
                        " (a bug in pdamp, not in the input: please report it with the case)");
}

}  // namespace detail

}  // namespace pdamp
