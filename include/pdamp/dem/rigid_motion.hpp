#pragma once
// The rigid motion of a body (the container) and the wrench on it.
//
// A body frame is placed by `position` (of its origin, world frame) and `rotation` (body axes
// to world axes: x_world = position + rotation * x_body). `velocity` is that of the origin and
// `angular_velocity` is in world axes, so a point fixed to the body at world position x moves
// with velocity + angular_velocity x (x - position).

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
[[nodiscard]] Mat3 rotation_from_vector(const Vec3& theta);

}  // namespace pdamp
