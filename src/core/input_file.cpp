#include "pdamp/core/input_file.hpp"

#include <fstream>
#include <sstream>

#include "pdamp/core/error.hpp"

namespace pdamp {

namespace fs = std::filesystem;

void check_input_file(const fs::path& path, std::string_view what, std::uintmax_t max_bytes) {
    const std::string head = "cannot open " + std::string(what) + " '" + path.string() + "': ";
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (status.type() == fs::file_type::not_found) {
        throw InputError(head + "no such file");
    }
    if (error) {
        throw InputError(head + error.message());
    }
    if (status.type() == fs::file_type::directory) {
        throw InputError(head + "it is a folder, not a file");
    }
    if (status.type() != fs::file_type::regular) {
        throw InputError(head + "not a regular file (a device, a pipe or a socket)");
    }
    const std::uintmax_t size = fs::file_size(path, error);
    if (error) {
        throw InputError(head + error.message());
    }
    if (size > max_bytes) {
        throw InputError(head + std::to_string(size) + " bytes, over the " +
                         std::to_string(max_bytes) + " bytes a " + std::string(what) + " may have");
    }
}

std::string read_input_file(const fs::path& path, std::string_view what, std::uintmax_t max_bytes) {
    check_input_file(path, what, max_bytes);
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw InputError("cannot open " + std::string(what) + " '" + path.string() +
                         "': permission denied or unreadable");
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

}  // namespace pdamp
