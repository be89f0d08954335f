#pragma once
// The plate model a case asks for, built and put in static equilibrium under the settled bed's
// wrench (the preload of docs/design.md's "Simulation phases"), so that nothing rings before the
// ball strikes.
//
//     const CouplingGeometry geometry = coupling_geometry(config, basis);
//     std::unique_ptr<PlateModel> plate =
//         make_plate(PlateModelKind::modal, config, basis, damping, geometry, dt, preload);

#include <limits>
#include <memory>

#include "pdamp/config/case_config.hpp"
#include "pdamp/modal/modal_basis.hpp"
#include "pdamp/plate/coupled_modes.hpp"
#include "pdamp/plate/effective_field.hpp"
#include "pdamp/plate/modal_plate.hpp"
#include "pdamp/plate/plate_damping.hpp"
#include "pdamp/plate/plate_model.hpp"

namespace pdamp {

/// Where the coupling points sit on the undeformed plate. The container hangs under the plate
/// centre, its lid bonded to the bottom face: the cavity centre lies a wall and half the
/// cavity below the face's centre. The basis gives the container patch's motion at the
/// patch's weighted centroid (the face centre on a symmetric mesh).
[[nodiscard]] CouplingGeometry coupling_geometry(const CaseConfig& config, const ModalBasis& basis);

/// The longest modal plate step the case's contacts allow: each sub-step predicts its load held
/// for the rest of the plate step H, so the loads obey the interpolant's rule for the vectors
/// (w H <= 1, modal_plate.hpp) with the shortest contact T_c as half a period of its contact
/// oscillator, w_c = pi / T_c: H <= T_c / pi (infinity without a contact).
[[nodiscard]] Real longest_modal_plate_dt(Real shortest_contact_time_s);

/// DEM steps per modal plate step: time.modal_dt rounded to whole DEM steps of `dt`, at most
/// `longest_plate_dt_s` (longest_modal_plate_dt) and at least one. The vectors past w H = 1
/// step with the DEM (modal_plate.hpp, "Vectors too fast for the plate step").
[[nodiscard]] int modal_plate_substeps(const CaseConfig& config, Real dt, Real longest_plate_dt_s);

/// The basis vectors the case's modal plate keeps at the DEM step `dt` (coupled_modes.hpp),
/// against the ball's Hertz contact.
[[nodiscard]] CoupledModes case_coupled_modes(const CaseConfig& config, const ModalBasis& basis,
                                              Real dt, Real rate_limit = max_coupling_rate);

/// DEM steps per FEM step of the full model, usual and during impacts (0: none).
struct FullPlateSubsteps {
    int substeps = 1;
    int impact_substeps = 0;
};
/// time.full_dt and time.full_impact_dt rounded to whole DEM steps of `dt`, the usual step a
/// whole number of impact steps; InputError naming the key of a step under two DEM steps.
[[nodiscard]] FullPlateSubsteps full_plate_substeps(const CaseConfig& config, Real dt);

/// The `kind` of plate for the case, stepping every `substeps()` DEM steps of `dt` (the case's
/// time.modal_dt or time.full_dt, rounded to whole DEM steps), in static equilibrium under
/// `preload` on the container. The full model is assembled from the case's mesh; the rigid one
/// holds the container at `geometry.container_origin`; the full one takes of `damping` what it
/// can exactly (full_plate_damping). The modal model keeps the basis vectors the coupling
/// follows at `dt` (coupled_modes.hpp, under `coupling_rate_limit`) and steps at most
/// `longest_modal_dt_s` (longest_modal_plate_dt). InputError for a plate step the model cannot
/// take (naming the time key) or a damping law it cannot take (naming the damping key).
[[nodiscard]] std::unique_ptr<PlateModel> make_plate(
    PlateModelKind kind, const CaseConfig& config, const ModalBasis& basis,
    const PlateDamping& damping, const CouplingGeometry& geometry, Real dt, const Wrench& preload,
    Real coupling_rate_limit = max_coupling_rate,
    Real longest_modal_dt_s = std::numeric_limits<Real>::infinity());

/// The surrogate plate (plate/surrogate_plate.hpp): the modal plate stepping with the DEM and
/// the damper's effective field `table`, in static equilibrium under the bed's weight. The
/// describing function starts at the riding bed's frequency f1 / sqrt(1 + M_p / m1), within
/// the table's frequencies.
[[nodiscard]] std::unique_ptr<PlateModel> make_surrogate_plate(const ModalBasis& basis,
                                                               const PlateDamping& damping,
                                                               const CouplingGeometry& geometry,
                                                               const EffectiveFieldTable& table);

}  // namespace pdamp
