#pragma once
// The first mode's equivalent mass and the mass ratio of the study:
//
//   m1 = k1 / (2 pi f1)^2     (the study's eq. (1); f1 of the plate with its empty container)
//   lambda = N m_p / m1,      m_p = rho pi d^3 / 6, so N = round(lambda m1 / m_p)
//
//     const Real m1 = equivalent_mass_kg(basis.k1_n_per_m, basis.frequencies_hz(0));
//     ParticleLoad load = particle_load(config.particles, config.materials, m1);

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/types.hpp"

namespace pdamp {

/// m1 = k1 / (2 pi f1)^2, kg.
[[nodiscard]] Real equivalent_mass_kg(Real k1_n_per_m, Real f1_hz);

/// The particle load for a configured mass ratio or count.
struct ParticleLoad {
    int count = 0;
    Real particle_mass_kg = 0.0;  ///< one sphere, rho pi d^3 / 6
    Real total_mass_kg = 0.0;     ///< count x particle_mass_kg
    Real mass_ratio = 0.0;        ///< lambda = total / m1 as realised by the integer count
};

/// N = round(lambda m1 / m_p) for a mass ratio, or the configured count; none when empty.
[[nodiscard]] ParticleLoad particle_load(const ParticlesConfig& particles,
                                         const MaterialTable& materials, Real m1_kg);

}  // namespace pdamp
