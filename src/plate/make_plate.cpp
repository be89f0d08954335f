#include "pdamp/plate/make_plate.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/plate/full_plate.hpp"
#include "pdamp/plate/rigid_plate.hpp"
#include "pdamp/plate/surrogate_plate.hpp"

namespace pdamp {
namespace {

/// DEM steps per plate step of about plate_dt (0: one); at least one.
int substeps_of(Real plate_dt, Real dt) {
    return std::max(1, static_cast<int>(std::llround(plate_dt / dt)));
}

std::unique_ptr<ModalPlate> make_modal_plate(const CaseConfig& config, const ModalBasis& basis,
                                             const PlateDamping& damping,
                                             const CouplingGeometry& geometry, Real dt,
                                             Real coupling_rate_limit, Real longest_plate_dt_s) {
    // The vectors the coupling cannot follow at this step are left out (coupled_modes.hpp).
    const ModalBasis coupled =
        coupled_basis(basis, case_coupled_modes(config, basis, dt, coupling_rate_limit));
    // Those past w H = 1 for the plate step H step with the DEM (modal_plate.hpp, "Vectors too
    // fast for the plate step"). The DEM sees the container on one pose ramp per plate step, and on
    // the interpolant every DEM step while the ball is on the plate or about to strike it
    // (modal_plate.hpp, "Pose ramps").
    const int substeps = modal_plate_substeps(config, dt, longest_plate_dt_s);
    return std::make_unique<ModalPlate>(coupled, damping, geometry, substeps, substeps);
}

std::unique_ptr<FullPlate> make_full_plate(const CaseConfig& config, const RayleighDamping& damping,
                                           const CouplingGeometry& geometry, Real dt) {
    const auto [substeps, impact_substeps] = full_plate_substeps(config, dt);
    return std::make_unique<FullPlate>(
        assemble_plate_system(config), damping, geometry,
        FullPlateOptions{.dt = dt, .substeps = substeps, .impact_substeps = impact_substeps});
}

}  // namespace

CoupledModes case_coupled_modes(const CaseConfig& config, const ModalBasis& basis, Real dt,
                                Real rate_limit) {
    // Against the ball's contact at the DEM step only: the vectors a plate step is too long for
    // step with the DEM (modal_plate.hpp), none is left out for it.
    return coupled_modes(basis, impact_contact_stiffness(config), dt, rate_limit);
}

Real longest_modal_plate_dt(Real shortest_contact_time_s) {
    return shortest_contact_time_s > 0.0 ? shortest_contact_time_s / pi
                                         : std::numeric_limits<Real>::infinity();
}

int modal_plate_substeps(const CaseConfig& config, Real dt, Real longest_plate_dt_s) {
    const int asked = substeps_of(config.time.modal_dt, dt);
    const Real allowed = std::floor(longest_plate_dt_s / dt);
    return allowed < asked ? std::max(1, static_cast<int>(allowed)) : asked;
}

FullPlateSubsteps full_plate_substeps(const CaseConfig& config, Real dt) {
    // A FEM step of one DEM step holds the load of the step's start over it, with no in-step
    // response to the current load: an explicit coupling, which the stiff local response of
    // the impact patch under the ball makes unstable. From two on, each sub-step's predicted
    // end responds to its own load.
    const auto fem_substeps = [&](Real fem_dt, const char* key) {
        const int n = substeps_of(fem_dt, dt);
        if (n < 2) {
            throw InputError(config.location_of(std::string("time.") + key),
                             std::string("time.") + key,
                             "a FEM step of one DEM step is unstable at the impact patch; "
                             "expected at least two DEM steps: from " +
                                 std::to_string(1.5 * dt * 1e6) +
                                 " us on (it is rounded to whole DEM steps of " +
                                 std::to_string(dt * 1e6) + " us)");
        }
        return n;
    };
    // With impact steps, the usual step is a whole number of them (full_plate.hpp).
    FullPlateSubsteps steps;
    steps.substeps = fem_substeps(config.time.full_dt, "full_dt");
    if (config.time.full_impact_dt > 0.0) {
        steps.impact_substeps = fem_substeps(config.time.full_impact_dt, "full_impact_dt");
        steps.substeps = substeps_of(static_cast<Real>(steps.substeps), steps.impact_substeps) *
                         steps.impact_substeps;
    }
    return steps;
}

CouplingGeometry coupling_geometry(const CaseConfig& config, const ModalBasis& basis) {
    const Real half_thickness = config.plate.thickness / 2.0;
    CouplingGeometry geometry;
    geometry.container_patch_point =
        basis.container.size() > 0 ? basis.container_reference : Vec3(0.0, 0.0, -half_thickness);
    geometry.container_origin = Vec3(0.0, 0.0, -half_thickness);
    if (config.container) {
        geometry.container_origin.z() -=
            config.container->wall_thickness + config.container->inner_height / 2.0;
    }
    geometry.impact_rest_point = Vec3(config.impactor.x, config.impactor.y, half_thickness);
    return geometry;
}

std::unique_ptr<PlateModel> make_plate(PlateModelKind kind, const CaseConfig& config,
                                       const ModalBasis& basis, const PlateDamping& damping,
                                       const CouplingGeometry& geometry, Real dt,
                                       const Wrench& preload, Real coupling_rate_limit,
                                       Real longest_modal_dt_s) {
    std::unique_ptr<PlateModel> plate;
    switch (kind) {
        case PlateModelKind::modal:
            plate = make_modal_plate(config, basis, damping, geometry, dt, coupling_rate_limit,
                                     longest_modal_dt_s);
            break;
        case PlateModelKind::full:
            plate = make_full_plate(config, full_plate_damping(config, basis), geometry, dt);
            break;
        case PlateModelKind::surrogate:
            throw RunError(
                "make_plate: the surrogate plate needs its effective field "
                "(make_surrogate_plate)");
        case PlateModelKind::rigid: {
            RigidMotion pose;
            pose.position = geometry.container_origin;
            plate = std::make_unique<RigidPlate>(pose, geometry.impact_rest_point);
            break;
        }
    }
    plate->set_static_state({preload, Vec3::Zero()});
    return plate;
}

std::unique_ptr<PlateModel> make_surrogate_plate(const ModalBasis& basis,
                                                 const PlateDamping& damping,
                                                 const CouplingGeometry& geometry,
                                                 const EffectiveFieldTable& table) {
    // The plate steps with the DEM (here the ball's step): the bed's force is solved against
    // each exact modal step (plate/surrogate_plate.hpp).
    const Real f1 = basis.frequencies_hz(0);
    const Real riding = f1 / std::sqrt(1.0 + table.bed_mass_kg / basis.m1_kg);
    DescribingFunction describing(
        std::clamp(riding, table.frequencies_hz.front(), table.frequencies_hz.back()),
        table.frequencies_hz.front(), table.frequencies_hz.back());
    auto plate = std::make_unique<SurrogatePlate>(ModalPlate(basis, damping, geometry, 1, 1), table,
                                                  describing);
    plate->set_static_state({});
    return plate;
}

}  // namespace pdamp
