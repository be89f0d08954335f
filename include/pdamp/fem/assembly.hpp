#pragma once
// Global K, M and body-force assembly on the free DOFs of a DofMap.
//
//     DofMap dofs(mesh.node_count(), mesh.node_set("clamped"));
//     PlateMatrices km = assemble_stiffness_and_mass(mesh, material, dofs);
//     VecX f_gravity = assemble_body_force(mesh, material.density, {0, 0, -g}, dofs);
//
// The sparsity pattern is built once from the node graph (every node pair sharing an element
// couples with a 3 x 3 block) and element matrices are added in place: no triplet list, so a
// 270k-DOF mesh needs only the matrices' own memory. Matrices are symmetric; by default both
// triangles are stored (what Eigen's products and T^T M_c T updates need). With
// MatrixStorage::upper only the upper triangle (row <= column) is kept, the layout CHOLMOD
// takes as stype = 1; use .selfadjointView<Eigen::Upper>() for products with it.

#include <string_view>

#include "pdamp/fem/dof_map.hpp"
#include "pdamp/fem/tet10_element.hpp"
#include "pdamp/mesh/tet10_mesh.hpp"

namespace pdamp {

enum class MatrixStorage { full, upper };

struct PlateMatrices {
    SpMat stiffness;
    SpMat mass;
};

/// The sparsity pattern of the free DOFs (values zero), in the given storage.
[[nodiscard]] SpMat sparsity_pattern(const Tet10Mesh& mesh, const DofMap& dofs,
                                     MatrixStorage storage = MatrixStorage::full);

[[nodiscard]] SpMat assemble_stiffness(const Tet10Mesh& mesh, const ElasticMaterial& material,
                                       const DofMap& dofs,
                                       MatrixStorage storage = MatrixStorage::full);

[[nodiscard]] SpMat assemble_mass(const Tet10Mesh& mesh, Real density, const DofMap& dofs,
                                  MatrixStorage storage = MatrixStorage::full);

/// K and M in one pass over the elements, sharing one pattern.
[[nodiscard]] PlateMatrices assemble_stiffness_and_mass(
    const Tet10Mesh& mesh, const ElasticMaterial& material, const DofMap& dofs,
    MatrixStorage storage = MatrixStorage::full);

/// Consistent nodal forces of a uniform body acceleration (free DOFs).
[[nodiscard]] VecX assemble_body_force(const Tet10Mesh& mesh, Real density,
                                       const Vec3& acceleration, const DofMap& dofs);

/// Consistent nodal forces of a uniform traction (force per area, e.g. -q e_z for a pressure q
/// on the top face) on the boundary faces whose nodes all belong to the named set. For a flat
/// 6-node triangle of area A these are 0 at the vertices and A t / 3 at the mid-edge nodes.
[[nodiscard]] VecX assemble_face_traction(const Tet10Mesh& mesh, std::string_view face_set,
                                          const Vec3& traction, const DofMap& dofs);

}  // namespace pdamp
