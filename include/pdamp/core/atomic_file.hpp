#pragma once
// Results are written atomically: the content goes to a temporary file in the destination's
// folder, is flushed to disk, and is then renamed over the destination, so a reader (or a run
// interrupted midway) never sees a half-written file.

#include <filesystem>
#include <string_view>

namespace pdamp {

/// Writes `content` to `path` atomically, creating the parent folders. Throws RunError on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace pdamp
