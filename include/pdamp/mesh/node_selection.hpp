#pragma once
// Picking nodes of a face by position: the coupling patches are the bottom-face nodes under
// the container's footprint and the top-face nodes around the impact point.
//
//     auto footprint = PlanarRegion::rectangle({0.0, 0.0}, 0.06, 0.06);
//     std::vector<Index> patch = select_nodes(mesh, "bottom", footprint);
//     std::vector<Index> impact = select_nodes(mesh, "top", PlanarRegion::circle({0, 0}, 0.004));

#include <functional>
#include <string_view>
#include <vector>

#include "pdamp/mesh/tet10_mesh.hpp"

namespace pdamp {

/// A rectangle (axis-aligned) or a disc in the x-y plane.
struct PlanarRegion {
    enum class Shape { rectangle, circle };
    Shape shape = Shape::rectangle;
    Vec2 centre = Vec2::Zero();
    Real length = 0.0;  ///< rectangle, along x
    Real width = 0.0;   ///< rectangle, along y
    Real radius = 0.0;  ///< circle

    [[nodiscard]] static PlanarRegion rectangle(const Vec2& centre, Real length, Real width);
    [[nodiscard]] static PlanarRegion circle(const Vec2& centre, Real radius);

    /// Whether (x, y) lies inside or on the boundary, the boundary widened by `tolerance` (so
    /// nodes exactly on the outline are in despite round-off).
    [[nodiscard]] bool contains(const Vec2& point, Real tolerance) const;
};

/// The nodes of `candidates` for which predicate(node index, coordinates) holds, ascending.
[[nodiscard]] std::vector<Index> select_nodes(
    const Tet10Mesh& mesh, const std::vector<Index>& candidates,
    const std::function<bool(Index, const Vec3&)>& predicate);

/// The nodes of the named set (say "bottom") whose (x, y) lie in the region, the outline
/// widened by 1e-9 of the region's size. RunError when the set is missing.
[[nodiscard]] std::vector<Index> select_nodes(const Tet10Mesh& mesh, std::string_view set_name,
                                              const PlanarRegion& region);

/// The node of the named set nearest to `point` (3D distance).
[[nodiscard]] Index nearest_node(const Tet10Mesh& mesh, std::string_view set_name,
                                 const Vec3& point);

}  // namespace pdamp
