#pragma once
// The container's cavity, in the container (body) frame: origin at the centre of the cavity,
// z along its axis (up when the container hangs level), box faces at x = +-L/2, y = +-W/2,
// z = +-H/2; cylinder wall at r = D/2, floor z = -H/2, lid z = +H/2.
//
//     ContainerGeometry box = ContainerGeometry::box(0.036, 0.036, 0.008);
//     WallHits hits = wall_contacts(box, centre_body, radius);
//
// The cavity is the intersection of half-spaces (box) or of a solid cylinder and two
// half-spaces (cylinder), so it is convex and every wall is concave as seen from inside: a
// sphere whose centre is inside touches each face it overlaps at the foot of the perpendicular
// from its centre, and that point lies on the face itself (not on its plane's extension). One
// contact per overlapped face is therefore the exact closest-feature treatment; a sphere in an
// edge or corner gets two or three face contacts whose normals are the faces' own. (A convex
// edge would need a closest-point-on-edge contact; the inside of a container has none.)

#include <array>
#include <cmath>
#include <cstdint>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/types.hpp"

namespace pdamp {

struct ContainerGeometry {
    ContainerShape shape = ContainerShape::box;
    Real length = 0.0;    ///< box, inner, x
    Real width = 0.0;     ///< box, inner, y
    Real diameter = 0.0;  ///< cylinder, inner
    Real height = 0.0;    ///< inner, z

    [[nodiscard]] static ContainerGeometry box(Real inner_length, Real inner_width,
                                               Real inner_height);
    [[nodiscard]] static ContainerGeometry cylinder(Real inner_diameter, Real inner_height);
    /// From a case's container; InputError for a non-positive size.
    [[nodiscard]] static ContainerGeometry from_config(const ContainerConfig& config);

    /// Number of wall features: 6 faces (-x, +x, -y, +y, -z, +z) for a box; wall, floor, lid for
    /// a cylinder.
    [[nodiscard]] int feature_count() const { return shape == ContainerShape::box ? 6 : 3; }

    [[nodiscard]] Real volume() const;

    /// Whether a sphere of this radius centred at `centre_body` lies inside the cavity with at
    /// least `clearance` to every wall.
    [[nodiscard]] bool contains(const Vec3& centre_body, Real radius, Real clearance = 0.0) const;
};

/// One overlap of a sphere with a wall feature, container frame.
struct WallHit {
    std::int32_t feature;  ///< 0..feature_count()-1
    Real overlap;          ///< radius - distance from the centre to the wall, > 0
    Vec3 normal;           ///< unit, from the wall into the cavity (towards the centre)
    Vec3 point;            ///< the wall point closest to the centre
};

struct WallHits {
    std::array<WallHit, 6> hit;
    int count = 0;
};

/// Every wall feature the sphere overlaps (overlap > 0). Inline: the DEM calls it per particle
/// and per step.
[[nodiscard]] inline WallHits wall_contacts(const ContainerGeometry& g, const Vec3& c,
                                            Real radius) {
    WallHits hits;
    auto plane = [&](std::int32_t feature, int axis, Real side, Real half) {
        // Face at x_axis = side * half, inward normal -side e_axis; distance inward.
        const Real distance = half - side * c[axis];
        const Real overlap = radius - distance;
        if (overlap > 0.0) {
            WallHit& h = hits.hit[static_cast<std::size_t>(hits.count++)];
            h.feature = feature;
            h.overlap = overlap;
            h.normal = Vec3::Zero();
            h.normal[axis] = -side;
            h.point = c;
            h.point[axis] = side * half;
        }
    };
    if (g.shape == ContainerShape::box) {
        plane(0, 0, -1.0, 0.5 * g.length);
        plane(1, 0, 1.0, 0.5 * g.length);
        plane(2, 1, -1.0, 0.5 * g.width);
        plane(3, 1, 1.0, 0.5 * g.width);
        plane(4, 2, -1.0, 0.5 * g.height);
        plane(5, 2, 1.0, 0.5 * g.height);
        return hits;
    }
    const Real wall = 0.5 * g.diameter;
    const Real r = std::hypot(c.x(), c.y());
    const Real overlap = radius - (wall - r);
    if (overlap > 0.0) {
        WallHit& h = hits.hit[static_cast<std::size_t>(hits.count++)];
        h.feature = 0;
        h.overlap = overlap;
        // On the axis (only possible for a sphere wider than the cavity) any radial direction
        // is as good as another; take x.
        h.normal = r > 0.0 ? Vec3(-c.x() / r, -c.y() / r, 0.0) : Vec3(-1.0, 0.0, 0.0);
        h.point = Vec3(-wall * h.normal.x(), -wall * h.normal.y(), c.z());
    }
    plane(1, 2, -1.0, 0.5 * g.height);
    plane(2, 2, 1.0, 0.5 * g.height);
    return hits;
}

}  // namespace pdamp
