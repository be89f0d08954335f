#include "pdamp/dem/container.hpp"

#include <cmath>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/dem/rigid_motion.hpp"

namespace pdamp {

ContainerGeometry ContainerGeometry::box(Real inner_length, Real inner_width, Real inner_height) {
    PDAMP_VERIFY(inner_length > 0.0 && inner_width > 0.0 && inner_height > 0.0,
                 "container: a box needs positive inner_length, inner_width and inner_height");
    ContainerGeometry g;
    g.shape = ContainerShape::box;
    g.length = inner_length;
    g.width = inner_width;
    g.height = inner_height;
    return g;
}

ContainerGeometry ContainerGeometry::cylinder(Real inner_diameter, Real inner_height) {
    PDAMP_VERIFY(inner_diameter > 0.0 && inner_height > 0.0,
                 "container: a cylinder needs positive inner_diameter and inner_height");
    ContainerGeometry g;
    g.shape = ContainerShape::cylinder;
    g.diameter = inner_diameter;
    g.height = inner_height;
    return g;
}

ContainerGeometry ContainerGeometry::from_config(const ContainerConfig& config) {
    return config.shape == ContainerShape::box
               ? box(config.inner_length, config.inner_width, config.inner_height)
               : cylinder(config.inner_diameter, config.inner_height);
}

Real ContainerGeometry::volume() const {
    return shape == ContainerShape::box ? length * width * height
                                        : 0.25 * pi * diameter * diameter * height;
}

bool ContainerGeometry::contains(const Vec3& c, Real radius, Real clearance) const {
    const Real r = radius + clearance;
    if (std::abs(c.z()) > 0.5 * height - r) {
        return false;
    }
    if (shape == ContainerShape::box) {
        return std::abs(c.x()) <= 0.5 * length - r && std::abs(c.y()) <= 0.5 * width - r;
    }
    const Real reach = 0.5 * diameter - r;
    return reach >= 0.0 && c.x() * c.x() + c.y() * c.y() <= reach * reach;
}

}  // namespace pdamp
