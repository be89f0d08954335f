#pragma once
// Filling a container with N equal spheres, reproducibly and without overlap.
//
//     std::vector<Vec3> centres = fill_container(geometry, 150, 0.002, seed);  // body frame
//
// Sites form horizontal layers of a triangular lattice stacked face-centred-cubic fashion
// (ABC, layer spacing sqrt(2/3) a), the densest regular packing, with nearest-neighbour distance
// a = d (1 + gap): a cavity only two diameters high (the study's h = 8 mm for 4 mm spheres)
// then holds two layers where a cubic lattice would hold one. Layers are filled from the floor
// up; the top, partly filled layer takes a random subset of its sites; each centre is then
// moved by a random vector of length under (a - d)/2 (so no two spheres overlap, and none
// touches a wall) to break the lattice's symmetry. The centres are returned in column order
// (rows in y, then x, then z), which keeps neighbours close in memory.

#include <cstdint>
#include <vector>

#include "pdamp/core/types.hpp"
#include "pdamp/dem/container.hpp"

namespace pdamp {

struct FillOptions {
    Real gap = 0.02;  ///< a = d (1 + gap): lattice spacing over the diameter, minus one
};

/// Number of lattice sites for spheres of `radius` (the most fill_container places).
[[nodiscard]] Index fill_capacity(const ContainerGeometry& geometry, Real radius,
                                  const FillOptions& options = {});

/// N centres in the container frame. InternalError when N exceeds fill_capacity (the message
/// gives that maximum: a case's count is checked first) or the radius is not positive.
[[nodiscard]] std::vector<Vec3> fill_container(const ContainerGeometry& geometry, Index count,
                                               Real radius, std::uint64_t seed,
                                               const FillOptions& options = {});

}  // namespace pdamp
