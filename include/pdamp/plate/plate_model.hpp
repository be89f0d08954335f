#pragma once
// The plate as the DEM sees it: a few coupling points, never the plate's internals
// (docs/design.md, "The plate/DEM interface"). The modal, full and rigid models implement it, so
// the coupling loop swaps one for another.
//
// Frames and signs. World frame = plate frame: x, y in-plane from the plate centre, z up
// through the thickness, top face (struck by the impactor) at z = +h/2. All vectors are in world
// axes, SI units.
// - Container: `PlateKinematics::container` places the container frame (its origin at the
//   centre of the cavity, its z along the container axis; see dem/container.hpp) and gives the
//   velocity of that origin and the angular velocity. The plate's 6 container DOFs are the
//   translation of the origin and the small rotation vector theta: rotation =
//   rotation_from_vector(theta) (to first order I + [theta]x).
// - Impact patch: `impact.rest_point` is the patch centre on the undeformed top face; the
//   surface the impactor touches is the plane through rest_point + displacement with normal +z
//   (the patch's 3 DOFs are a translation; its tilt is second order for the contact).
// - Loads are what the DEM exerts ON the plate: the wrench on the container (force, and moment
//   about the container frame origin at its current position) and the force on the impact
//   patch. A downward push of the bed on the container floor is a force with negative z.
// - Sensors: the centre displacement and velocity along +z (up positive), absolute (the
//   preloaded equilibrium is not subtracted here).
//
// Timing (staggered, one call per DEM step dt; `world` is a DemWorld, dem/world.hpp):
//     PlateLoads loads{world.container_wrench(), world.plate_force()};  // evaluated at t_n
//     plate.advance(loads, dt);             // t_n -> t_n + dt, loads HELD over the step
//     const PlateKinematics& k = plate.kinematics();                    // at t_n + dt
//     world.set_container_motion(k.container);
//     world.set_plate_surface(k.impact.point(), k.impact.velocity);
//     world.step(dt);                       // DEM t_n -> t_n + dt, walls at t_n + dt
// advance() treats the loads as constant over [t_n, t_n + dt] (what the modal model's exact
// damped-SDOF propagator assumes); kinematics() and sensors() always describe the current
// time().

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "pdamp/core/types.hpp"
#include "pdamp/dem/rigid_motion.hpp"

namespace pdamp {

struct ImpactPatch {
    Vec3 rest_point = Vec3::Zero();    ///< patch centre on the undeformed top face, m
    Vec3 displacement = Vec3::Zero();  ///< weighted mean displacement of the patch, m
    Vec3 velocity = Vec3::Zero();      ///< m/s

    [[nodiscard]] Vec3 point() const { return rest_point + displacement; }
};

/// Where the coupling points are and how they move, at the plate's current time.
struct PlateKinematics {
    RigidMotion container;
    ImpactPatch impact;
};

/// What the DEM exerts on the plate over one step.
struct PlateLoads {
    Wrench container;                  ///< on the container; moment about its frame origin
    Vec3 impact_force = Vec3::Zero();  ///< on the impact patch, N
};

struct PlateSensors {
    Real center_displacement = 0.0;  ///< m, +z up
    Real center_velocity = 0.0;      ///< m/s
};

/// What an implicit plate solver cost and how it stepped, for the run's summary (the full
/// model's factorisation and FEM steps; the other models have no such solver).
struct PlateSolverStats {
    Index dofs = 0;
    Index nnz_factor = 0;        ///< nnz(L) of the effective stiffness
    Real fem_dt_s = 0.0;         ///< the usual FEM step
    Real impact_fem_dt_s = 0.0;  ///< the FEM step during impacts (the usual one without)
    int substeps = 0;            ///< DEM steps per usual FEM step
    Index fem_steps = 0;
    Index impact_fem_steps = 0;  ///< of which at the impact's step
    Real factorise_s = 0.0;
    Real solve_s = 0.0;          ///< the one solve per FEM step, all steps
    Real matrix_vector_s = 0.0;  ///< the K du, M du products, all steps
};

/// The plate's share of the energy ledger, J. input_work is the work the loads did on the
/// plate since the start (integral of load . velocity of its coupling point), so
/// input_work = kinetic + strain + dissipated_rayleigh + truncated_band (minus their initial
/// values) is the plate's own balance. truncated_band is the work the impact did on the modal
/// plate's impact residual: the energy it put into the plate's modes above the basis, which
/// the model follows over the residual's window and then lets go (modal_plate.hpp); zero for
/// the full and rigid plates.
struct PlateEnergy {
    Real kinetic = 0.0;
    Real strain = 0.0;
    Real dissipated_rayleigh = 0.0;
    Real truncated_band = 0.0;
    Real input_work = 0.0;
};

class PlateModel {
  public:
    virtual ~PlateModel() = default;

    /// "modal", "full" or "rigid".
    [[nodiscard]] virtual std::string_view name() const = 0;

    [[nodiscard]] virtual Real time() const = 0;
    [[nodiscard]] virtual const PlateKinematics& kinematics() const = 0;
    [[nodiscard]] virtual PlateSensors sensors() const = 0;
    [[nodiscard]] virtual PlateEnergy energy() const = 0;

    /// Advances from time() to time() + dt with `loads` held constant over the step.
    virtual void advance(const PlateLoads& loads, Real dt) = 0;

    /// The static equilibrium under `loads` held for ever, at rest (the preload: u0 = K^-1 T^T W
    /// or its modal form); the energy ledger restarts from it. Only between whole plate steps.
    virtual void set_static_state(const PlateLoads& loads) = 0;

    /// DEM steps per plate step (1: the plate steps with the DEM); a run of whole plate steps
    /// ends with the plate's state and energy() exact.
    [[nodiscard]] virtual int substeps() const { return 1; }

    /// How many DEM steps ahead the model wants to hear of an impact (set_impact_imminent);
    /// 0: it does not.
    [[nodiscard]] virtual int impact_look_ahead_steps() const { return 0; }

    /// The coupling loop's look-ahead: the impactor is on the plate or strikes it soon. A model
    /// whose own step is long next to a contact may shorten it then (full_plate.hpp); by
    /// default it is ignored.
    virtual void set_impact_imminent(bool imminent) { static_cast<void>(imminent); }

    /// The reduced coordinates, for output and checks: the modal model's q; empty for models
    /// that have none.
    [[nodiscard]] virtual std::span<const Real> reduced_coordinates() const { return {}; }

    /// Where the plate's energy sits, for a run that stops on a blow-up ("basis vector 30
    /// (137814 Hz) holds 0.62 J"); empty for models that cannot say.
    [[nodiscard]] virtual std::string energy_holder() const { return {}; }

    /// The implicit solver's cost and steps; nullopt for models without one.
    [[nodiscard]] virtual std::optional<PlateSolverStats> solver_stats() const {
        return std::nullopt;
    }

  protected:
    PlateModel() = default;
    PlateModel(const PlateModel&) = default;
    PlateModel& operator=(const PlateModel&) = default;
};

}  // namespace pdamp
