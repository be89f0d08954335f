#pragma once
// Small meshes and fields shared by the fem tests.

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "pdamp/fem/tet10_element.hpp"
#include "pdamp/mesh/structured_plate.hpp"
#include "pdamp/mesh/tet10_mesh.hpp"

namespace pdamp::testing {

inline const ElasticMaterial acrylic_like{3.2e9, 0.35, 1190.0};

/// A structured box mesh whose interior vertices are moved at random (by up to a quarter of a
/// box), the mid-edge nodes put back at the edge midpoints: distorted straight-sided elements.
inline Tet10Mesh distorted_box_mesh(int nx, int ny, int nz, unsigned seed = 7) {
    Tet10Mesh mesh = make_plate_mesh(PlateMeshSpec{1.0, 0.8, 0.6, nx, ny, nz, 0.0, 0.0});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> jitter(-0.25, 0.25);
    const Vec3 box(1.0 / nx, 0.8 / ny, 0.6 / nz);
    const Vec3 half(0.5, 0.4, 0.3);
    std::vector<bool> is_vertex(static_cast<std::size_t>(mesh.node_count()), false);
    for (Index e = 0; e < mesh.element_count(); ++e) {
        for (int a = 0; a < 4; ++a) {
            is_vertex[static_cast<std::size_t>(mesh.elements(a, e))] = true;
        }
    }
    for (Index n = 0; n < mesh.node_count(); ++n) {
        if (!is_vertex[static_cast<std::size_t>(n)]) {
            continue;
        }
        for (int d = 0; d < 3; ++d) {
            if (std::abs(std::abs(mesh.nodes(d, n)) - half[d]) > 1e-12) {
                mesh.nodes(d, n) += jitter(rng) * box[d];
            }
        }
    }
    for (Index e = 0; e < mesh.element_count(); ++e) {
        for (int m = 0; m < 6; ++m) {
            mesh.nodes.col(mesh.elements(4 + m, e)) =
                0.5 * (mesh.nodes.col(mesh.elements(tet10_edges[m][0], e)) +
                       mesh.nodes.col(mesh.elements(tet10_edges[m][1], e)));
        }
    }
    return mesh;
}

/// The six rigid-body modes (3 translations, 3 rotations about the origin) at the given
/// points, one column each, node-major DOFs.
inline MatX rigid_modes(const Eigen::Ref<const NodeCoordinates>& x) {
    MatX r = MatX::Zero(3 * x.cols(), 6);
    for (Index n = 0; n < x.cols(); ++n) {
        for (int k = 0; k < 3; ++k) {
            r(3 * n + k, k) = 1.0;
            Vec3 axis = Vec3::Zero();
            axis[k] = 1.0;
            r.block<3, 1>(3 * n, 3 + k) = axis.cross(Vec3(x.col(n)));
        }
    }
    return r;
}

}  // namespace pdamp::testing
