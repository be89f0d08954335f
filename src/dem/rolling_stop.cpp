#include "pdamp/dem/rolling_stop.hpp"

#include <cmath>
#include <string>

#include <fmt/core.h>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/dem/contact_law.hpp"
#include "pdamp/dem/hertz.hpp"
#include "pdamp/dem/world.hpp"

namespace pdamp {

RollingStopResult simulate_rolling_stop(const RollingStop& r) {
    if (!(r.radius > 0.0) || !(r.speed > 0.0)) {
        throw InputError("a rolling stop needs a positive radius and speed");
    }
    if (r.pair.rolling_model == RollingModel::none || !(r.pair.rolling_friction > 0.0)) {
        throw InputError("a rolling stop needs a rolling model (cdt, epsd2) and mu_r > 0");
    }
    RollingStopResult result;
    const Real g = standard_gravity;
    const Real mu_r = r.pair.rolling_friction;
    result.cdt_stop_time_s = r.speed / (5.0 / 7.0 * mu_r * g);
    result.cdt_stop_distance_m = 7.0 * r.speed * r.speed / (10.0 * mu_r * g);

    MaterialTable table;
    table.add_material(r.sphere);
    table.add_material(r.floor);
    // The world wants the sphere's pair with its own material too (a lone sphere never uses it).
    for (const std::string& other : {r.floor.name, r.sphere.name}) {
        table.set_restitution(r.sphere.name, other, r.pair.restitution);
        table.set_friction_static(r.sphere.name, other, r.pair.friction_static);
        table.set_friction_kinetic(r.sphere.name, other, r.pair.friction_kinetic);
        table.set_rolling_friction(r.sphere.name, other, mu_r);
    }
    table.set_rolling_model(r.pair.rolling_model);

    // The resting contact: static overlap under the weight, and its fastest period (normal,
    // tangential against the rolling sphere's 2/7 m, the rolling spring alike).
    const ContactParameters p =
        make_contact_parameters(sphere_body(r.sphere, r.radius), wall_body(r.floor),
                                table.pair(r.sphere.name, r.floor.name));
    const Real mass = sphere_body(r.sphere, r.radius).mass;
    const Real rest = std::pow(mass * g / p.normal_stiffness, 2.0 / 3.0);
    const Real stiffest =
        1.5 * p.normal_stiffness * std::sqrt(rest) + 3.5 * p.tangential_stiffness * std::sqrt(rest);
    const Real dt = r.dt > 0.0 ? r.dt : 2.0 * pi * std::sqrt(mass / stiffest) / 40.0;
    result.dt_s = dt;

    // A floor long enough for three CDT stops, the sphere at its start.
    const Real length = 3.0 * result.cdt_stop_distance_m + 20.0 * r.radius;
    const Real height = 4.0 * r.radius;
    DemWorld world(std::move(table), ContainerGeometry::box(length, 4.0 * r.radius, height),
                   r.floor.name);
    const Vec3 start(-0.5 * length + 5.0 * r.radius, 0.0, -0.5 * height + r.radius - rest);
    world.add_particle(start, r.radius, r.sphere.name);
    world.particles().velocity[0] = Vec3(r.speed, 0.0, 0.0);
    world.particles().angular_velocity[0] = Vec3(0.0, r.speed / r.radius, 0.0);
    world.reset_energy();
    result.kinetic_energy_before_j = world.energy().kinetic();

    const auto max_steps = static_cast<Index>(std::ceil(3.0 * result.cdt_stop_time_s / dt));
    Real previous_x = start.x(), previous_v = r.speed;
    for (Index s = 1; s <= max_steps; ++s) {
        world.step(dt);
        const Real x = world.particles().position[0].x();
        const Real v = world.particles().velocity[0].x();
        if (v <= 0.0) {
            // Where v_x reached zero, linearly between the last two steps.
            const Real f = previous_v / (previous_v - v);
            result.stop_time_s = (static_cast<Real>(s - 1) + f) * dt;
            result.stop_distance_m = (previous_x + f * (x - previous_x)) - start.x();
            result.steps = s;
            const EnergyLedger e = world.energy();
            result.kinetic_energy_after_j = e.kinetic();
            result.rolling_loss_j = e.rolling;
            result.energy_residual_j = e.residual();
            return result;
        }
        previous_x = x;
        previous_v = v;
    }
    throw RunError(
        fmt::format("the rolling sphere has not stopped after {:.4g} s, three times "
                    "CDT's stop time",
                    static_cast<Real>(max_steps) * dt));
}

}  // namespace pdamp
