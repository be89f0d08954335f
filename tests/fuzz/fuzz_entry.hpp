#pragma once
// What every fuzz target shares: the input as text, and the one rule of the readers under
// test. A reader must either accept its input or refuse it with pdamp::InputError (a bad
// file's message names the file and line); anything else escaping it (another exception, an
// InternalError, a crash, a sanitizer report) is a bug, which libFuzzer reports with the input.
//
// Each target's source defines LLVMFuzzerTestOneInput. Built with the `fuzz` preset (clang,
// -fsanitize=fuzzer) it is a libFuzzer program; in every other build replay_main.cpp runs it
// over the seeds and the regression inputs (tests/fuzz/CMakeLists.txt).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "pdamp/core/error.hpp"

namespace pdamp::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

/// Runs `read` on the input; InputError is the expected refusal, anything else propagates.
template <class Read>
int accept_or_refuse(Read&& read) {
    try {
        read();
    } catch (const InputError&) {
        // A refusal with file, line and key: what a bad input must get.
    }
    return 0;
}

}  // namespace pdamp::fuzz
