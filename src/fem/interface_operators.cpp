#include "pdamp/fem/interface_operators.hpp"

#include <cmath>
#include <string>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/fem/surface_weights.hpp"
#include "pdamp/mesh/topology.hpp"

namespace pdamp {
namespace {

Mat3 cross_matrix(const Vec3& r) {
    Mat3 m;
    m << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
    return m;
}

std::string describe(const PlanarRegion& region) {
    const std::string at = " at (" + std::to_string(region.centre.x()) + ", " +
                           std::to_string(region.centre.y()) + ")";
    if (region.shape == PlanarRegion::Shape::circle) {
        return "the circle of radius " + std::to_string(region.radius) + " m" + at;
    }
    return "the " + std::to_string(region.length) + " m x " + std::to_string(region.width) +
           " m rectangle" + at;
}

// The patch nodes and their normalised tributary-area weights.
void weighted_nodes(const Tet10Mesh& mesh, std::string_view face_set, const PlanarRegion& region,
                    std::vector<Index>& nodes, VecX& weights) {
    const VecX areas = face_node_areas(mesh, face_set);
    nodes.clear();
    for (const Index n : select_nodes(mesh, face_set, region)) {
        if (areas[n] > 0.0) {
            nodes.push_back(n);
        }
    }
    if (nodes.empty()) {
        throw InputError("no node of the mesh's '" + std::string(face_set) + "' face lies in " +
                         describe(region) + ": enlarge the patch or refine the mesh");
    }
    weights.resize(static_cast<Index>(nodes.size()));
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        weights[static_cast<Index>(i)] = areas[nodes[i]];
    }
    weights /= weights.sum();
}

}  // namespace

