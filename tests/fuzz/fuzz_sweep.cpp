// The sweep parser (study/sweep_config.hpp) on arbitrary text, as if it were
// configs/sweeps/fuzzed.toml, so that its base resolves among the example cases.
#include "fuzz_entry.hpp"
#include "pdamp/study/sweep_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return pdamp::fuzz::accept_or_refuse([&] {
        (void)pdamp::parse_sweep(pdamp::fuzz::as_text(data, size),
                                 PDAMP_SOURCE_DIR "/configs/sweeps/fuzzed.toml");
    });
}
