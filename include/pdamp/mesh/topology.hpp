#pragma once
// Faces, vertex volumes and validity checks of a TET10 mesh (isoparametric volumes and
// Jacobians are in fem/tet10_geometry.hpp).
//
// A face of a TET10 is a 6-node triangle: vertices a, b, c then the mid-edge nodes of a-b, b-c,
// c-a. The faces of an element, opposite to vertices 3, 2, 1, 0 and ordered so their normal
// points out of the element, are tet10_faces below.

#include <array>
#include <string_view>
#include <vector>

#include "pdamp/mesh/tet10_mesh.hpp"

namespace pdamp {

using Tri6 = std::array<Index, 6>;  ///< node indices of a 6-node triangle

/// Local node numbers of the four faces of a TET10, outward normals (right-hand rule).
inline constexpr std::array<std::array<int, 6>, 4> tet10_faces{{
    {0, 2, 1, 6, 5, 4},  // opposite vertex 3
    {0, 1, 3, 4, 8, 7},  // opposite vertex 2
    {1, 2, 3, 5, 9, 8},  // opposite vertex 0
    {0, 3, 2, 7, 9, 6},  // opposite vertex 1
}};

/// What the face census of a mesh finds. A conforming mesh has no face in more than two
/// elements and no two faces with the same vertices but different mid-edge nodes.
struct FaceCensus {
    Index boundary_faces = 0;      ///< faces of exactly one element
    Index interior_faces = 0;      ///< faces shared by exactly two elements
    Index overshared_faces = 0;    ///< faces of three or more elements (a defect)
    Index mismatched_faces = 0;    ///< same vertices, different mid-edge nodes (a defect)
    Index inconsistent_pairs = 0;  ///< interior faces both elements orient the same way (a defect)
};

[[nodiscard]] FaceCensus face_census(const Tet10Mesh& mesh);

/// The faces of exactly one element, with outward normals.
[[nodiscard]] std::vector<Tri6> boundary_faces(const Tet10Mesh& mesh);

/// The boundary faces all six of whose nodes are in the named node set (the faces of "top",
/// say). RunError when the set is missing.
[[nodiscard]] std::vector<Tri6> boundary_faces_in(const Tet10Mesh& mesh, std::string_view set_name);

/// Volume of the straight-sided tetrahedron of the element's vertices (signed: positive for
/// the ordering of tet10_mesh.hpp).
[[nodiscard]] Real vertex_volume(const Tet10Coordinates& x);

/// Node pairs closer than `tolerance`: duplicate nodes (should be none).
[[nodiscard]] Index count_duplicate_nodes(const Tet10Mesh& mesh, Real tolerance);

}  // namespace pdamp
