#include "pdamp/mesh/node_selection.hpp"

#include <algorithm>
#include <limits>

namespace pdamp {

PlanarRegion PlanarRegion::rectangle(const Vec2& centre, Real length, Real width) {
    PlanarRegion r;
    r.shape = Shape::rectangle;
    r.centre = centre;
    r.length = length;
    r.width = width;
    return r;
}

PlanarRegion PlanarRegion::circle(const Vec2& centre, Real radius) {
    PlanarRegion r;
    r.shape = Shape::circle;
    r.centre = centre;
    r.radius = radius;
    return r;
}

bool PlanarRegion::contains(const Vec2& point, Real tolerance) const {
    const Vec2 d = point - centre;
    if (shape == Shape::rectangle) {
        return std::abs(d.x()) <= 0.5 * length + tolerance &&
               std::abs(d.y()) <= 0.5 * width + tolerance;
    }
    return d.norm() <= radius + tolerance;
}

std::vector<Index> select_nodes(const Tet10Mesh& mesh, const std::vector<Index>& candidates,
                                const std::function<bool(Index, const Vec3&)>& predicate) {
    std::vector<Index> selected;
    for (const Index n : candidates) {
        if (predicate(n, mesh.nodes.col(n))) {
            selected.push_back(n);
        }
    }
    std::sort(selected.begin(), selected.end());
    selected.erase(std::unique(selected.begin(), selected.end()), selected.end());
    return selected;
}

std::vector<Index> select_nodes(const Tet10Mesh& mesh, std::string_view set_name,
                                const PlanarRegion& region) {
    const Real size = region.shape == PlanarRegion::Shape::rectangle
                          ? std::max(region.length, region.width)
                          : 2.0 * region.radius;
    const Real tolerance = 1e-9 * std::max(size, Real{1e-3});
    return select_nodes(mesh, mesh.node_set(set_name), [&](Index, const Vec3& x) {
        return region.contains(x.head<2>(), tolerance);
    });
}

Index nearest_node(const Tet10Mesh& mesh, std::string_view set_name, const Vec3& point) {
    Index best = -1;
    Real best_distance = std::numeric_limits<Real>::infinity();
    for (const Index n : mesh.node_set(set_name)) {
        const Real d = (mesh.nodes.col(n) - point).squaredNorm();
        if (d < best_distance) {
            best_distance = d;
            best = n;
        }
    }
    return best;
}

}  // namespace pdamp
