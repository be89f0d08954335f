#include "pdamp/fem/tet10_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "pdamp/fem/tet10_shape.hpp"
#include "pdamp/fem/tet_quadrature.hpp"
#include "pdamp/mesh/topology.hpp"

namespace pdamp {

Real tet10_volume(const Tet10Coordinates& x) {
    const auto& rule = tet_rule_degree5();
    Real volume = 0.0;
    for (std::size_t q = 0; q < rule.size; ++q) {
        volume += rule.weights[q] * (x * tet10_shape_gradients(rule.points[q])).determinant();
    }
    return volume;
}

Real mesh_volume(const Tet10Mesh& mesh) {
    Real volume = 0.0;
    for (Index e = 0; e < mesh.element_count(); ++e) {
        volume += tet10_volume(mesh.element_coordinates(e));
    }
    return volume;
}

Real min_jacobian_ratio(const Tet10Coordinates& x) {
    static const std::array<Vec3, 10> node_points{
        Vec3(0, 0, 0),     Vec3(1, 0, 0),   Vec3(0, 1, 0),   Vec3(0, 0, 1),     Vec3(0.5, 0, 0),
        Vec3(0.5, 0.5, 0), Vec3(0, 0.5, 0), Vec3(0, 0, 0.5), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)};
    const Real reference = std::abs(6.0 * vertex_volume(x));
    Real ratio = std::numeric_limits<Real>::infinity();
    const auto visit = [&](const Vec3& xi) {
        ratio = std::min(ratio, (x * tet10_shape_gradients(xi)).determinant() / reference);
    };
    for (const Vec3& xi : node_points) {
        visit(xi);
    }
    for (const Vec3& xi : tet_rule_degree5().points) {
        visit(xi);
    }
    return ratio;
}

}  // namespace pdamp
