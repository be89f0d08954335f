#include "pdamp/dem/container.hpp"

#include <cmath>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/dem/rigid_motion.hpp"

namespace pdamp {

Mat3 rotation_from_vector(const Vec3& theta) {
    // Rodrigues, R = I + a [theta]x + b [theta]x^2 with a = sin(t)/t, b = (1 - cos t)/t^2,
    // t = |theta|, and [theta]x^2 = theta theta^T - t^2 I, so no 3 x 3 product is formed.
    const Real angle2 = theta.squaredNorm();
    Real a = 0.0, b = 0.0;
    if (angle2 < 1e-4) {
        // Taylor series to t^4: the first omitted terms, t^6/5040 and t^6/40320, are below
        // 2.2e-16 for t < 1e-2, so the series is exact to rounding there, and it spares the
        // coupling loop a sin and a cos every step (plate rotations are about 1e-4 rad).
        a = 1.0 - angle2 / 6.0 * (1.0 - angle2 / 20.0);
        b = 0.5 - angle2 / 24.0 * (1.0 - angle2 / 30.0);
    } else {
        const Real angle = std::sqrt(angle2);
        a = std::sin(angle) / angle;
        b = (1.0 - std::cos(angle)) / angle2;
    }
    Mat3 r = (b * theta) * theta.transpose();
    r.diagonal().array() += 1.0 - b * angle2;
    const Vec3 s = a * theta;
    r(0, 1) -= s.z();
    r(1, 0) += s.z();
    r(0, 2) += s.y();
    r(2, 0) -= s.y();
    r(1, 2) -= s.x();
    r(2, 1) += s.x();
    return r;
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
