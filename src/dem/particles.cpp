#include "pdamp/dem/particles.hpp"

#include <algorithm>

#include "pdamp/core/constants.hpp"

namespace pdamp {

void Particles::reserve(Index n) {
    const auto count = static_cast<std::size_t>(n);
    for (auto* array : {&position, &velocity, &angular_velocity, &force, &torque}) {
        array->reserve(count);
    }
    for (auto* array : {&radius, &mass, &inv_mass, &inertia, &inv_inertia}) {
        array->reserve(count);
    }
    material.reserve(count);
}

Index Particles::add(const Vec3& centre, Real sphere_radius, Real density,
                     std::int32_t material_index) {
    const Real m = density * (4.0 / 3.0) * pi * sphere_radius * sphere_radius * sphere_radius;
    const Real i = 0.4 * m * sphere_radius * sphere_radius;
    position.push_back(centre);
    velocity.push_back(Vec3::Zero());
    angular_velocity.push_back(Vec3::Zero());
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    radius.push_back(sphere_radius);
    mass.push_back(m);
    inv_mass.push_back(1.0 / m);
    inertia.push_back(i);
    inv_inertia.push_back(1.0 / i);
    material.push_back(material_index);
    return size() - 1;
}

Real Particles::max_radius() const {
    return radius.empty() ? 0.0 : *std::max_element(radius.begin(), radius.end());
}

}  // namespace pdamp
