#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "fem_test_meshes.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/interface_operators.hpp"
#include "pdamp/fem/surface_weights.hpp"

namespace pdamp {
namespace {

// A graded 0.4 m x 0.3 m plate, clamped, so the patch sits on an irregular node layout.
struct Fixture {
    Tet10Mesh mesh = make_plate_mesh(PlateMeshSpec{0.4, 0.3, 0.005, 10, 8, 2, 0.5, 0.4});
    DofMap dofs{mesh.node_count(), mesh.node_set("clamped")};

    // A free-DOF field from a function of the node position.
    template <class F>
    VecX field(F f) const {
        VecX u = VecX::Zero(dofs.free_dof_count());
        for (Index n = 0; n < mesh.node_count(); ++n) {
            const Vec3 v = f(Vec3(mesh.nodes.col(n)));
            for (int c = 0; c < 3; ++c) {
                if (dofs.free_dof(n, c) >= 0) {
                    u[dofs.free_dof(n, c)] = v[c];
                }
            }
        }
        return u;
    }
};

TEST(SurfaceWeights, PositiveAndSumToTheFaceArea) {
    const Fixture fx;
    const VecX top = face_node_areas(fx.mesh, "top");
    EXPECT_NEAR(top.sum(), 0.4 * 0.3, 1e-14);
    for (const Index n : fx.mesh.node_set("top")) {
        EXPECT_GT(top[n], 0.0);
    }
    for (const Index n : fx.mesh.node_set("bottom")) {
        EXPECT_EQ(top[n], 0.0);
    }
}

TEST(RigidPatch, ReproducesRigidMotionAndSpreadsAnEquivalentWrench) {
    const Fixture fx;
    const auto region = PlanarRegion::rectangle({0.02, -0.01}, 0.1, 0.08);
    const RigidPatch patch = make_rigid_patch(fx.mesh, fx.dofs, "bottom", region);
    ASSERT_GT(patch.nodes.size(), 9u);
    EXPECT_NEAR(patch.weights.sum(), 1.0, 1e-14);
    EXPECT_GT(patch.weights.minCoeff(), 0.0);
    EXPECT_NEAR(patch.reference_point.z(), -0.0025, 1e-15);
    const Vec3 c = patch.reference_point;
    const Vec3 t(1e-4, -2e-4, 3e-4);
    const Vec3 theta(2e-3, -1e-3, 5e-4);
    const VecX u = fx.field([&](const Vec3& x) -> Vec3 { return t + theta.cross(x - c); });
    Vec6 expected;
    expected << t, theta;
    EXPECT_LT((patch.operator_matrix * u - expected).norm(), 1e-12 * expected.norm());

    Vec6 wrench;
    wrench << 3.0, -2.0, 10.0, 0.4, -0.3, 0.2;
    const VecX f = patch.operator_matrix.transpose() * wrench;
    const MatX f_full = fx.dofs.expand(f);
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    for (Index n = 0; n < fx.mesh.node_count(); ++n) {
        const Vec3 fn = f_full.block<3, 1>(3 * n, 0);
        force += fn;
        moment += (Vec3(fx.mesh.nodes.col(n)) - c).cross(fn);
        if (fn.norm() > 0.0) {
            EXPECT_TRUE(region.contains(fx.mesh.nodes.col(n).head<2>(), 1e-9));
        }
    }
    EXPECT_LT((force - wrench.head<3>()).norm(), 1e-12 * wrench.norm());
    EXPECT_LT((moment - wrench.tail<3>()).norm(), 1e-12 * wrench.norm());
}

TEST(RigidPatch, CircularFootprintAndTooSmallPatches) {
    const Fixture fx;
    const RigidPatch patch =
        make_rigid_patch(fx.mesh, fx.dofs, "bottom", PlanarRegion::circle({0.0, 0.0}, 0.04));
    for (const Index n : patch.nodes) {
        EXPECT_LE(fx.mesh.nodes.col(n).head<2>().norm(), 0.04 + 1e-9);
    }
    // Weighted centroid of a symmetric patch on a symmetric mesh: the centre.
    EXPECT_LT(patch.reference_point.head<2>().norm(), 1e-14);
    EXPECT_THROW(
        (void)make_rigid_patch(fx.mesh, fx.dofs, "bottom", PlanarRegion::circle({0.0, 0.0}, 1e-5)),
        InputError);
    EXPECT_THROW((void)make_mean_patch(fx.mesh, fx.dofs, "top",
                                       PlanarRegion::circle({0.0011, 0.0013}, 1e-5)),
                 InputError);
}

TEST(MeanPatch, UniformFieldAndSpreadForce) {
    const Fixture fx;
    const MeanPatch patch =
        make_mean_patch(fx.mesh, fx.dofs, "top", PlanarRegion::circle({0.01, 0.0}, 0.03));
    ASSERT_GT(patch.nodes.size(), 3u);
    const Vec3 a(1.0, -2.0, 0.5);
    const VecX u = fx.field([&](const Vec3&) -> Vec3 { return a; });
    EXPECT_LT((patch.operator_matrix * u - a).norm(), 1e-14);
    // A linear field's weighted mean is its value at the weighted centroid.
    const VecX lin =
        fx.field([](const Vec3& x) -> Vec3 { return Vec3(x.x(), x.y(), x.x() + 2 * x.y()); });
    const Vec3 at_centroid(patch.centroid.x(), patch.centroid.y(),
                           patch.centroid.x() + 2 * patch.centroid.y());
    EXPECT_LT((patch.operator_matrix * lin - at_centroid).norm(), 1e-14);
    const VecX f = patch.operator_matrix.transpose() * Vec3(0.0, 0.0, -5.0);
    EXPECT_NEAR(f.sum(), -5.0, 1e-13);
}

TEST(PointSensor, InterpolatesQuadraticFieldsExactly) {
    const Fixture fx;
    const auto q = [](const Vec3& x) -> Vec3 {
        return Vec3(x.x() * x.y(), 3 * x.x() * x.x() - x.y(), 2 * x.y() * x.y() + x.x() + 1.0);
    };
    const VecX u = fx.field(q);
    for (const Vec2& p : {Vec2(0.0, 0.0), Vec2(0.0123, -0.031), Vec2(-0.15, 0.11)}) {
        const SpMat s = point_sensor(fx.mesh, fx.dofs, "top", p);
        ASSERT_EQ(s.rows(), 3);
        EXPECT_LT((s * u - q(Vec3(p.x(), p.y(), 0.0025))).norm(), 1e-14) << p.transpose();
    }
    // At a node the sensor reads that node alone.
    const SpMat centre = point_sensor(fx.mesh, fx.dofs, "top", Vec2(0.0, 0.0));
    EXPECT_EQ(centre.nonZeros(), 3);
    EXPECT_THROW((void)point_sensor(fx.mesh, fx.dofs, "top", Vec2(0.3, 0.0)), InputError);
}

// Reference inertia of a shell from a fine midpoint-rule sampling of its surface.
Mat3 sampled_inertia(const std::vector<std::pair<Vec3, Real>>& points, Real mass) {
    Real area = 0.0;
    for (const auto& p : points) {
        area += p.second;
    }
    Mat3 j = Mat3::Zero();
    for (const auto& [x, a] : points) {
        j += mass * a / area * (x.squaredNorm() * Mat3::Identity() - x * x.transpose());
    }
    return j;
}

TEST(RigidBody, ShellInertiasMatchSampledSurfaces) {
    const Real m = 0.2;
    // Cube: the closed cubic shell's I = 5/18 m a^2.
    const RigidBodyInertia cube = box_shell_inertia(m, Vec3::Zero(), 0.1, 0.1, 0.1);
    EXPECT_NEAR(cube.inertia(0, 0), 5.0 / 18.0 * m * 0.01, 1e-15);

    const Vec3 size(0.08, 0.06, 0.02);
    std::vector<std::pair<Vec3, Real>> points;
    const int n = 120;
    for (int k = 0; k < 3; ++k) {
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        for (const Real side : {-0.5, 0.5}) {
            for (int a = 0; a < n; ++a) {
                for (int b = 0; b < n; ++b) {
                    Vec3 x;
                    x[k] = side * size[k];
                    x[i] = ((a + 0.5) / n - 0.5) * size[i];
                    x[j] = ((b + 0.5) / n - 0.5) * size[j];
                    points.emplace_back(x, size[i] * size[j] / (n * n));
                }
            }
        }
    }
    const RigidBodyInertia box =
        box_shell_inertia(m, Vec3(0.0, 0.0, -0.0125), size.x(), size.y(), size.z());
    EXPECT_LT((box.inertia - sampled_inertia(points, m)).norm(), 1e-4 * box.inertia.norm());
    EXPECT_EQ(box.centre_of_mass, Vec3(0.0, 0.0, -0.0125));

    const Real r = 0.04, h = 0.02;
    points.clear();
    for (int a = 0; a < 4 * n; ++a) {
        const Real phi = 2 * pi * (a + 0.5) / (4 * n);
        for (int b = 0; b < n; ++b) {
            points.emplace_back(
                Vec3(r * std::cos(phi), r * std::sin(phi), ((b + 0.5) / n - 0.5) * h),
                2 * pi * r * h / (4 * n * n));
        }
        for (int b = 0; b < n; ++b) {
            const Real rb = r * (b + 0.5) / n;
            for (const Real side : {-0.5, 0.5}) {
                points.emplace_back(Vec3(rb * std::cos(phi), rb * std::sin(phi), side * h),
                                    2 * pi * rb * (r / n) / (4 * n));
            }
        }
    }
    const RigidBodyInertia cyl = cylinder_shell_inertia(m, Vec3::Zero(), 2 * r, h);
    EXPECT_LT((cyl.inertia - sampled_inertia(points, m)).norm(), 1e-4 * cyl.inertia.norm());
}

// The 6 x 6 matrix equals the kinetic energy form of a cloud of point masses directly.
TEST(RigidBody, MassMatrixAboutAnOffsetPoint) {
    const std::vector<std::pair<Vec3, Real>> masses{{Vec3(0.01, 0.02, -0.03), 0.1},
                                                    {Vec3(-0.02, 0.01, -0.02), 0.2},
                                                    {Vec3(0.03, -0.01, -0.01), 0.15},
                                                    {Vec3(0.0, 0.0, -0.04), 0.05}};
    RigidBodyInertia body;
    for (const auto& [x, m] : masses) {
        body.mass += m;
        body.centre_of_mass += m * x;
    }
    body.centre_of_mass /= body.mass;
    for (const auto& [x, m] : masses) {
        const Vec3 r = x - body.centre_of_mass;
        body.inertia += m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
    }
    const Vec3 p(0.005, -0.002, 0.0);
    Mat6 direct = Mat6::Zero();
    for (const auto& [x, m] : masses) {
        // Velocity of the point: t' + theta' x r = [I, -[r]x] q'.
        Eigen::Matrix<Real, 3, 6> g;
        const Vec3 r = x - p;
        Mat3 rx;
        rx << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
        g << Mat3::Identity(), -rx;
        direct += m * g.transpose() * g;
    }
    EXPECT_LT((rigid_body_mass_matrix(body, p) - direct).norm(), 1e-14 * direct.norm());
}

TEST(RigidBody, ContainerMassAddsToThePlate) {
    const Tet10Mesh mesh = make_plate_mesh(PlateMeshSpec{0.4, 0.3, 0.005, 10, 8, 2, 0.5, 0.4});
    const DofMap all(mesh.node_count(), {});
    const Real rho = 1190.0;
    const SpMat m = assemble_mass(mesh, rho, all);
    const RigidPatch patch =
        make_rigid_patch(mesh, all, "bottom", PlanarRegion::rectangle({0.0, 0.0}, 0.08, 0.06));
    const Vec3 com = patch.reference_point - Vec3(0.0, 0.0, 0.012);
    const RigidBodyInertia body = box_shell_inertia(0.3, com, 0.08, 0.06, 0.024);
    const Mat6 mc = rigid_body_mass_matrix(body, patch.reference_point);
    const SpMat total = add_rigid_body_mass(m, patch.operator_matrix, mc);
    EXPECT_LT((total - SpMat(total.transpose())).norm(), 1e-14 * total.norm());
    const Real plate = rho * 0.4 * 0.3 * 0.005;
    for (int c = 0; c < 3; ++c) {
        VecX u = VecX::Zero(all.free_dof_count());
        for (Index n = 0; n < mesh.node_count(); ++n) {
            u[all.free_dof(n, c)] = 1.0;
        }
        EXPECT_NEAR(u.dot(total * u), plate + 0.3, 1e-12 * plate);
    }
    // A rotation about the patch's vertical axis: the added energy is the container's J_zz.
    VecX u(all.free_dof_count());
    for (Index n = 0; n < mesh.node_count(); ++n) {
        u.segment<3>(3 * n) = Vec3::UnitZ().cross(Vec3(mesh.nodes.col(n)) - patch.reference_point);
    }
    EXPECT_NEAR(u.dot(total * u) - u.dot(m * u), mc(5, 5), 1e-12 * mc(5, 5));
    EXPECT_NEAR(mc(5, 5), body.inertia(2, 2), 1e-15);
}

}  // namespace
}  // namespace pdamp
