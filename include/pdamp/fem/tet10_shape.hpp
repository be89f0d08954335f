#pragma once
// The quadratic shape functions of the TET10 (node order of mesh/tet10_mesh.hpp) on the
// reference tetrahedron, vertex 0 at the origin and vertices 1, 2, 3 at the unit points of
// xi, eta, zeta. With the volume coordinates L0 = 1 - xi - eta - zeta, L1 = xi, L2 = eta,
// L3 = zeta: vertex i has N_i = L_i (2 L_i - 1), the mid-edge node of edge i-j has
// N = 4 L_i L_j (Zienkiewicz & Taylor, The Finite Element Method, vol. 1, ch. 6).

#include "pdamp/core/types.hpp"

namespace pdamp {

using Tet10Values = Eigen::Matrix<Real, 10, 1>;
using Tet10Gradients = Eigen::Matrix<Real, 10, 3>;  ///< row a: dN_a / d(xi, eta, zeta)

[[nodiscard]] Tet10Values tet10_shape(const Vec3& xi);
[[nodiscard]] Tet10Gradients tet10_shape_gradients(const Vec3& xi);

}  // namespace pdamp
