// The case parser (config/load.hpp) on arbitrary text, as if it were configs/fuzzed.toml, so
// that its materials_file resolves to configs/materials.toml.
#include "fuzz_entry.hpp"
#include "pdamp/config/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return pdamp::fuzz::accept_or_refuse([&] {
        (void)pdamp::parse_case(pdamp::fuzz::as_text(data, size),
                                PDAMP_SOURCE_DIR "/configs/fuzzed.toml", {});
    });
}
