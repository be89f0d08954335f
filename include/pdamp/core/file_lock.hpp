#pragma once
// An exclusive lock on a cache entry, held by one process at a time, so that processes sharing a
// cache folder (a sweep's MPI ranks, a job array's tasks, two runs started together, on one
// machine or on a shared file system) compute each entry once: the first to need it takes the
// lock and computes, the others wait for the lock and then find the entry written.
//
// The lock is an fcntl() record lock on `<entry>.lock` (Linux's open-file-description kind, so
// threads of one process exclude each other as processes do; honoured across NFS), released by
// the kernel when its holder exits however it exits, so a killed process never leaves an entry
// locked. The lock file holds its holder's identity
// (host, process, MPI rank when there is one) for whoever waits.
//
//     if (!read_entry(path)) {
//         const FileLock lock(path);   // blocks while another process holds it
//         if (!read_entry(path)) {     // it may have been written meanwhile
//             write_entry(path, compute());
//         }
//     }

#include <filesystem>
#include <functional>
#include <string>

namespace pdamp {

class FileLock {
  public:
    /// Blocks until `<entry>.lock` is ours, creating its folder; `on_wait` hears the holder's
    /// identity once if the lock is taken when we ask. RunError when the lock file cannot be
    /// created or locked.
    explicit FileLock(const std::filesystem::path& entry,
                      const std::function<void(const std::string& holder)>& on_wait = {});
    ~FileLock();
    FileLock(const FileLock&) = delete;
    FileLock& operator=(const FileLock&) = delete;

  private:
    int m_fd = -1;
};

}  // namespace pdamp
