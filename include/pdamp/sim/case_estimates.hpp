#pragma once
// Quantities that follow from a case before anything is solved: the plate's mass, the impact
// speed, and the thin-plate estimates of the clamped square plate that `pdamp check` prints and the
// FEM results are judged against.

#include <optional>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/types.hpp"

namespace pdamp {

/// Leissa's frequency parameter lambda^2 = w a^2 sqrt(rho h / D) of the clamped square plate's
/// fundamental mode (Leissa, "Vibration of Plates", NASA SP-160, 1969, table 4.23).
inline constexpr Real clamped_square_lambda2 = 35.985;
/// Timoshenko's centre deflection coefficient of the clamped square plate under a central
/// point load: w = 0.00560 P a^2 / D (Timoshenko & Woinowsky-Krieger 1959, table 35).
inline constexpr Real clamped_square_point_load_coefficient = 0.00560;

/// Kirchhoff thin-plate values of a clamped square plate.
struct ThinPlateEstimate {
    Real flexural_rigidity = 0.0;  ///< D = E h^3 / (12 (1 - nu^2)), N m
    Real f1_hz = 0.0;              ///< (lambda^2 / (2 pi a^2)) sqrt(D / (rho h))
    Real k1_n_per_m = 0.0;         ///< D / (0.00560 a^2)
    Real m1_kg = 0.0;              ///< k1 / (2 pi f1)^2
};

/// The estimate for a square plate; nullopt when length and width differ.
[[nodiscard]] std::optional<ThinPlateEstimate> thin_plate_estimate(const PlateConfig& plate,
                                                                   const Material& material);

[[nodiscard]] Real plate_mass(const PlateConfig& plate, const Material& material);

/// Speed of the ball at the plate after its free fall from drop_height, sqrt(2 g H), m/s.
[[nodiscard]] Real impact_speed(const ImpactorConfig& impactor);

}  // namespace pdamp
