#include "pdamp/plate/rayleigh.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "pdamp/core/error.hpp"

namespace pdamp {

RayleighDamping RayleighDamping::from_ratios(Real omega1, Real zeta1, Real omega2, Real zeta2) {
    if (!(omega1 > 0.0 && omega2 > 0.0) || omega1 == omega2) {
        throw InputError(
            "Rayleigh damping from two ratios needs two distinct positive "
            "frequencies");
    }
    // Solve [1/(2 w1)  w1/2; 1/(2 w2)  w2/2] (alpha, beta) = (zeta1, zeta2).
    const Real determinant = (omega2 / omega1 - omega1 / omega2) / 4.0;
    return {(zeta1 * omega2 / 2.0 - zeta2 * omega1 / 2.0) / determinant,
            (zeta2 / (2.0 * omega1) - zeta1 / (2.0 * omega2)) / determinant};
}

RayleighDamping rayleigh_damping(const CaseConfig& config, const ModalBasis& basis) {
    if (!config.damping.zeta) {
        return {config.damping.alpha, config.damping.beta};
    }
    const auto [i, j] = config.damping.zeta_modes;
    if (std::max(i, j) > basis.mode_count()) {
        throw InputError(config.location_of("damping.zeta_modes"), "damping.zeta_modes",
                         "mode " + std::to_string(std::max(i, j)) + " is beyond the " +
                             std::to_string(basis.mode_count()) + " modes of the basis");
    }
    const auto& zeta = *config.damping.zeta;
    return RayleighDamping::from_ratios(std::sqrt(basis.eigenvalues(i - 1)), zeta[0],
                                        std::sqrt(basis.eigenvalues(j - 1)), zeta[1]);
}

}  // namespace pdamp
