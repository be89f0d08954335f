#pragma once
// Reads a Gmsh MSH 4.1 ASCII mesh of a plate made of second-order tetrahedra (element type
// 11), so users can mesh other plate shapes:
//
//     gmsh -3 -order 2 -format msh41 plate.geo -o plate.msh
//     Tet10Mesh mesh = read_gmsh_mesh("plate.msh");
//
// The .geo must put the clamped faces in a physical surface group named "clamped", and the
// plate volume in a physical volume (once any physical group exists, Gmsh saves only the
// elements of physical groups). Only type-11 elements become elements; Gmsh's node order is
// mapped to pdamp's (tet10_mesh.hpp: Gmsh stores edge 2-3 before edge 1-3), and elements with
// negative volume are reoriented. Nodes no tetrahedron uses are dropped; node indices follow
// ascending Gmsh node tags.
//
// Node sets: "clamped" (every node of the surface elements of the "clamped" group), "top"
// and "bottom" (the nodes within 1e-6 of the thickness of the largest / smallest z).

#include <filesystem>
#include <string>
#include <string_view>

#include "pdamp/mesh/tet10_mesh.hpp"

namespace pdamp {

/// InputError with the file and line for a malformed or unsupported file (not version 4.1,
/// binary, truncated, an unknown node tag), for a mesh without type-11 elements, and for a
/// missing or empty "clamped" group; for a path that is not a regular file of at most
/// max_data_file_bytes (core/input_file.hpp).
[[nodiscard]] Tet10Mesh read_gmsh_mesh(const std::filesystem::path& path);

/// The same from the file's text; `name` stands for the file in messages.
[[nodiscard]] Tet10Mesh parse_gmsh_mesh(std::string_view text, const std::string& name);

}  // namespace pdamp