RigidPatch make_rigid_patch(const Tet10Mesh& mesh, const DofMap& dofs, std::string_view face_set,
                            const PlanarRegion& region) {
    RigidPatch patch;
    weighted_nodes(mesh, face_set, region, patch.nodes, patch.weights);
    Vec3 c = Vec3::Zero();
    for (std::size_t i = 0; i < patch.nodes.size(); ++i) {
        c += patch.weights[static_cast<Index>(i)] * mesh.nodes.col(patch.nodes[i]);
    }
    patch.reference_point = c;
    Mat3 j = Mat3::Zero();
    for (std::size_t i = 0; i < patch.nodes.size(); ++i) {
        const Vec3 r = mesh.nodes.col(patch.nodes[i]) - c;
        j += patch.weights[static_cast<Index>(i)] *
             (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
    }
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(j);
    if (eigen.eigenvalues().minCoeff() <= 1e-10 * eigen.eigenvalues().maxCoeff()) {
        throw InputError("the nodes of the '" + std::string(face_set) + "' face in " +
                         describe(region) + " (" + std::to_string(patch.nodes.size()) +
                         ") are collinear: the patch's rotation is undetermined; enlarge it");
    }
    const Mat3 j_inv = j.inverse();
    std::vector<Triplet> entries;
    for (std::size_t i = 0; i < patch.nodes.size(); ++i) {
        const Real w = patch.weights[static_cast<Index>(i)];
        const Mat3 rotation_rows = w * j_inv * cross_matrix(mesh.nodes.col(patch.nodes[i]) - c);
        for (int col = 0; col < 3; ++col) {
            const int d = dofs.free_dof(patch.nodes[i], col);
            if (d < 0) {
                continue;
            }
            entries.emplace_back(col, d, w);
            for (int row = 0; row < 3; ++row) {
                entries.emplace_back(3 + row, d, rotation_rows(row, col));
            }
        }
    }
    patch.operator_matrix.resize(6, static_cast<int>(dofs.free_dof_count()));
    patch.operator_matrix.setFromTriplets(entries.begin(), entries.end());
    return patch;
}

MeanPatch make_mean_patch(const Tet10Mesh& mesh, const DofMap& dofs, std::string_view face_set,
                          const PlanarRegion& region) {
    MeanPatch patch;
    weighted_nodes(mesh, face_set, region, patch.nodes, patch.weights);
    std::vector<Triplet> entries;
    for (std::size_t i = 0; i < patch.nodes.size(); ++i) {
        const Real w = patch.weights[static_cast<Index>(i)];
        patch.centroid += w * mesh.nodes.col(patch.nodes[i]);
        for (int c = 0; c < 3; ++c) {
            const int d = dofs.free_dof(patch.nodes[i], c);
            if (d >= 0) {
                entries.emplace_back(c, d, w);
            }
        }
    }
    patch.operator_matrix.resize(3, static_cast<int>(dofs.free_dof_count()));
    patch.operator_matrix.setFromTriplets(entries.begin(), entries.end());
    return patch;
}

SpMat point_sensor(const Tet10Mesh& mesh, const DofMap& dofs, std::string_view face_set,
                   const Vec2& point) {
    for (const Tri6& f : boundary_faces_in(mesh, face_set)) {
        // Barycentric coordinates of the point in the projection of the vertex triangle.
        const Vec2 a = mesh.nodes.col(f[0]).head<2>();
        const Vec2 b = mesh.nodes.col(f[1]).head<2>();
        const Vec2 c = mesh.nodes.col(f[2]).head<2>();
        Eigen::Matrix<Real, 2, 2> m;
        m << b - a, c - a;
        const Real det = m.determinant();
        if (std::abs(det) < 1e-300) {
            continue;
        }
        const Vec2 st = m.inverse() * (point - a);
        const std::array<Real, 3> l{1.0 - st.x() - st.y(), st.x(), st.y()};
        constexpr Real tolerance = 1e-10;
        if (l[0] < -tolerance || l[1] < -tolerance || l[2] < -tolerance) {
            continue;
        }
        const std::array<Real, 6> n{l[0] * (2 * l[0] - 1), l[1] * (2 * l[1] - 1),
                                    l[2] * (2 * l[2] - 1), 4 * l[0] * l[1],
                                    4 * l[1] * l[2],       4 * l[2] * l[0]};
        std::vector<Triplet> entries;
        for (std::size_t k = 0; k < 6; ++k) {
            for (int comp = 0; comp < 3; ++comp) {
                const int d = dofs.free_dof(f[k], comp);
                if (d >= 0 && n[k] != 0.0) {
                    entries.emplace_back(comp, d, n[k]);
                }
            }
        }
        SpMat sensor(3, static_cast<int>(dofs.free_dof_count()));
        sensor.setFromTriplets(entries.begin(), entries.end());
        return sensor;
    }
    throw InputError("the sensor point (" + std::to_string(point.x()) + ", " +
                     std::to_string(point.y()) + ") lies outside the mesh's '" +
                     std::string(face_set) + "' face");
}

namespace {

// Second moments sum m x_k^2 of a body part about the body's centre of mass, to inertia.
Mat3 inertia_from_second_moments(const Vec3& s) {
    return Vec3(s.y() + s.z(), s.x() + s.z(), s.x() + s.y()).asDiagonal();
}

}  // namespace

RigidBodyInertia box_shell_inertia(Real mass, const Vec3& centre_of_mass, Real lx, Real ly,
                                   Real lz) {
    const Vec3 size(lx, ly, lz);
    const Real area = 2.0 * (lx * ly + ly * lz + lx * lz);
    Vec3 second = Vec3::Zero();
    // The two faces normal to axis k: mass sigma * (their area), at +-size_k / 2 along k,
    // spread uniformly over the other two axes (second moment a^2 / 12 each).
    for (int k = 0; k < 3; ++k) {
        const int i = (k + 1) % 3;
        const int j = (k + 2) % 3;
        const Real face_mass = 2.0 * mass * size[i] * size[j] / area;
        second[k] += face_mass * 0.25 * size[k] * size[k];
        second[i] += face_mass * size[i] * size[i] / 12.0;
        second[j] += face_mass * size[j] * size[j] / 12.0;
    }
    return {mass, centre_of_mass, inertia_from_second_moments(second)};
}

RigidBodyInertia cylinder_shell_inertia(Real mass, const Vec3& centre_of_mass, Real diameter,
                                        Real height) {
    const Real r = 0.5 * diameter;
    const Real wall_area = 2.0 * pi * r * height;
    const Real caps_area = 2.0 * pi * r * r;
    const Real wall = mass * wall_area / (wall_area + caps_area);
    const Real caps = mass - wall;
    // Wall: sum m x^2 = m r^2 / 2, sum m z^2 = m h^2 / 12. Caps (two discs at z = +-h/2):
    // sum m x^2 = m r^2 / 4, sum m z^2 = m h^2 / 4.
    const Real in_plane = wall * r * r / 2.0 + caps * r * r / 4.0;
    const Vec3 second(in_plane, in_plane,
                      wall * height * height / 12.0 + caps * height * height / 4.0);
    return {mass, centre_of_mass, inertia_from_second_moments(second)};
}

Mat6 rigid_body_mass_matrix(const RigidBodyInertia& body, const Vec3& reference_point) {
    const Vec3 d = body.centre_of_mass - reference_point;
    const Mat3 dx = cross_matrix(d);
    Mat6 m;
    m.topLeftCorner<3, 3>() = body.mass * Mat3::Identity();
    m.topRightCorner<3, 3>() = -body.mass * dx;
    m.bottomLeftCorner<3, 3>() = body.mass * dx;
    m.bottomRightCorner<3, 3>() = body.inertia - body.mass * dx * dx;
    return m;
}

SpMat add_rigid_body_mass(const SpMat& mass, const SpMat& patch_operator, const Mat6& body_mass) {
    const SpMat mc = body_mass.sparseView();
    SpMat added = SpMat(patch_operator.transpose()) * (mc * patch_operator);
    SpMat result = mass + added;
    result.makeCompressed();
    return result;
}

}  // namespace pdamp
