#pragma once
// The DEM's spheres as a structure of arrays.
//
//     Particles p;
//     p.add(Vec3(0, 0, 0.01), 0.002, 7800.0, 0);  // centre, radius, density, material index
//
// Each per-particle quantity is one contiguous array. Vector quantities are arrays of packed
// Vec3 (x, y, z of one particle adjacent, 24 bytes) rather than three separate x/y/z arrays:
// the hot loop of a DEM step is the contact loop, which gathers two particles by index per
// pair in an order set by the neighbour list, and a packed Vec3 brings all three components in
// one cache line where separate arrays need three. The streaming loops (integrator) are
// bandwidth bound either way. Eigen's Vec3 of doubles needs no special alignment, so
// std::vector<Vec3> is safe.

#include <cstdint>
#include <vector>

#include "pdamp/core/types.hpp"

namespace pdamp {

struct Particles {
    std::vector<Vec3> position;          ///< centre, world frame, m
    std::vector<Vec3> velocity;          ///< m/s
    std::vector<Vec3> angular_velocity;  ///< rad/s
    std::vector<Vec3> force;             ///< total force of the last evaluation, N
    std::vector<Vec3> torque;            ///< about the centre, N m
    std::vector<Real> radius;            ///< m
    std::vector<Real> mass;              ///< kg
    std::vector<Real> inv_mass;          ///< 1/kg
    std::vector<Real> inertia;           ///< solid sphere 2/5 m R^2, kg m^2
    std::vector<Real> inv_inertia;       ///< 1/(kg m^2)
    std::vector<std::int32_t> material;  ///< index into the world's material list

    [[nodiscard]] Index size() const { return static_cast<Index>(radius.size()); }
    [[nodiscard]] bool empty() const { return radius.empty(); }

    void reserve(Index n);

    /// Appends a solid sphere at rest; returns its index.
    Index add(const Vec3& centre, Real sphere_radius, Real density, std::int32_t material_index);

    /// The largest radius (0 when empty).
    [[nodiscard]] Real max_radius() const;
};

}  // namespace pdamp
