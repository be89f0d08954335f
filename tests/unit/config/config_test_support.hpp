#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/config/load.hpp"

namespace pdamp::test {

/// A case file name inside configs/, so the case finds configs/materials.toml.
inline std::filesystem::path virtual_case_file(const std::string& name = "under_test.toml") {
    return std::filesystem::path(PDAMP_SOURCE_DIR) / "configs" / name;
}

/// The smallest valid case: a plate and a time span.
inline const char* minimal_case = R"(
[plate]
length = "400 mm"
width = 0.4
thickness = "5 mm"
material = "acrylic"

[time]
duration = 0.1
)";

/// The message of the InputError that parsing `text` raises; fails the test if none.
inline std::string input_error(const std::string& text,
                               const std::vector<std::string>& overrides = {}) {
    try {
        (void)parse_case(text, virtual_case_file(), overrides);
    } catch (const InputError& error) {
        return error.what();
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return {};
}

}  // namespace pdamp::test
