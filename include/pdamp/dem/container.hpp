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

/// Every wall feature the sphere overlaps (overlap > 0).
[[nodiscard]] WallHits wall_contacts(const ContainerGeometry& geometry, const Vec3& centre_body,
                                     Real radius);

}  // namespace pdamp
