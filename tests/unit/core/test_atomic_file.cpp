#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/error.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

TEST(AtomicFile, WritesReplacesAndLeavesNoTemporary) {
    const fs::path folder = fs::temp_directory_path() / "pdamp_atomic_file_test" / "nested";
    fs::remove_all(folder.parent_path());
    const fs::path file = folder / "summary.json";

    write_file_atomically(file, "first");
    EXPECT_EQ(read_all(file), "first");
    write_file_atomically(file, "second, longer");
    EXPECT_EQ(read_all(file), "second, longer");

    int entries = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) {
        ++entries;
    }
    EXPECT_EQ(entries, 1) << "a temporary file was left behind";
    fs::remove_all(folder.parent_path());
}

TEST(AtomicFile, UnwritableFolderIsARunError) {
    EXPECT_THROW(write_file_atomically("/proc/pdamp_cannot_write_here/x.json", "x"), RunError);
}

TEST(SourceLocation, FormatsWhatIsKnown) {
    EXPECT_EQ((SourceLocation{"a.toml", 3, 7}).to_string(), "a.toml:3:7");
    EXPECT_EQ((SourceLocation{"a.toml", 3, 0}).to_string(), "a.toml:3");
    EXPECT_EQ((SourceLocation{"--set", 0, 0}).to_string(), "--set");
    const InputError error(SourceLocation{"a.toml", 3, 7}, "plate.length", "expected a length");
    EXPECT_STREQ(error.what(), "a.toml:3:7: key 'plate.length': expected a length");
}

}  // namespace
}  // namespace pdamp
