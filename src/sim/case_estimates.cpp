#include "pdamp/sim/case_estimates.hpp"

#include <cmath>

#include "pdamp/core/constants.hpp"

namespace pdamp {

std::optional<ThinPlateEstimate> thin_plate_estimate(const PlateConfig& plate,
                                                     const Material& material) {
    if (plate.length != plate.width) {
        return std::nullopt;
    }
    const Real a = plate.length;
    const Real h = plate.thickness;
    const Real nu = material.poisson_ratio;
    ThinPlateEstimate estimate;
    estimate.flexural_rigidity = material.youngs_modulus * h * h * h / (12.0 * (1.0 - nu * nu));
    estimate.f1_hz = clamped_square_lambda2 / (2.0 * pi * a * a) *
                     std::sqrt(estimate.flexural_rigidity / (material.density * h));
    estimate.k1_n_per_m =
        estimate.flexural_rigidity / (clamped_square_point_load_coefficient * a * a);
    const Real omega1 = 2.0 * pi * estimate.f1_hz;
    estimate.m1_kg = estimate.k1_n_per_m / (omega1 * omega1);
    return estimate;
}

Real plate_mass(const PlateConfig& plate, const Material& material) {
    return material.density * plate.length * plate.width * plate.thickness;
}

Real impact_speed(const ImpactorConfig& impactor) {
    return std::sqrt(2.0 * standard_gravity * impactor.drop_height);
}

}  // namespace pdamp
