#pragma once
// A rigid tie (RBE2, Abaqus *RIGID BODY): a set of nodes moves as one rigid body with six
// master DOFs q = (t, theta) at a reference point c, imposed exactly by master-slave
// elimination, not by a penalty. Each tied node's displacement is the small rigid motion
//
//     u_i = t + theta x (x_i - c) = [I  -[r_i]x] q,   r_i = x_i - c,
//
// so the free DOFs are u = P x, x = (the untied free DOFs, then q), and the tied system is the
// Galerkin projection onto that subspace (Cook et al., "Concepts and Applications of Finite
// Element Analysis", 4th ed., 9.3):
//
//     K_x = P^T K P,   M_x = P^T M P,   f_x = P^T f.
//
// The tied nodes' DOFs are gone from x, so K_x stays symmetric positive definite with nothing
// added to it; a force on a tied node reaches q as its resultant and its moment about c; and
// the plate mass of the tied nodes moves with the body. Where the body carries a rigid mass,
// it adds to the 6 x 6 block of q directly. (The RBE3-style distributing coupling, which
// leaves the nodes free and reads their weighted mean motion, is make_rigid_patch in
// interface_operators.hpp.)
//
//     RigidTie tie = make_rigid_tie(mesh, dofs, footprint_nodes, c);
//     SpMat k_tied = tie.condense(k);          // P^T K P
//     VecX u = tie.expansion * x;              // back on the free DOFs
//     Vec6 q = x.tail<6>();                    // the body's motion (tie.master_dof(0))

#include <vector>

#include "pdamp/fem/dof_map.hpp"
#include "pdamp/mesh/tet10_mesh.hpp"

namespace pdamp {

struct RigidTie {
    std::vector<Index> nodes;             ///< the tied nodes, ascending
    Vec3 reference_point = Vec3::Zero();  ///< c, where q = (t, theta) is taken
    /// P: free DOFs x tied-system DOFs, u = P x; identity columns for the untied DOFs, the
    /// last six columns the rigid motion of the tied nodes.
    SpMat expansion;

    /// DOFs of the tied system: the untied free DOFs and the six of q.
    [[nodiscard]] Index dof_count() const { return expansion.cols(); }
    /// The tied-system DOF of component k of q (0-2 t, 3-5 theta).
    [[nodiscard]] Index master_dof(int k) const { return dof_count() - 6 + k; }

    /// P^T A P for a symmetric A on the free DOFs (full storage), symmetric to round-off
    /// (averaged with its transpose), compressed.
    [[nodiscard]] SpMat condense(const SpMat& a) const;
    /// R P for an operator R with free-DOF columns (a sensor, a patch's mean).
    [[nodiscard]] SpMat restrict_operator(const SpMat& r) const;
    /// The 6 x tied-DOF operator that reads q off x.
    [[nodiscard]] SpMat master_operator() const;
};

/// The tie of `nodes` to `reference_point`. InputError when a tied node is clamped (the body
/// would be clamped with it) or the nodes are fewer than three or collinear (a rotation about
/// their line would be left free in the tie and undetermined in q).
[[nodiscard]] RigidTie make_rigid_tie(const Tet10Mesh& mesh, const DofMap& dofs,
                                      std::vector<Index> nodes, const Vec3& reference_point);

}  // namespace pdamp
