#pragma once
// Isoparametric geometry of TET10 elements: volumes and Jacobian checks.

#include "pdamp/mesh/tet10_mesh.hpp"

namespace pdamp {

/// The element's volume, int det J over the reference element (14-point rule: exact for the
/// degree-3 Jacobian determinant of a curved element).
[[nodiscard]] Real tet10_volume(const Tet10Coordinates& x);

/// Sum of the element volumes.
[[nodiscard]] Real mesh_volume(const Tet10Mesh& mesh);

/// The smallest ratio det J / |6 V_vertex| over the element's ten nodes and the points of the
/// 14-point rule, V_vertex the volume of the four vertices: 1 for a straight-sided element in
/// pdamp's orientation, -1 for one with the vertex order reversed, and <= 0 where a curved
/// element is turned inside out.
[[nodiscard]] Real min_jacobian_ratio(const Tet10Coordinates& x);

}  // namespace pdamp
