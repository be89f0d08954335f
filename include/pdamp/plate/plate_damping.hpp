#pragma once
// The plate's damping law, what the plate models are given (damping.model):
//
//   rayleigh  C = alpha M + beta K (rayleigh.hpp), the study's choice: zeta_i = alpha / (2 w_i)
//             + beta w_i / 2, which grows without bound above the two fitted modes;
//   modal     one ratio zeta_all for every vector of the reduced basis: a constant loss factor
//             eta = 2 zeta, as PMMA has (about 0.03-0.06) over the band of an impact.
//
// The modal plate takes either (a ratio per vector, and per oscillator of the impact residual).
// The full plate takes a damping matrix, and a constant modal ratio has none that is sparse:
// it runs "modal" only at zeta_all = 0, where it is exactly no damping
// (full_plate_damping).
//
//     const PlateDamping damping = plate_damping(config, basis);
//     damping.ratio(omega);

#include "pdamp/config/case_config.hpp"
#include "pdamp/modal/modal_basis.hpp"
#include "pdamp/plate/rayleigh.hpp"

namespace pdamp {

struct PlateDamping {
    DampingModel model = DampingModel::rayleigh;
    RayleighDamping rayleigh;
    Real zeta_all = 0.0;

    PlateDamping() = default;
    /// Rayleigh's (implicit: a RayleighDamping is a damping law).
    PlateDamping(const RayleighDamping& rayleigh_damping)  // NOLINT(google-explicit-constructor)
        : rayleigh(rayleigh_damping) {}
    [[nodiscard]] static PlateDamping modal(Real zeta) {
        PlateDamping damping;
        damping.model = DampingModel::modal;
        damping.zeta_all = zeta;
        return damping;
    }

    /// The damping ratio of a vector (or an oscillator) of angular frequency omega, rad/s.
    [[nodiscard]] Real ratio(Real omega) const {
        return model == DampingModel::modal ? zeta_all : rayleigh.ratio(omega);
    }
};

/// The case's damping law against its basis (Rayleigh's from its keys, rayleigh_damping).
[[nodiscard]] PlateDamping plate_damping(const CaseConfig& config, const ModalBasis& basis);

/// The damping matrix the full plate can take for the case: Rayleigh's, or none for "modal" at
/// zeta_all = 0. InputError naming damping.zeta_all for a modal ratio above zero, which has no
/// sparse damping matrix.
[[nodiscard]] RayleighDamping full_plate_damping(const CaseConfig& config, const ModalBasis& basis);

}  // namespace pdamp
