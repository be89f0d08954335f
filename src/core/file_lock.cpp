#include "pdamp/core/file_lock.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

#include "pdamp/core/error.hpp"
#include "pdamp/core/process.hpp"

namespace pdamp {
namespace {

/// The whole file as one record. An open-file-description lock (Linux's F_OFD_SETLK): owned by
/// this descriptor, so two threads of one process exclude each other too (a classic POSIX
/// record lock belongs to the process, and any close of the file would drop it).
bool lock_whole_file(int fd, bool wait) {
    struct flock request {};
    request.l_type = F_WRLCK;
    request.l_whence = SEEK_SET;
    request.l_start = 0;
    request.l_len = 0;
    request.l_pid = 0;
    while (::fcntl(fd, wait ? F_OFD_SETLKW : F_OFD_SETLK, &request) != 0) {
        if (errno != EINTR) {
            return false;
        }
    }
    return true;
}

std::string read_holder(int fd) {
    char buffer[256] = {};
    const ssize_t n = ::pread(fd, buffer, sizeof(buffer) - 1, 0);
    return n > 0 ? std::string(buffer, static_cast<std::size_t>(n))
                 : std::string("another process");
}

}  // namespace

FileLock::FileLock(const std::filesystem::path& entry,
                   const std::function<void(const std::string&)>& on_wait) {
    std::error_code error;
    std::filesystem::create_directories(entry.parent_path(), error);
    const std::string lock_path = entry.string() + ".lock";
    m_fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (m_fd < 0) {
        throw RunError("cannot create the lock file '" + lock_path + "': " + std::strerror(errno));
    }
    if (!lock_whole_file(m_fd, false)) {
        if (errno != EACCES && errno != EAGAIN) {
            const std::string reason = std::strerror(errno);
            ::close(m_fd);
            throw RunError("cannot lock '" + lock_path + "': " + reason);
        }
        if (on_wait) {
            on_wait(read_holder(m_fd));
        }
        if (!lock_whole_file(m_fd, true)) {
            const std::string reason = std::strerror(errno);
            ::close(m_fd);
            throw RunError("cannot lock '" + lock_path + "': " + reason);
        }
    }
    const std::string holder = process_identity();
    if (::ftruncate(m_fd, 0) == 0) {
        [[maybe_unused]] const ssize_t written = ::pwrite(m_fd, holder.data(), holder.size(), 0);
    }
}

FileLock::~FileLock() {
    if (m_fd >= 0) {
        // Closing the descriptor releases the record lock; the file stays for the next holder.
        ::close(m_fd);
    }
}

}  // namespace pdamp
