#pragma once
// Positive area weights of the nodes of a flat face, for the coupling patches.
//
// The consistent surface integral of the 6-node triangle's shape functions gives its vertices
// zero weight (int N_vertex dA = 0), so it cannot weight a least-squares fit or a mean. Instead
// each boundary 6-node triangle is split at its mid-edge nodes into four linear sub-triangles
// and each node takes a third of the area of every sub-triangle it is a corner of: a vertex
// A/12, a mid-edge node A/4 (the lumped "tributary area" of the sub-triangle mesh). The
// weights are positive, sum to the face area and follow the node density on graded or
// unstructured faces (on a uniform structured face they are equal away from the mid-lines,
// where the mirrored diagonals meet and a node touches four or eight sub-triangles instead of
// six).

#include <string_view>

#include "pdamp/mesh/tet10_mesh.hpp"

namespace pdamp {

/// For every node of the mesh, its tributary area on the boundary faces whose six nodes all
/// belong to the named node set ("top", "bottom"); zero for nodes not on such a face.
[[nodiscard]] VecX face_node_areas(const Tet10Mesh& mesh, std::string_view set_name);

}  // namespace pdamp
