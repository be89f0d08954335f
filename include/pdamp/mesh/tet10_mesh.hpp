#pragma once
// A mesh of quadratic 10-node tetrahedra (TET10) with named node sets.
//
// Local node ordering of a TET10 (the VTK_QUADRATIC_TETRA ordering, so meshes go to .vtu
// unchanged): nodes 0-3 are the vertices, numbered so that (x1 - x0) . ((x2 - x0) x (x3 - x0)) > 0
// (positive volume), then the mid-edge nodes
//
//     4: edge 0-1   5: edge 1-2   6: edge 2-0   7: edge 0-3   8: edge 1-3   9: edge 2-3
//
// (Gmsh's type 11 differs only in nodes 8 and 9, which it stores as edges 2-3 and 1-3; the Gmsh
// reader swaps them.) The same table is tet10_edges below.
//
// The plate meshes pdamp makes or reads follow one frame: x, y in-plane from the plate centre,
// z through the thickness, the top face (struck by the impactor) at the largest z (+h/2 for
// the structured generator) and the bottom face (carrying the container) at the smallest.
//
// Node sets every plate mesh carries (node indices ascending, no duplicates):
//   "clamped"  nodes on the clamped side faces (all displacement components fixed)
//   "top"      nodes on the top face
//   "bottom"   nodes on the bottom face

#include <array>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "pdamp/core/types.hpp"

namespace pdamp {

/// The two vertices of the edge that carries mid-edge node 4 + i.
inline constexpr std::array<std::array<int, 2>, 6> tet10_edges{
    {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}}};

using NodeCoordinates = Eigen::Matrix<Real, 3, Eigen::Dynamic>;      ///< one column a node
using Tet10Connectivity = Eigen::Matrix<Index, 10, Eigen::Dynamic>;  ///< one column an element
using Tet10Coordinates = Eigen::Matrix<Real, 3, 10>;  ///< the nodes of one element, by column

struct Tet10Mesh {
    NodeCoordinates nodes;
    Tet10Connectivity elements;
    std::map<std::string, std::vector<Index>, std::less<>> node_sets;
    /// Named element sets (ascending), e.g. "container_box": a part of another material.
    std::map<std::string, std::vector<Index>, std::less<>> element_sets;

    [[nodiscard]] Index node_count() const { return nodes.cols(); }
    [[nodiscard]] Index element_count() const { return elements.cols(); }

    /// The 3 x 10 coordinates of element e's nodes, in local order.
    [[nodiscard]] Tet10Coordinates element_coordinates(Index e) const;

    [[nodiscard]] bool has_node_set(std::string_view name) const;

    /// The named node set; RunError naming the sets the mesh has when there is none by that name.
    [[nodiscard]] const std::vector<Index>& node_set(std::string_view name) const;

    /// The mesh with only the listed elements (all nodes kept, so DOF numberings agree), or
    /// all elements but the listed ones; node and element sets dropped.
    [[nodiscard]] Tet10Mesh with_elements(const std::vector<Index>& elements) const;
    [[nodiscard]] Tet10Mesh without_elements(const std::vector<Index>& elements) const;
};

}  // namespace pdamp
