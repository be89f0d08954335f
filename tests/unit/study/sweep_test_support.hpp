#pragma once
// Sweep files written for a test, over the study's default case.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace pdamp::test {

inline std::filesystem::path default_case() {
    return std::filesystem::path(PDAMP_SOURCE_DIR) / "configs" / "default.toml";
}

/// A fresh folder for the running test, under the system's temporary folder.
inline std::filesystem::path test_folder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() /
        ("pdamp_study_" + std::string(info->test_suite_name()) + "_" + std::string(info->name()));
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

/// Writes `body` under a `base = ` line naming the default case.
inline std::filesystem::path write_sweep(const std::filesystem::path& folder,
                                         const std::string& body,
                                         const std::string& name = "sweep.toml") {
    const std::filesystem::path file = folder / name;
    std::ofstream(file) << "base = \"" << default_case().string() << "\"\n" << body;
    return file;
}

}  // namespace pdamp::test
