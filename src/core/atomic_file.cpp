#include "pdamp/core/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "pdamp/core/error.hpp"

namespace pdamp {

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
    namespace fs = std::filesystem;
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::error_code error;
    fs::create_directories(folder, error);
    if (error) {
        throw RunError("cannot create folder '" + folder.string() + "': " + error.message());
    }

    // A hidden sibling, so the rename stays on one file system.
    std::string temp_name = (folder / ("." + path.filename().string() + ".XXXXXX")).string();
    const int fd = ::mkstemp(temp_name.data());
    if (fd < 0) {
        throw RunError("cannot create a temporary file in '" + folder.string() +
                       "': " + std::strerror(errno));
    }
    const auto fail = [&](const char* what) {
        const std::string reason = std::strerror(errno);
        ::close(fd);
        ::unlink(temp_name.c_str());
        throw RunError(std::string("cannot ") + what + " '" + path.string() + "': " + reason);
    };

    const char* data = content.data();
    std::size_t left = content.size();
    while (left > 0) {
        const ssize_t written = ::write(fd, data, left);
        if (written < 0) {
            if (errno == EINTR) {
                continue;
            }
            fail("write");
        }
        data += written;
        left -= static_cast<std::size_t>(written);
    }
    // mkstemp creates the file 0600; results are ordinary files.
    if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) {
        fail("flush");
    }
    if (::close(fd) != 0) {
        ::unlink(temp_name.c_str());
        throw RunError("cannot close '" + path.string() + "': " + std::strerror(errno));
    }
    if (::rename(temp_name.c_str(), path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        ::unlink(temp_name.c_str());
        throw RunError("cannot rename a temporary file to '" + path.string() + "': " + reason);
    }
}

}  // namespace pdamp
