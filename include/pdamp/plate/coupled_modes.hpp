#pragma once
// Which basis vectors the staggered coupling can follow at the DEM step (plate_model.hpp,
// "Timing"). Each mode is advanced exactly under a load held over the step, but the ball's
// contact force is the DEM's, from the positions at the step's start: an explicit coupling.
// A mode i of the mass-normalised basis carries, at the impact patch, the modal mass
// 1 / |phi_i|^2 (phi_i the patch's three readouts per unit q_i) on the modal stiffness w_i^2;
// the ball's Hertz contact adds the spring k_c in series, so that the mode moves against the
// ball at about
//
//     Omega_i = dt sqrt(w_i^2 + k_c |phi_i|^2)    (radians per DEM step),
//
// and, like any explicit scheme, the coupled step grows it once Omega_i nears 2 (central
// differences' limit; Belytschko, Liu and Moran, "Nonlinear Finite Elements", 6.3), and
// already by a per cent a step near 1 with the load held over the step. A vector past
// max_coupling_rate is left out of the online model. Such vectors appear where a tie stiffens
// the plate under the ball: with the container attached rigidly (RBE2), the plate's thickness
// between the impact patch and the tied footprint becomes a layer on a rigid floor, whose
// quarter-wave compression (c_L / 4h, 138 kHz for 5 mm of PMMA) and shear (97 kHz) the basis
// holds as vectors of tens of milligrams at the patch. The ball's contact lasts tens of their
// periods: they would follow it quasi-statically, and what is lost with them is their share
// of the patch's static compliance, which the run reports (static_compliance_share).
//
// With an impact residual (modal/impact_residual.hpp) one rule holds: the plate under the ball
// is the kept vectors plus the residual, and the residual is what the full mesh does beyond
// the basis's eigenmodes less the kept enrichment vectors' own response. An enrichment vector
// left out is then not lost: the residual's kernel, built on the coupled basis, no longer takes
// it out, and its fitted band (the full model's own response) moves the patch in its place.
// A left-out eigenmode is lost, and its share is what static_compliance_share reports.
//
//     const CoupledModes band = coupled_modes(basis, impact_contact_stiffness(config), dt);
//     ModalPlate plate(coupled_basis(basis, band), damping, geometry);

#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/types.hpp"
#include "pdamp/modal/modal_basis.hpp"

namespace pdamp {

/// The largest Omega_i = dt sqrt(w_i^2 + k_c |phi_i|^2) a kept vector may have: a coupled
/// period of 2 pi DEM steps, where the scheme's growth stays below a per mille a step.
inline constexpr Real max_coupling_rate = 1.0;

/// Past this share of the impact patch's static compliance in the left-out vectors, the run
/// warns: the contact is then measurably stiffer than the basis's.
inline constexpr Real max_left_out_compliance_share = 0.01;

struct CoupledModes {
    std::vector<Index> kept;      ///< basis columns the online model keeps, ascending
    std::vector<Index> left_out;  ///< the others, ascending
    VecX coupling_rate;           ///< Omega_i per basis vector, radians per DEM step
    /// What the left-out vectors held of the impact patch's vertical static compliance that
    /// nothing else holds, sum over them of phi_z^2 / w^2 over the sum over all vectors (0: none
    /// left out); with an impact residual, over the left-out eigenmodes only.
    Real static_compliance_share = 0.0;
};

/// The tangent stiffness of the ball's Hertz contact on the plate at the largest overlap of
/// the impact (dem/hertz.hpp: dF/dd = (3/2) k_N d_max^{1/2}), N/m; 0 without an impactor.
[[nodiscard]] Real impact_contact_stiffness(const CaseConfig& config);

/// The basis's vectors split by `rate_limit` (max_coupling_rate; infinity keeps them all, for
/// studies of the coupling itself) at the DEM step `dt` against a contact of stiffness
/// `contact_stiffness_n_per_m` on the impact patch. A sub-cycled plate leaves out nothing more:
/// the vectors its plate step is too long for step with the DEM (modal_plate.hpp).
[[nodiscard]] CoupledModes coupled_modes(const ModalBasis& basis, Real contact_stiffness_n_per_m,
                                         Real dt, Real rate_limit = max_coupling_rate);

/// The basis of the kept vectors only (its coupling blocks, eigenvalues and frequencies);
/// `basis` itself when nothing is left out.
[[nodiscard]] ModalBasis coupled_basis(const ModalBasis& basis, const CoupledModes& band);

}  // namespace pdamp
