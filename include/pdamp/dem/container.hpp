#pragma once
// The container's cavity, in the container (body) frame: origin at the centre of the cavity,
// z along its axis (up when the container hangs level), box faces at x = +-L/2, y = +-W/2,
// z = +-H/2; cylinder wall at r = D/2, floor z = -H/2, lid z = +H/2.
//
//     ContainerGeometry box = ContainerGeometry::box(0.036, 0.036, 0.008);
//     WallFoot foot = box.wall_foot(centre_body, feature);  // distance, normal, wall point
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

/// A plane wall feature in the container frame: the face x_axis = side * half, its inward
/// normal -side e_axis (the box's six faces, the cylinder's floor and lid).
struct WallPlane {
    int axis = 2;
    Real side = 1.0;
    Real half = 0.0;

    /// The distance from a centre inward to the plane: a sphere's overlap is its radius less it.
    [[nodiscard]] Real distance(const Vec3& centre) const { return half - side * centre[axis]; }
    [[nodiscard]] Vec3 inward_normal() const {
        Vec3 n = Vec3::Zero();
        n[axis] = -side;
        return n;
    }
};

/// Where a wall feature is seen from a centre, container frame: the foot of the perpendicular.
struct WallFoot {
    Real distance;  ///< from the centre inward to the wall (radius - distance: the overlap)
    Vec3 normal;    ///< unit, from the wall into the cavity (towards the centre)
    Vec3 point;     ///< the wall point closest to the centre
};

struct ContainerGeometry {
    ContainerShape shape = ContainerShape::box;
    Real length = 0.0;    ///< box, inner, x
    Real width = 0.0;     ///< box, inner, y
    Real diameter = 0.0;  ///< cylinder, inner
    Real height = 0.0;    ///< inner, z

    [[nodiscard]] static ContainerGeometry box(Real inner_length, Real inner_width,
                                               Real inner_height);
    [[nodiscard]] static ContainerGeometry cylinder(Real inner_diameter, Real inner_height);
    /// From a case's container (checked by its reader: a non-positive size is a bug here).
    [[nodiscard]] static ContainerGeometry from_config(const ContainerConfig& config);

    /// Number of wall features: 6 faces (-x, +x, -y, +y, -z, +z) for a box; wall, floor, lid for
    /// a cylinder.
    [[nodiscard]] int feature_count() const { return shape == ContainerShape::box ? 6 : 3; }

    /// Whether a feature is a plane: all but the cylinder's wall (feature 0).
    [[nodiscard]] bool is_plane(int feature) const {
        return shape == ContainerShape::box || feature != 0;
    }
    /// A plane feature's plane (is_plane(feature)).
    [[nodiscard]] WallPlane plane(int feature) const {
        if (shape == ContainerShape::box) {
            const Real half[3] = {0.5 * length, 0.5 * width, 0.5 * height};
            return {feature / 2, feature % 2 == 0 ? -1.0 : 1.0, half[feature / 2]};
        }
        return {2, feature == 1 ? -1.0 : 1.0, 0.5 * height};
    }

    /// The distance from a centre (container frame) inward to a feature.
    [[nodiscard]] Real wall_distance(const Vec3& centre, int feature) const {
        return is_plane(feature) ? plane(feature).distance(centre)
                                 : 0.5 * diameter - std::hypot(centre.x(), centre.y());
    }

    /// A feature seen from a centre (container frame).
    [[nodiscard]] WallFoot wall_foot(const Vec3& centre, int feature) const {
        const Real distance = wall_distance(centre, feature);
        if (is_plane(feature)) {
            const WallPlane p = plane(feature);
            Vec3 point = centre;
            point[p.axis] = p.side * p.half;
            return {distance, p.inward_normal(), point};
        }
        // The cylinder's wall: the normal towards the centre from the axis. On the axis (only
        // possible for a sphere wider than the cavity) any radial direction is as good as
        // another; take x.
        const Real rho = std::hypot(centre.x(), centre.y());
        const Vec3 normal =
            rho > 0.0 ? Vec3(-centre.x() / rho, -centre.y() / rho, 0.0) : Vec3(-1.0, 0.0, 0.0);
        const Real wall = 0.5 * diameter;
        return {distance, normal, Vec3(-wall * normal.x(), -wall * normal.y(), centre.z())};
    }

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

/// Every wall feature the sphere overlaps (overlap > 0), one feature at a time: the reference
/// the DEM's wall pass is tested against (it takes the same geometry, wall_foot(), feature by
/// feature over its candidates).
[[nodiscard]] inline WallHits wall_contacts(const ContainerGeometry& g, const Vec3& c,
                                            Real radius) {
    WallHits hits;
    for (int f = 0; f < g.feature_count(); ++f) {
        const WallFoot foot = g.wall_foot(c, f);
        const Real overlap = radius - foot.distance;
        if (overlap > 0.0) {
            hits.hit[static_cast<std::size_t>(hits.count++)] = {f, overlap, foot.normal,
                                                                foot.point};
        }
    }
    return hits;
}

}  // namespace pdamp
