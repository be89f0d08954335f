// The timeseries.csv reader (io/timeseries_csv.hpp), which `pdamp compare` runs on results
// folders, on arbitrary text.
#include "fuzz_entry.hpp"
#include "pdamp/io/timeseries_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return pdamp::fuzz::accept_or_refuse(
        [&] { (void)pdamp::parse_timeseries_csv(pdamp::fuzz::as_text(data, size), "fuzzed.csv"); });
}
