#include "pdamp/modal/equivalent_mass.hpp"

#include <cmath>

#include "pdamp/core/constants.hpp"

namespace pdamp {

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
        load.count =
            static_cast<int>(std::lround(*particles.mass_ratio * m1_kg / load.particle_mass_kg));
    }
    load.total_mass_kg = load.count * load.particle_mass_kg;
    load.mass_ratio = m1_kg > 0.0 ? load.total_mass_kg / m1_kg : 0.0;
    return load;
}

}  // namespace pdamp
