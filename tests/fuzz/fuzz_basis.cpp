// The basis-file reader (modal/modal_basis.hpp) on arbitrary bytes. It never throws for a bad
// file (its status says what is wrong, and the basis is recomputed), so any exception is a bug;
// a basis it accepts must be one a run can use: matching sizes, finite entries.
#include <cmath>
#include <cstdlib>

#include "fuzz_entry.hpp"
#include "pdamp/modal/modal_basis.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const pdamp::BasisReadResult read =
        pdamp::parse_basis_file(pdamp::fuzz::as_text(data, size), "fuzzed.bin", std::nullopt);
    if (read.status == pdamp::BasisStatus::ok && !read.basis) {
        std::abort();  // "ok" without a basis
    }
    if (read.basis && !read.basis->eigenvalues.allFinite()) {
        std::abort();  // a checksum-valid file may hold NaN; a basis accepted must not
    }
    return 0;
}
