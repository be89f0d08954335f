#pragma once
// The plate as the DEM sees it: a few coupling points, never the plate's internals
// (DESIGN.md, "The plate/DEM interface"). The modal, full and rigid models implement it, so the
// coupling loop swaps one for another.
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

/// The plate's share of the energy ledger, J. input_work is the work the loads did on the
/// plate since the start (integral of load . velocity of its coupling point), so
/// input_work = kinetic + strain + dissipated_rayleigh (minus their initial values) is the
/// plate's own balance.
struct PlateEnergy {
    Real kinetic = 0.0;
    Real strain = 0.0;
    Real dissipated_rayleigh = 0.0;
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

    /// The coupling loop's look-ahead: the impactor is on the plate or strikes it soon. A model
    /// whose own step is long next to a contact may shorten it then (full_plate.hpp); by
    /// default it is ignored.
    virtual void set_impact_imminent(bool imminent) { static_cast<void>(imminent); }

  protected:
    PlateModel() = default;
    PlateModel(const PlateModel&) = default;
    PlateModel& operator=(const PlateModel&) = default;
};

}  // namespace pdamp
