// The Gmsh 4.1 reader (mesh/gmsh_reader.hpp) on arbitrary text.
#include "fuzz_entry.hpp"
#include "pdamp/mesh/gmsh_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return pdamp::fuzz::accept_or_refuse(
        [&] { (void)pdamp::parse_gmsh_mesh(pdamp::fuzz::as_text(data, size), "fuzzed.msh"); });
}
