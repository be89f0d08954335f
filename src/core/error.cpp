#include "pdamp/core/error.hpp"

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

}  // namespace pdamp
