#pragma once
// The first mode's equivalent mass and the mass ratio of the study:
//
//   m1 = k1 / (2 pi f1)^2     (the study's eq. (1); f1 of the plate with its empty container)
//   lambda = N m_p / m1,      m_p = rho pi d^3 / 6, so N = round(lambda m1 / m_p)
//
// and k1 as the study measured it: "A container was hung from the plate and a predetermined
// mass was placed on the container. The displacement of the center part of the plate was
// measured with the laser displacement sensor." So k1 is a vertical load on the container,
// reaching the plate through its attachment, over the vertical displacement of the plate's
// top-face centre (the laser's spot). Two other readings are reported beside it, since they
// are what other codes (and pdamp before) call k1: the same load over the footprint's mean
// deflection, and a load on the bare plate's impact patch over the same centre displacement.
// On a flexible footprint (the distributed attachment) its mean moves less than the centre,
// which sags most, so that reading is the stiffest of the three; on a rigid one the two nearly
// agree. Without a container the load is on the impact patch. All are static (K only:
// masses have no stiffness) and read patches or a face point, never a loaded node
// (docs/design.md, "Known traps": a node's displacement under a point force is mesh dependent).
//
//     const StaticStiffness k = static_stiffness(responses);
//     const Real m1 = equivalent_mass_kg(k.k1_n_per_m, basis.frequencies_hz(0));
//     ParticleLoad load = particle_load(config.particles, config.materials, m1);

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/types.hpp"

namespace pdamp {

/// The sentence modes.json gives as `k1_definition`.
inline constexpr const char* k1_definition =
    "k1 = F / w_c: a vertical force F on the container, reaching the plate through its "
    "attachment (on the impact patch when there is no container), over the vertical "
    "displacement w_c it causes at the centre of the plate's top face (the study's weight on "
    "the container, read by the laser at the plate centre); static, from K alone";

/// The static displacements per unit vertical force that the readings divide, m/N.
struct StaticResponses {
    /// Under a unit vertical force on the container (on the impact patch without one): the
    /// top-face centre's vertical displacement, and the footprint's mean (the container's
    /// t_z through its attachment; the impact patch's mean without a container).
    Real centre_under_container = 0.0;
    Real footprint_under_container = 0.0;
    /// Under a unit vertical force on the bare plate's impact patch (no container, no tie):
    /// the top-face centre's vertical displacement.
    Real centre_under_impact = 0.0;
};

/// k1 and the other two readings, N/m.
struct StaticStiffness {
    Real k1_n_per_m = 0.0;              ///< the study's: 1 / centre_under_container
    Real footprint_mean_n_per_m = 0.0;  ///< 1 / footprint_under_container
    Real centre_point_n_per_m = 0.0;    ///< 1 / centre_under_impact
};

/// The readings; RunError when a displacement is not positive (K is not a stable plate).
[[nodiscard]] StaticStiffness static_stiffness(const StaticResponses& responses);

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
