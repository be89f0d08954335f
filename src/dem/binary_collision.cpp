#include "pdamp/dem/binary_collision.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <fmt/core.h>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/dem/time_step.hpp"

namespace pdamp {

namespace {

// A sphere's state; a wall is a body with zero inverse mass and inertia.
struct Body {
    Vec3 position = Vec3::Zero();
    Vec3 velocity = Vec3::Zero();
    Vec3 spin = Vec3::Zero();
    Real radius = 0.0;
    Real inverse_mass = 0.0;
    Real inverse_inertia = 0.0;
    Real mass = 0.0;
    Real inertia = 0.0;

    [[nodiscard]] Real kinetic_energy() const {
        if (inverse_mass == 0.0) {
            return 0.0;
        }
        return 0.5 * mass * velocity.squaredNorm() + 0.5 * inertia * spin.squaredNorm();
    }
};

Body make_body(const ContactBody& body) {
    Body b;
    b.radius = body.radius;
    if (!std::isinf(body.mass)) {
        b.mass = body.mass;
        b.inertia = 0.4 * body.mass * body.radius * body.radius;
        b.inverse_mass = 1.0 / b.mass;
        b.inverse_inertia = 1.0 / b.inertia;
    }
    return b;
}

}  // namespace

BinaryCollisionResult simulate_binary_collision(const BinaryCollision& collision) {
    const ContactParameters parameters =
        make_contact_parameters(collision.body, collision.other, collision.pair);
    if (std::isinf(collision.body.radius) || std::isinf(collision.body.mass)) {
        throw InputError("the moving body of a binary collision must be a sphere");
    }
    const bool wall = std::isinf(collision.other.radius);
    if (wall != std::isinf(collision.other.mass)) {
        throw InputError(
            "the other body must be a sphere (finite radius and mass) or a wall "
            "(infinite radius and mass)");
    }
    if (!(collision.speed > 0.0)) {
        throw InputError(fmt::format("impact speed {} m/s must be positive", collision.speed));
    }
    if (!(collision.angle >= 0.0 && collision.angle < 0.5 * pi)) {
        throw InputError(
            fmt::format("impact angle {} deg is not in [0, 90)", collision.angle * 180.0 / pi));
    }

    // Hertz's law is small-strain elasticity of a contact much smaller than the spheres: an
    // approach whose elastic overlap would reach a sphere's radius is far outside it (and a
    // step that resolves it would see the sphere pass through).
    const Real e_star =
        effective_modulus(collision.body.youngs_modulus, collision.body.poisson_ratio,
                          collision.other.youngs_modulus, collision.other.poisson_ratio);
    const Real smaller_radius = std::min(collision.body.radius, collision.other.radius);
    const Real normal_speed = collision.speed * std::cos(collision.angle);
    const Real hertz_overlap = hertz_max_overlap(
        effective_mass(collision.body.mass, collision.other.mass),
        effective_radius(collision.body.radius, collision.other.radius), e_star, normal_speed);
    if (!(hertz_overlap < smaller_radius)) {
        throw InputError(fmt::format(
            "a normal approach at {:g} m/s gives a Hertz overlap of {:.4g} m, beyond the sphere "
            "radius {:.4g} m: outside the contact model (Hertz: overlaps much smaller than the "
            "radius)",
            normal_speed, hertz_overlap, smaller_radius));
    }

    const std::array<HertzPair, 1> pairs{
        hertz_pair(collision.body, collision.other, collision.pair.restitution)};
    const Real dt = collision.dt > 0.0 ? checked_time_step(collision.dt, pairs, collision.speed)
                                       : automatic_time_step(pairs, collision.speed);
    const Real contact_time_estimate = shortest_contact_time(pairs, collision.speed);
    const Index max_steps = static_cast<Index>(std::ceil(100.0 * contact_time_estimate / dt));

    const Vec3 n = Vec3::UnitZ();
    const Vec3 t = Vec3::UnitX();
    const Vec3 axis = n.cross(t);
    Body a = make_body(collision.body);
    Body b = make_body(collision.other);
    a.position = (wall ? a.radius : a.radius + b.radius) * n;
    a.velocity = collision.speed * (std::sin(collision.angle) * t - std::cos(collision.angle) * n);
    a.spin = collision.spin * axis;

    // Overlap, normal (from b to a) and the lever arms to the contact point.
    const auto geometry = [&](Real& overlap, Vec3& normal) {
        if (wall) {
            overlap = a.radius - a.position.dot(n);
            normal = n;
        } else {
            const Vec3 gap = a.position - b.position;
            const Real distance = gap.norm();
            overlap = a.radius + b.radius - distance;
            normal = gap / distance;
        }
    };
    const auto contact_velocity = [&](const Vec3& va, const Vec3& wa, const Vec3& vb,
                                      const Vec3& wb, const Vec3& normal) -> Vec3 {
        const Vec3 point_a = va + wa.cross(-a.radius * normal);
        const Vec3 point_b = wall ? vb : Vec3(vb + wb.cross(b.radius * normal));
        return point_a - point_b;
    };

    BinaryCollisionResult result;
    result.dt = dt;
    result.kinetic_energy_before = a.kinetic_energy() + b.kinetic_energy();
    const Vec3 approach = a.velocity - b.velocity;
    const Real tangential_before =
        contact_velocity(a.velocity, a.spin, b.velocity, b.spin, n).dot(t);

    Vec3 force = Vec3::Zero();     // on a; b takes -force
    Vec3 torque_a = Vec3::Zero();  // about a's centre
    Vec3 torque_b = Vec3::Zero();
    ContactHistory history;
    Real last_overlap = 0.0;  // the overlap at t = 0
    Real end_time = 0.0;
    bool separated = false;
    for (Index step = 1; step <= max_steps; ++step) {
        // Kick and drift.
        a.velocity += 0.5 * dt * a.inverse_mass * force;
        a.spin += 0.5 * dt * a.inverse_inertia * torque_a;
        b.velocity -= 0.5 * dt * b.inverse_mass * force;
        b.spin += 0.5 * dt * b.inverse_inertia * torque_b;
        a.position += dt * a.velocity;
        b.position += dt * b.velocity;

        Real overlap = 0.0;
        Vec3 normal = n;
        geometry(overlap, normal);
        if (overlap > 0.0) {
            // v from the drift velocities, u from those predicted a half kick on.
            const Vec3 relative = contact_velocity(a.velocity, a.spin, b.velocity, b.spin, normal);
            const Vec3 predicted =
                contact_velocity(a.velocity + 0.5 * dt * a.inverse_mass * force,
                                 a.spin + 0.5 * dt * a.inverse_inertia * torque_a,
                                 b.velocity - 0.5 * dt * b.inverse_mass * force,
                                 b.spin + 0.5 * dt * b.inverse_inertia * torque_b, normal);
            const Vec3 spin =
                (a.spin + 0.5 * dt * a.inverse_inertia * torque_a) -
                (wall ? Vec3::Zero() : Vec3(b.spin + 0.5 * dt * b.inverse_inertia * torque_b));
            const ContactForce contact = contact_force(
                parameters, {overlap, normal, relative, predicted - relative, spin}, history, dt);
            history = contact.history;
            force = contact.force;
            torque_a =
                (-a.radius * normal).cross(contact.tangential_force) + contact.rolling_torque;
            torque_b =
                (b.radius * normal).cross(-contact.tangential_force) - contact.rolling_torque;
            result.energy += contact.energy;
            result.separation_loss = contact.elastic_energy;
            result.max_overlap = std::max(result.max_overlap, overlap);
            result.max_normal_force = std::max(result.max_normal_force, contact.normal_force);
        } else {
            force.setZero();
            torque_a.setZero();
            torque_b.setZero();
            end_time = (static_cast<Real>(step - 1) + last_overlap / (last_overlap - overlap)) * dt;
            separated = true;
        }
        // Kick.
        a.velocity += 0.5 * dt * a.inverse_mass * force;
        a.spin += 0.5 * dt * a.inverse_inertia * torque_a;
        b.velocity -= 0.5 * dt * b.inverse_mass * force;
        b.spin += 0.5 * dt * b.inverse_inertia * torque_b;
        last_overlap = overlap;
        result.steps = step;
        if (separated) {
            break;
        }
    }
    if (!separated) {
        throw RunError(fmt::format(
            "binary collision: the bodies are still in contact after {} steps ({:.3g} s, 100 "
            "Hertz contact times)",
            max_steps, static_cast<Real>(max_steps) * dt));
    }

    result.contact_time = end_time;
    result.kinetic_energy_after = a.kinetic_energy() + b.kinetic_energy();
    const Vec3 rebound = a.velocity - b.velocity;
    result.restitution_normal = -rebound.dot(n) / approach.dot(n);
    const Real tangential_after =
        contact_velocity(a.velocity, a.spin, b.velocity, b.spin, n).dot(t);
    result.restitution_tangential = tangential_before == 0.0
                                        ? std::numeric_limits<Real>::quiet_NaN()
                                        : -tangential_after / tangential_before;
    result.rebound_speed = rebound.norm();
    result.rebound_angle = std::atan2(rebound.dot(t), rebound.dot(n));
    result.rebound_spin = a.spin.dot(axis);
    result.other_rebound_spin = b.spin.dot(axis);
    return result;
}

}  // namespace pdamp
