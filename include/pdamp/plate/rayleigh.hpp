#pragma once
// Rayleigh damping, C = alpha M + beta K: the study's damping of the plate, in one place for
// both plate models.
//
// Its modal ratios, for M-orthonormal vectors that keep K diagonal (eigenmodes and the
// enrichment's Ritz vectors alike), are
//
//     zeta_i = alpha / (2 w_i) + beta w_i / 2,
//
// which the modal plate integrates per vector (modal_plate.hpp). The full plate uses C itself
// in its trapezoidal step of length H (full_plate.hpp): the effective stiffness
//
//     K_eff = K + (2 / H) C + (4 / H^2) M = (1 + 2 beta / H) K + (4 / H^2 + 2 alpha / H) M,
//
// and the energy the step dissipates, du^T C du / H (the trapezoidal rule's energy identity).
// A case gives alpha and beta, or two ratios at two modes of its basis (damping.zeta,
// damping.zeta_modes), from which they follow once the basis's frequencies are known.
//
//     const RayleighDamping damping = rayleigh_damping(config, basis);
//     damping.ratio(std::sqrt(basis.eigenvalues(0)));  // zeta_1

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/types.hpp"
#include "pdamp/modal/modal_basis.hpp"

namespace pdamp {

struct RayleighDamping {
    Real alpha = 0.0;  ///< 1/s, the mass-proportional part
    Real beta = 0.0;   ///< s, the stiffness-proportional part

    /// zeta = alpha / (2 w) + beta w / 2.
    [[nodiscard]] Real ratio(Real omega) const {
        return alpha / (2.0 * omega) + beta * omega / 2.0;
    }

    /// The alpha, beta that give damping ratios zeta1, zeta2 at w1 != w2. InputError for
    /// frequencies that are not two distinct positive ones.
    [[nodiscard]] static RayleighDamping from_ratios(Real omega1, Real zeta1, Real omega2,
                                                     Real zeta2);

    /// The coefficients of K and M in the trapezoidal rule's effective stiffness for a step of
    /// h seconds: K_eff = stiffness K + mass M.
    struct EffectiveCoefficients {
        Real stiffness = 1.0;
        Real mass = 0.0;
    };
    [[nodiscard]] EffectiveCoefficients trapezoidal_coefficients(Real h) const {
        return {1.0 + 2.0 * beta / h, 4.0 / (h * h) + 2.0 * alpha / h};
    }

    /// du^T C du / h, the energy a trapezoidal step of h dissipates, from du^T M du and
    /// du^T K du.
    [[nodiscard]] Real dissipated_over_step(Real du_mass_du, Real du_stiffness_du, Real h) const {
        return (alpha * du_mass_du + beta * du_stiffness_du) / h;
    }
};

/// The case's Rayleigh damping: damping.alpha and damping.beta as given, or the pair that
/// gives damping.zeta at damping.zeta_modes of the basis. InputError naming damping.zeta_modes
/// for a mode beyond the basis.
[[nodiscard]] RayleighDamping rayleigh_damping(const CaseConfig& config, const ModalBasis& basis);

}  // namespace pdamp
