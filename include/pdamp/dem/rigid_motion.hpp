#pragma once
// The rigid motion of a body (the container) and the wrench on it.
//
// A body frame is placed by `position` (of its origin, world frame) and `rotation` (body axes
// to world axes: x_world = position + rotation * x_body). `velocity` is that of the origin and
// `angular_velocity` is in world axes, so a point fixed to the body at world position x moves
// with velocity + angular_velocity x (x - position).

#include <cmath>

#include <Eigen/Geometry>

#include "pdamp/core/types.hpp"

namespace pdamp {

struct RigidMotion {
    Vec3 position = Vec3::Zero();
    Mat3 rotation = Mat3::Identity();
    Vec3 velocity = Vec3::Zero();
    Vec3 angular_velocity = Vec3::Zero();

    [[nodiscard]] Vec3 to_body(const Vec3& x_world) const {
        return rotation.transpose() * (x_world - position);
    }
    [[nodiscard]] Vec3 to_world(const Vec3& x_body) const { return position + rotation * x_body; }
    /// Velocity of the body point now at world position x.
    [[nodiscard]] Vec3 velocity_at(const Vec3& x_world) const {
        return velocity + angular_velocity.cross(x_world - position);
    }
};

/// A force and its moment about a stated reference point, world axes.
struct Wrench {
    Vec3 force = Vec3::Zero();   ///< N
    Vec3 moment = Vec3::Zero();  ///< N m

    Wrench& operator+=(const Wrench& other) {
        force += other.force;
        moment += other.moment;
        return *this;
    }
};

/// The rotation matrix of a rotation vector theta (axis theta/|theta|, angle |theta|), by
/// Rodrigues' formula; for the plate's small rotations it is I + [theta]x to first order.
/// Inline: the coupling loop places the container with it every DEM step.
[[nodiscard]] inline Mat3 rotation_from_vector(const Vec3& theta) {
    // Rodrigues, R = I + a [theta]x + b [theta]x^2 with a = sin(t)/t, b = (1 - cos t)/t^2,
    // t = |theta|, and [theta]x^2 = theta theta^T - t^2 I, so no 3 x 3 product is formed.
    const Real angle2 = theta.squaredNorm();
    Real a = 0.0, b = 0.0;
    if (angle2 < 1e-4) {
        // Taylor series to t^4: the first omitted terms, t^6/5040 and t^6/40320, are below
        // 2.2e-16 for t < 1e-2, so the series is exact to rounding there, and it spares the
        // coupling loop a sin and a cos every step (plate rotations are about 1e-4 rad). In
        // Horner form with the reciprocals as constants: four divisions in a chain cost the
        // coupling loop more than the rest of the rotation.
        constexpr Real sixth = 1.0 / 6.0, one_120th = 1.0 / 120.0;
        constexpr Real one_24th = 1.0 / 24.0, one_720th = 1.0 / 720.0;
        a = 1.0 + angle2 * (angle2 * one_120th - sixth);
        b = 0.5 + angle2 * (angle2 * one_720th - one_24th);
    } else {
        const Real angle = std::sqrt(angle2);
        a = std::sin(angle) / angle;
        b = (1.0 - std::cos(angle)) / angle2;
    }
    // Entry by entry: the outer-product expression went through a general product and cost as
    // much as the plate's whole interpolation step.
    const Real x = theta.x(), y = theta.y(), z = theta.z();
    const Real bx = b * x, by = b * y, bz = b * z;
    const Real diagonal = 1.0 - b * angle2;
    const Real ax = a * x, ay = a * y, az = a * z;
    Mat3 r;
    r(0, 0) = bx * x + diagonal;
    r(1, 1) = by * y + diagonal;
    r(2, 2) = bz * z + diagonal;
    r(0, 1) = bx * y - az;
    r(1, 0) = by * x + az;
    r(0, 2) = bx * z + ay;
    r(2, 0) = bz * x - ay;
    r(1, 2) = by * z - ax;
    r(2, 1) = bz * y + ax;
    return r;
}

}  // namespace pdamp
