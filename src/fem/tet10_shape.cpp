#include "pdamp/fem/tet10_shape.hpp"

#include "pdamp/mesh/tet10_mesh.hpp"

namespace pdamp {

Tet10Values tet10_shape(const Vec3& xi) {
    const std::array<Real, 4> l{1.0 - xi.sum(), xi[0], xi[1], xi[2]};
    Tet10Values n;
    for (int i = 0; i < 4; ++i) {
        n[i] = l[static_cast<std::size_t>(i)] * (2.0 * l[static_cast<std::size_t>(i)] - 1.0);
    }
    for (int m = 0; m < 6; ++m) {
        const auto& edge = tet10_edges[static_cast<std::size_t>(m)];
        n[4 + m] =
            4.0 * l[static_cast<std::size_t>(edge[0])] * l[static_cast<std::size_t>(edge[1])];
    }
    return n;
}

Tet10Gradients tet10_shape_gradients(const Vec3& xi) {
    const std::array<Real, 4> l{1.0 - xi.sum(), xi[0], xi[1], xi[2]};
    // dL_i / d(xi, eta, zeta)
    const std::array<Vec3, 4> dl{Vec3(-1.0, -1.0, -1.0), Vec3(1.0, 0.0, 0.0), Vec3(0.0, 1.0, 0.0),
                                 Vec3(0.0, 0.0, 1.0)};
    Tet10Gradients g;
    for (std::size_t i = 0; i < 4; ++i) {
        g.row(static_cast<Index>(i)) = ((4.0 * l[i] - 1.0) * dl[i]).transpose();
    }
    for (std::size_t m = 0; m < 6; ++m) {
        const auto i = static_cast<std::size_t>(tet10_edges[m][0]);
        const auto j = static_cast<std::size_t>(tet10_edges[m][1]);
        g.row(static_cast<Index>(4 + m)) = (4.0 * (l[i] * dl[j] + l[j] * dl[i])).transpose();
    }
    return g;
}

}  // namespace pdamp
