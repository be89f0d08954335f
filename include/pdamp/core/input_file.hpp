#pragma once
// Reading a file the user named: a case, a materials library, a sweep, a mesh, a run's
// outputs. Before anything is read it must be a regular file (not a folder, a device such as
// /dev/zero, or a pipe) of at most a stated size, so that a wrong path is refused at once with
// what it is, never read forever.
//
//     const std::string text = read_input_file(path, "case file", max_text_file_bytes);

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace pdamp {

/// Case, materials and sweep files: a config is a few kilobytes.
inline constexpr std::uintmax_t max_text_file_bytes = std::uintmax_t{1} << 20;  // 1 MiB
/// A Gmsh mesh, a run's timeseries.csv: a million-node mesh is some 200 MB of text.
inline constexpr std::uintmax_t max_data_file_bytes = std::uintmax_t{2} << 30;  // 2 GiB

/// InputError ("cannot open <what> 'path': ...") unless `path` is a readable regular file of at
/// most `max_bytes`; says what the path is instead (a folder, a device, missing).
void check_input_file(const std::filesystem::path& path, std::string_view what,
                      std::uintmax_t max_bytes);

/// The file's bytes after check_input_file.
[[nodiscard]] std::string read_input_file(const std::filesystem::path& path, std::string_view what,
                                          std::uintmax_t max_bytes);

}  // namespace pdamp
