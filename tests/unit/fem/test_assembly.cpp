#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "fem_test_meshes.hpp"
#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/tet10_geometry.hpp"

namespace pdamp {
namespace {

// Reference: the dense sum of element matrices over all DOFs.
MatX dense_assembly(const Tet10Mesh& mesh, bool mass) {
    MatX a = MatX::Zero(3 * mesh.node_count(), 3 * mesh.node_count());
    for (Index e = 0; e < mesh.element_count(); ++e) {
        const Tet10Coordinates x = mesh.element_coordinates(e);
        const Tet10Matrix k = mass ? tet10_mass(x, testing::acrylic_like.density)
                                   : tet10_stiffness(x, testing::acrylic_like);
        for (int i = 0; i < 30; ++i) {
            for (int j = 0; j < 30; ++j) {
                a(3 * mesh.elements(i / 3, e) + i % 3, 3 * mesh.elements(j / 3, e) + j % 3) +=
                    k(i, j);
            }
        }
    }
    return a;
}

TEST(DofMap, EliminatesClampedNodes) {
    const DofMap dofs(5, {3, 1, 3});
    EXPECT_EQ(dofs.full_dof_count(), 15);
    EXPECT_EQ(dofs.free_dof_count(), 9);
    EXPECT_EQ(dofs.free_dof(0, 2), 2);
    EXPECT_EQ(dofs.free_dof(1, 0), -1);
    EXPECT_EQ(dofs.free_dof(2, 0), 3);
    EXPECT_EQ(dofs.free_dof(4, 2), 8);
    EXPECT_TRUE(dofs.is_clamped(3));
    EXPECT_FALSE(dofs.is_clamped(4));
    const VecX free = VecX::LinSpaced(9, 1.0, 9.0);
    const MatX full = dofs.expand(free);
    EXPECT_EQ(full(3, 0), 0.0);
    EXPECT_EQ(full(6, 0), 4.0);
    EXPECT_EQ(dofs.restrict_to_free(full), MatX(free));
}

TEST(Assembly, MatchesDenseAssemblyAndEliminatesClampedDofs) {
    const Tet10Mesh mesh = testing::distorted_box_mesh(2, 2, 1);
    const MatX k_dense = dense_assembly(mesh, false);
    const MatX m_dense = dense_assembly(mesh, true);

    const DofMap all(mesh.node_count(), {});
    const PlateMatrices full = assemble_stiffness_and_mass(mesh, testing::acrylic_like, all);
    EXPECT_LT((MatX(full.stiffness) - k_dense).norm(), 1e-13 * k_dense.norm());
    EXPECT_LT((MatX(full.mass) - m_dense).norm(), 1e-13 * m_dense.norm());

    const DofMap clamped(mesh.node_count(), mesh.node_set("clamped"));
    ASSERT_LT(clamped.free_dof_count(), all.free_dof_count());
    const SpMat k = assemble_stiffness(mesh, testing::acrylic_like, clamped);
    const SpMat m = assemble_mass(mesh, testing::acrylic_like.density, clamped);
    const auto n = clamped.free_dof_count();
    ASSERT_EQ(k.rows(), n);
    MatX k_ref(n, n), m_ref(n, n);
    for (Index i = 0; i < n; ++i) {
        for (Index j = 0; j < n; ++j) {
            k_ref(i, j) = k_dense(clamped.free_to_full()[i], clamped.free_to_full()[j]);
            m_ref(i, j) = m_dense(clamped.free_to_full()[i], clamped.free_to_full()[j]);
        }
    }
    EXPECT_LT((MatX(k) - k_ref).norm(), 1e-13 * k_ref.norm());
    EXPECT_LT((MatX(m) - m_ref).norm(), 1e-13 * m_ref.norm());
    EXPECT_LT((k - SpMat(k.transpose())).norm(), 1e-14 * k.norm());
    EXPECT_LT((m - SpMat(m.transpose())).norm(), 1e-14 * m.norm());

    const PlateMatrices upper =
        assemble_stiffness_and_mass(mesh, testing::acrylic_like, clamped, MatrixStorage::upper);
    EXPECT_LT((MatX(upper.stiffness) - MatX(k_ref.triangularView<Eigen::Upper>())).norm(),
              1e-13 * k_ref.norm());
    EXPECT_LT((MatX(upper.mass) - MatX(m_ref.triangularView<Eigen::Upper>())).norm(),
              1e-13 * m_ref.norm());
    const VecX v = VecX::LinSpaced(n, -1.0, 2.0);
    EXPECT_LT((upper.stiffness.selfadjointView<Eigen::Upper>() * v - k * v).norm(),
              1e-12 * (k * v).norm());
}

TEST(Assembly, UnconstrainedMeshHasSixRigidModes) {
    const Tet10Mesh mesh = testing::distorted_box_mesh(2, 1, 1, 11);
    const DofMap all(mesh.node_count(), {});
    const SpMat k = assemble_stiffness(mesh, testing::acrylic_like, all);
    const MatX r = testing::rigid_modes(mesh.nodes);
    EXPECT_LT((k * r).norm(), 1e-12 * k.norm() * r.norm());
    const VecX eig = Eigen::SelfAdjointEigenSolver<MatX>(MatX(k)).eigenvalues();
    const Real largest = eig[eig.size() - 1];
    EXPECT_LT(std::abs(eig[5]), 1e-12 * largest);
    EXPECT_GT(eig[6], 1e-6 * largest);
}

TEST(Assembly, TotalMassBodyForceAndVolumeOfAGradedPlate) {
    const PlateMeshSpec spec{0.4, 0.3, 0.005, 8, 6, 2, 0.5, 0.3};
    const Tet10Mesh mesh = make_plate_mesh(spec);
    const Real volume = 0.4 * 0.3 * 0.005;
    EXPECT_NEAR(mesh_volume(mesh), volume, 1e-14);
    for (Index e = 0; e < mesh.element_count(); ++e) {
        ASSERT_NEAR(min_jacobian_ratio(mesh.element_coordinates(e)), 1.0, 1e-9);
    }
    const DofMap all(mesh.node_count(), {});
    const Real rho = testing::acrylic_like.density;
    const SpMat m = assemble_mass(mesh, rho, all);
    for (int c = 0; c < 3; ++c) {
        VecX u = VecX::Zero(all.free_dof_count());
        for (Index n = 0; n < mesh.node_count(); ++n) {
            u[all.free_dof(n, c)] = 1.0;
        }
        EXPECT_NEAR(u.dot(m * u), rho * volume, 1e-12 * rho * volume);
    }
    const VecX f = assemble_body_force(mesh, rho, Vec3(0.0, 0.0, -9.81), all);
    EXPECT_NEAR(f(Eigen::seq(2, Eigen::last, 3)).sum(), -9.81 * rho * volume, 1e-12 * rho * volume);
    EXPECT_NEAR(f(Eigen::seq(0, Eigen::last, 3)).sum(), 0.0, 1e-15);
    const VecX p = assemble_face_traction(mesh, "top", Vec3(0.0, 0.0, -100.0), all);
    EXPECT_NEAR(p.sum(), -100.0 * 0.4 * 0.3, 1e-12);
}

// A constant stress state on a distorted mesh: K u (u linear) vanishes at interior nodes and
// equals the consistent traction loads sigma n on the boundary.
TEST(Assembly, PatchTestOnADistortedMesh) {
    const Tet10Mesh mesh = testing::distorted_box_mesh(3, 2, 2, 3);
    const DofMap all(mesh.node_count(), {});
    const SpMat k = assemble_stiffness(mesh, testing::acrylic_like, all);
    Mat3 grad;
    grad << 2e-3, -1e-4, 3e-4, 4e-4, 1e-3, -2e-4, 1e-4, 6e-4, -1.5e-3;
    VecX u(all.free_dof_count());
    for (Index n = 0; n < mesh.node_count(); ++n) {
        u.segment<3>(3 * n) = grad * mesh.nodes.col(n);
    }
    const Mat3 strain = 0.5 * (grad + grad.transpose());
    const Real lambda = 3.2e9 * 0.35 / (1.35 * 0.3);
    const Real mu = 3.2e9 / 2.7;
    const Mat3 sigma = lambda * strain.trace() * Mat3::Identity() + 2 * mu * strain;
    // The plate frame is a box [-0.5, 0.5] x [-0.4, 0.4] x [-0.3, 0.3]: traction per face set.
    VecX f = VecX::Zero(all.free_dof_count());
    Tet10Mesh faces = mesh;
    const Vec3 half(0.5, 0.4, 0.3);
    for (int d = 0; d < 3; ++d) {
        for (const Real side : {-1.0, 1.0}) {
            std::vector<Index> set;
            for (Index n = 0; n < mesh.node_count(); ++n) {
                if (std::abs(mesh.nodes(d, n) - side * half[d]) < 1e-12) {
                    set.push_back(n);
                }
            }
            faces.node_sets["face"] = set;
            Vec3 normal = Vec3::Zero();
            normal[d] = side;
            f += assemble_face_traction(faces, "face", sigma * normal, all);
        }
    }
    EXPECT_LT((k * u - f).norm(), 1e-10 * f.norm());
    const Real energy = 0.5 * u.dot(k * u);
    const Real exact = 0.5 * 1.0 * 0.8 * 0.6 * (sigma.cwiseProduct(strain)).sum();
    EXPECT_NEAR(energy, exact, 1e-11 * exact);
}

}  // namespace
}  // namespace pdamp
