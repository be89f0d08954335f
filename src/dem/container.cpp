#include "pdamp/dem/container.hpp"

#include <cmath>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/dem/rigid_motion.hpp"

namespace pdamp {

Mat3 rotation_from_vector(const Vec3& theta) {
    const Real angle = theta.norm();
    Mat3 k;
    k << 0.0, -theta.z(), theta.y(), theta.z(), 0.0, -theta.x(), -theta.y(), theta.x(), 0.0;
    if (angle < 1e-2) {
        // Taylor series of sin(a)/a and (1 - cos a)/a^2 to a^4: the first omitted terms,
        // a^6/5040 and a^6/40320, are below 2.2e-16 here, so the series is exact to rounding,
        // and it spares the coupling loop a sin and a cos every step (plate rotations are
        // about 1e-4 rad).
        const Real a2 = angle * angle;
        const Real sin_over_a = 1.0 - a2 / 6.0 * (1.0 - a2 / 20.0);
        const Real one_minus_cos_over_a2 = 0.5 - a2 / 24.0 * (1.0 - a2 / 30.0);
        return Mat3::Identity() + sin_over_a * k + one_minus_cos_over_a2 * k * k;
    }
    return Mat3::Identity() + (std::sin(angle) / angle) * k +
           ((1.0 - std::cos(angle)) / (angle * angle)) * k * k;
}

ContainerGeometry ContainerGeometry::box(Real inner_length, Real inner_width, Real inner_height) {
    if (!(inner_length > 0.0 && inner_width > 0.0 && inner_height > 0.0)) {
        throw InputError(
            "container: a box needs positive inner_length, inner_width and "
            "inner_height");
    }
    ContainerGeometry g;
    g.shape = ContainerShape::box;
    g.length = inner_length;
    g.width = inner_width;
    g.height = inner_height;
    return g;
}

ContainerGeometry ContainerGeometry::cylinder(Real inner_diameter, Real inner_height) {
    if (!(inner_diameter > 0.0 && inner_height > 0.0)) {
        throw InputError("container: a cylinder needs positive inner_diameter and inner_height");
    }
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
