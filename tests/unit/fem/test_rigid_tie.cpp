// The rigid (RBE2) tie by master-slave elimination: the tied nodes move rigidly whatever the
// load, and a body carried by the tie has its rigid-body inertia. (A bar with a tied tip mass
// against its analytic frequency: tests/unit/modal/test_rigid_attachment.cpp.)

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include "fem_test_meshes.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/interface_operators.hpp"
#include "pdamp/fem/rigid_tie.hpp"
#include "pdamp/mesh/node_selection.hpp"

namespace pdamp {
namespace {

/// The nodes with coordinate `axis` within 1e-9 of `value`.
std::vector<Index> nodes_at(const Tet10Mesh& mesh, int axis, Real value) {
    std::vector<Index> nodes;
    for (Index n = 0; n < mesh.node_count(); ++n) {
        if (std::abs(mesh.nodes(axis, n) - value) < 1e-9) {
            nodes.push_back(n);
        }
    }
    return nodes;
}

/// The largest distance of the nodes' displacements from their least-squares rigid motion.
Real rigid_fit_residual(const Tet10Mesh& mesh, const DofMap& dofs, const std::vector<Index>& nodes,
                        const VecX& u) {
    MatX r(3 * static_cast<Index>(nodes.size()), 6);
    VecX d(r.rows());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const Vec3 x = mesh.nodes.col(nodes[i]);
        for (int c = 0; c < 3; ++c) {
            const auto row = static_cast<Index>(3 * i) + c;
            r.row(row).setZero();
            r(row, c) = 1.0;
            r.block<1, 3>(row, 3) = x.cross(Vec3::Unit(c)).transpose();  // (theta x x)_c
            d(row) = u(dofs.free_dof(nodes[i], c));
        }
    }
    const VecX q = r.colPivHouseholderQr().solve(d);
    return (r * q - d).cwiseAbs().maxCoeff();
}

TEST(RigidTie, TiedNodesMoveRigidlyUnderAnyLoad) {
    const Tet10Mesh mesh = testing::distorted_box_mesh(4, 3, 2);
    const DofMap dofs(mesh.node_count(), nodes_at(mesh, 0, -0.5));  // one end clamped
    std::vector<Index> top;  // the top face away from the clamped end
    for (const Index n : nodes_at(mesh, 2, 0.3)) {
        if (mesh.nodes(0, n) > -0.3) {
            top.push_back(n);
        }
    }
    const RigidTie tie = make_rigid_tie(mesh, dofs, top, Vec3(0.1, 0.0, 0.3));
    EXPECT_EQ(tie.dof_count(), dofs.free_dof_count() - 3 * static_cast<Index>(top.size()) + 6);

    const SpMat k = assemble_stiffness(mesh, testing::acrylic_like, dofs);
    std::mt19937 rng(3);
    std::normal_distribution<Real> load(0.0, 1.0);
    VecX f(dofs.free_dof_count());
    for (Index i = 0; i < f.size(); ++i) {
        f(i) = load(rng);
    }
    const SpMat k_tied = tie.condense(k);
    EXPECT_NEAR((k_tied - SpMat(k_tied.transpose())).norm(), 0.0, 1e-14 * k_tied.norm());
    const Eigen::SimplicialLDLT<SpMat> ldlt(k_tied);
    ASSERT_EQ(ldlt.info(), Eigen::Success);
    const VecX x = ldlt.solve(VecX(tie.expansion.transpose() * f));
    const VecX u = tie.expansion * x;
    // The tied nodes fit a rigid motion to round-off; the same fit of the untied solution does
    // not (the check can fail).
    EXPECT_LT(rigid_fit_residual(mesh, dofs, top, u), 1e-12 * u.cwiseAbs().maxCoeff());
    const Eigen::SimplicialLDLT<SpMat> free_ldlt(k);
    const VecX u_free = free_ldlt.solve(f);
    EXPECT_GT(rigid_fit_residual(mesh, dofs, top, u_free), 1e-3 * u_free.cwiseAbs().maxCoeff());
    // q is the tied nodes' motion about the reference point: a node's displacement is
    // t + theta x (x - c).
    const Vec3 t = x.tail<6>().head<3>();
    const Vec3 theta = x.tail<3>();
    const Index n = top.front();
    const Vec3 expected = t + theta.cross(Vec3(mesh.nodes.col(n)) - tie.reference_point);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(u(dofs.free_dof(n, c)), expected(c), 1e-12 * u.cwiseAbs().maxCoeff());
    }
    // The reduced system is the Galerkin projection: its work equals the full one's.
    EXPECT_NEAR(x.dot(tie.expansion.transpose() * f), u.dot(f), 1e-12 * std::abs(u.dot(f)));
}

TEST(RigidTie, CondensedMassOfAFreeBodyIsItsRigidBodyMass) {
    // Every node tied: the whole (unclamped) box is one rigid body, and P^T M P is the 6 x 6
    // rigid-body mass matrix of the solid about the reference point.
    const Tet10Mesh mesh = testing::distorted_box_mesh(3, 2, 2);
    const DofMap dofs(mesh.node_count(), {});
    std::vector<Index> all(static_cast<std::size_t>(mesh.node_count()));
    for (Index n = 0; n < mesh.node_count(); ++n) {
        all[static_cast<std::size_t>(n)] = n;
    }
    const Vec3 c(0.2, -0.1, 0.05);
    const RigidTie tie = make_rigid_tie(mesh, dofs, all, c);
    ASSERT_EQ(tie.dof_count(), 6);
    const Real density = testing::acrylic_like.density;
    const Mat6 m = MatX(tie.condense(assemble_mass(mesh, density, dofs)));
    // The box is 1 x 0.8 x 0.6 about the origin (its distortion keeps the outer faces).
    const Real mass = density * 1.0 * 0.8 * 0.6;
    RigidBodyInertia body;
    body.mass = mass;
    body.inertia =
        Vec3(mass * (0.64 + 0.36) / 12.0, mass * (1.0 + 0.36) / 12.0, mass * (1.0 + 0.64) / 12.0)
            .asDiagonal();
    const Mat6 expected = rigid_body_mass_matrix(body, c);
    // The distorted elements still tile the box and the mass rule integrates the rigid
    // motions' products exactly: mass, first and second moments to round-off.
    EXPECT_NEAR(m(0, 0), mass, 1e-12 * mass);
    EXPECT_NEAR((m - expected).norm(), 0.0, 1e-12 * expected.norm());
}

TEST(RigidTie, RefusesClampedOrCollinearNodes) {
    const Tet10Mesh mesh = testing::distorted_box_mesh(2, 2, 2);
    const std::vector<Index> end = nodes_at(mesh, 0, -0.5);
    const DofMap dofs(mesh.node_count(), end);
    EXPECT_THROW((void)make_rigid_tie(mesh, dofs, end, Vec3::Zero()), InputError);
    std::vector<Index> edge;
    for (const Index n : nodes_at(mesh, 0, 0.5)) {
        if (std::abs(mesh.nodes(1, n) - 0.4) < 1e-9 && std::abs(mesh.nodes(2, n) - 0.3) < 1e-9) {
            continue;
        }
        if (std::abs(mesh.nodes(2, n) - 0.3) < 1e-9) {
            edge.push_back(n);  // the line x = 0.5, z = 0.3
        }
    }
    ASSERT_GE(edge.size(), 2u);
    EXPECT_THROW((void)make_rigid_tie(mesh, dofs, edge, Vec3::Zero()), InputError);
}

}  // namespace
}  // namespace pdamp
