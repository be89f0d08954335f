#include "pdamp/modal/equivalent_mass.hpp"

#include <cmath>
#include <string>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"

namespace pdamp {

StaticStiffness static_stiffness(const StaticResponses& responses) {
    const auto stiffness = [](Real displacement, const char* what) {
        if (!(displacement > 0.0)) {
            throw RunError("offline stage: the static displacement " + std::string(what) +
                           " along a unit vertical load is " + std::to_string(displacement) +
                           " m; K is not a stable plate");
        }
        return 1.0 / displacement;
    };
    StaticStiffness k;
    k.k1_n_per_m = stiffness(responses.centre_under_container, "of the centre");
    k.footprint_mean_n_per_m = stiffness(responses.footprint_under_container, "of the footprint");
    k.centre_point_n_per_m =
        stiffness(responses.centre_under_impact, "of the centre under the impact patch's load");
    return k;
}

Real equivalent_mass_kg(Real k1_n_per_m, Real f1_hz) {
    const Real omega1 = 2.0 * pi * f1_hz;
    return k1_n_per_m / (omega1 * omega1);
}

ParticleLoad particle_load(const ParticlesConfig& particles, const MaterialTable& materials,
                           Real m1_kg) {
    ParticleLoad load;
    if (particles.empty()) {
        return load;
    }
    const Real radius = 0.5 * particles.diameter;
    load.particle_mass_kg =
        materials.material(particles.material).density * 4.0 / 3.0 * pi * radius * radius * radius;
    if (particles.count) {
        load.count = *particles.count;
    } else {
        // check_particle_fit (sim/case_checks.hpp) refuses a count beyond the container first.
        const Real count = std::round(*particles.mass_ratio * m1_kg / load.particle_mass_kg);
        PDAMP_VERIFY(count <= 1e9, "particle load: " + std::to_string(count) + " particles");
        load.count = static_cast<int>(count);
    }
    load.total_mass_kg = load.count * load.particle_mass_kg;
    load.mass_ratio = m1_kg > 0.0 ? load.total_mass_kg / m1_kg : 0.0;
    return load;
}

}  // namespace pdamp
