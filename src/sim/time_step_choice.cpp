#include "pdamp/sim/time_step_choice.hpp"

#include <algorithm>

#include "pdamp/dem/contact_law.hpp"
#include "pdamp/dem/hertz.hpp"
#include "pdamp/dem/time_step.hpp"
#include "pdamp/sim/case_estimates.hpp"

namespace pdamp {

TimeStepChoice choose_time_step(const CaseConfig& config) {
    TimeStepChoice choice;
    if (config.time.max_contact_speed > 0.0) {
        choice.speed_m_s = config.time.max_contact_speed;
    } else {
        // Nothing in the damper moves faster than the ball that strikes the plate; without a
        // ball, particle speeds stay well under 1 m/s.
        choice.speed_m_s = config.impactor.enabled ? impact_speed(config.impactor) : 1.0;
    }

    const MaterialTable& materials = config.materials;
    std::vector<std::pair<std::string, HertzPair>> pairs;
    if (!config.particles.empty()) {
        const Material& particle = materials.material(config.particles.material);
        const Material& wall = materials.material(config.container->wall_material);
        const ContactBody sphere = sphere_body(particle, config.particles.diameter / 2.0);
        pairs.emplace_back(
            "particle-particle (" + particle.name + "-" + particle.name + ")",
            hertz_pair(sphere, sphere, materials.pair(particle.name, particle.name).restitution));
        pairs.emplace_back("particle-wall (" + particle.name + "-" + wall.name + ")",
                           hertz_pair(sphere, wall_body(wall),
                                      materials.pair(particle.name, wall.name).restitution));
    }
    if (config.impactor.enabled) {
        const Material& ball = materials.material(config.impactor.material);
        const Material& plate = materials.material(config.plate.material);
        pairs.emplace_back(
            "impactor-plate (" + ball.name + "-" + plate.name + ")",
            hertz_pair(sphere_body(ball, config.impactor.diameter / 2.0), wall_body(plate),
                       materials.pair(ball.name, plate.name).restitution));
    }

    if (pairs.empty()) {
        choice.dt_s = config.time.dt > 0.0 ? config.time.dt : config.time.output_interval;
        choice.automatic = config.time.dt == 0.0;
        choice.automatic_dt_s = choice.largest_dt_s = choice.dt_s;
        return choice;
    }
    std::vector<HertzPair> hertz;
    for (const auto& [name, pair] : pairs) {
        hertz.push_back(pair);
        choice.pairs.push_back({name,
                                hertz_contact_time(pair.effective_mass, pair.effective_radius,
                                                   pair.effective_modulus, choice.speed_m_s),
                                hertz_max_overlap(pair.effective_mass, pair.effective_radius,
                                                  pair.effective_modulus, choice.speed_m_s),
                                steps_per_contact(pair.restitution)});
    }
    choice.shortest_contact_time_s = shortest_contact_time(hertz, choice.speed_m_s);
    choice.automatic_dt_s = automatic_time_step(hertz, choice.speed_m_s);
    choice.largest_dt_s = largest_time_step(hertz, choice.speed_m_s);
    choice.automatic = config.time.dt == 0.0;
    if (choice.automatic) {
        choice.dt_s = choice.automatic_dt_s;
    } else {
        try {
            choice.dt_s = checked_time_step(config.time.dt, hertz, choice.speed_m_s);
        } catch (const InputError& error) {
            throw InputError(config.location_of("time.dt"), "time.dt", error.what());
        }
    }
    return choice;
}

}  // namespace pdamp
