#pragma once
// TET10 element kernels for isotropic linear elasticity: pure functions of the element's node
// coordinates (3 x 10, node order of mesh/tet10_mesh.hpp) and the material. Element DOFs are
// node-major, 3 a node: dof 3 a + c is component c (x, y, z) of node a.
//
//     Tet10Matrix k = tet10_stiffness(x, material);   // 4-point rule
//     Tet10Matrix m = tet10_mass(x, material.density); // 14-point rule
//
// Each kernel is one quadrature loop over an isoparametric map (curved elements from Gmsh are
// handled, integrated approximately); for the straight-sided elements pdamp generates both are
// exact (tet_quadrature.hpp). Assembly is in fem/assembly.hpp.

#include "pdamp/core/types.hpp"
#include "pdamp/mesh/tet10_mesh.hpp"

namespace pdamp {

/// An isotropic linear-elastic solid (the config's Material without the name).
struct ElasticMaterial {
    Real youngs_modulus = 0.0;  ///< Pa
    Real poisson_ratio = 0.0;
    Real density = 0.0;  ///< kg/m^3
};

using Tet10Matrix = Eigen::Matrix<Real, 30, 30>;
using Tet10Vector = Eigen::Matrix<Real, 30, 1>;

/// The 6 x 6 isotropic elasticity matrix in Voigt order (xx, yy, zz, yz, xz, xy), engineering
/// shear strains (gamma = 2 epsilon).
[[nodiscard]] Mat6 isotropic_elasticity(const ElasticMaterial& material);

/// K_e = int B^T D B dV.
[[nodiscard]] Tet10Matrix tet10_stiffness(const Tet10Coordinates& x,
                                          const ElasticMaterial& material);

/// Consistent mass M_e = rho int N^T N dV (3 x 3 identity blocks per node pair).
[[nodiscard]] Tet10Matrix tet10_mass(const Tet10Coordinates& x, Real density);

/// Consistent nodal forces of a uniform body acceleration g (gravity: (0, 0, -9.81)):
/// f = rho int N^T g dV. For a straight-sided element the vertices get -1/20 and the mid-edge
/// nodes +1/5 of the element's weight (the vertex shares of a TET10 are negative).
[[nodiscard]] Tet10Vector tet10_body_force(const Tet10Coordinates& x, Real density,
                                           const Vec3& acceleration);

}  // namespace pdamp
