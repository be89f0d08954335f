#pragma once
// A structured TET10 mesh of the rectangular plate [-L/2, L/2] x [-W/2, W/2] x [-h/2, h/2].
//
//     PlateMeshSpec spec{.length = 0.4, .width = 0.4, .thickness = 0.005,
//                        .nx = 24, .ny = 24, .nz = 2, .edge_grading = 0.5};
//     Tet10Mesh mesh = make_plate_mesh(spec);  // node sets "clamped", "top", "bottom"
//
// Each of the nx x ny x nz boxes is split into 6 tetrahedra around one body diagonal (the
// Kuhn / Freudenthal split). The diagonal of every box points away from the plate centre in
// each axis (the split is mirrored at the mid-planes x = 0, y = 0, z = 0), so the mesh has the
// plate's reflection symmetries and a square plate's x <-> y symmetry, which keeps the repeated
// (1,2)/(2,1) mode pair degenerate. Two boxes sharing a face split it along the same diagonal
// (a face's diagonal depends only on the mirroring in the face's own two axes, which the boxes
// share), so the mesh is conforming. Mid-edge nodes sit at the edge midpoints (straight-sided
// elements, constant Jacobian); they and the vertices form a (2nx+1) x (2ny+1) x (2nz+1) grid,
// every point of which is a node.
//
// Grading (docs/design.md, "Known traps": f1 converges slowly because the clamped edge is
// singular): in x and y the vertex coordinates are x_i = (L/2) sign(t_i) g(|t_i|), t_i = -1 + 2 i /
// nx, with g(0) = 0, g(1) = 1 and the element size proportional to
//     g'(s) ~ 1 - centre_grading (1 - s)^2 - edge_grading s^2,
// so elements at the clamped edge are (1 - edge_grading) / (1 - (centre_grading + edge_grading)/4)
// times the size half-way, and those at the centre (1 - centre_grading) / (...) times it.
// Both gradings 0 give a uniform mesh. z is always uniform.
//
// Grid lines: `x_lines` and `y_lines` name offsets |x| (|y|) from the centre where vertices
// must lie (a container's walls, so that a footprint's outline or a meshed box falls on element
// faces). Each is inserted on both sides, and a graded vertex closer to one than half its own
// spacing is dropped, so no element is thinner than about half its neighbours (other than one
// between two close lines: a wall). The mesh then has more boxes than nx and ny.
//
// A meshed container (`box`): a closed box hung under the bottom face, centred, meshed with
// the plate on the same grid so that its lid's top face is the plate's bottom face over the
// footprint (the box is bonded there by shared nodes, not by a tie). Below the plate, from the
// top: the lid (one layer of wall_thickness), the walls around the cavity (`wall_layers` layers
// over inner_height, one box of wall_thickness across), the floor (one layer). Its boxes are
// split as the plate's lower half is (mirrored in z), so the shared face is conforming. The
// box's elements are the element set "container_box" (after the plate's); its nodes are the
// node set "container_box", those of the floor's outer face "container_floor".

#include <optional>
#include <vector>

#include "pdamp/mesh/tet10_mesh.hpp"

namespace pdamp {

/// The meshed container: inner cavity and the thickness of its lid, walls and floor, m.
struct ContainerBoxSpec {
    Real inner_length = 0.0;
    Real inner_width = 0.0;
    Real inner_height = 0.0;
    Real wall_thickness = 0.0;
    int wall_layers = 2;  ///< element layers over the cavity's height
};

struct PlateMeshSpec {
    Real length = 0.0;            ///< along x, m
    Real width = 0.0;             ///< along y, m
    Real thickness = 0.0;         ///< along z, m
    int nx = 0, ny = 0, nz = 0;   ///< boxes along each axis, each >= 1
    Real edge_grading = 0.0;      ///< in [0, 1): refinement towards the clamped edges
    Real centre_grading = 0.0;    ///< in [0, 1): refinement towards the plate centre
    std::vector<Real> x_lines{};  ///< offsets |x| from the centre where vertices must lie, m
    std::vector<Real> y_lines{};  ///< likewise in y, m
    std::optional<ContainerBoxSpec> box{};  ///< a container meshed with the plate
};

/// The mesh; InputError (key "mesh.nx" etc.) for non-positive sizes or counts, a grading
/// outside [0, 1), or grid lines or a box that do not fit inside the plate.
[[nodiscard]] Tet10Mesh make_plate_mesh(const PlateMeshSpec& spec);

/// The graded vertex coordinates along one axis: n + 1 values from -extent/2 to +extent/2,
/// symmetric about 0 (the mapping described above).
[[nodiscard]] VecX graded_axis(Real extent, int n, Real edge_grading, Real centre_grading);

/// The axis with vertices added at +-each line (0 < line < half the extent) and the graded
/// vertices closer to a line than half their spacing dropped; symmetric about 0.
[[nodiscard]] VecX axis_through_lines(const VecX& axis, const std::vector<Real>& lines);

}  // namespace pdamp
