#pragma once
// The coupling points' motion from their nine readouts (plate_model.hpp, "Frames and signs"),
// shared by every model that reads them off nodal or modal displacements (T u, T Phi q):
// rows 0-2 the container patch's translation t at its reference point c, rows 3-5 its small
// rotation theta, rows 6-8 the impact patch's translation.

#include "pdamp/core/types.hpp"
#include "pdamp/plate/plate_model.hpp"

namespace pdamp {

/// Where the coupling points sit on the undeformed plate, world frame.
struct CouplingGeometry {
    Vec3 container_patch_point = Vec3::Zero();  ///< c, where the basis's (t, theta) are taken
    Vec3 container_origin = Vec3::Zero();       ///< the container frame origin (cavity centre)
    Vec3 impact_rest_point = Vec3::Zero();      ///< impact patch centre on the top face
};

/// The readouts' layout (the rows of T, T Phi, and of the loads conjugate to them): the
/// container patch's (t, theta) first, then the impact patch's translation.
inline constexpr int container_patch_dofs = 6;
inline constexpr int impact_patch_dofs = 3;
inline constexpr int impact_patch_row = container_patch_dofs;
inline constexpr int coupling_dofs = container_patch_dofs + impact_patch_dofs;

using CouplingReadout = Eigen::Matrix<Real, coupling_dofs, 1>;

/// The container frame moved rigidly with the patch (rotation_from_vector(theta), its origin
/// carried about c) and the impact patch translated, written into `kinematics` (the sub-cycled
/// plates do this every DEM step: in place, the result is stored once and never copied).
/// This and coupling_load are inline: a call returning through memory stalled the coupling
/// loop on store forwarding.
[[gnu::always_inline]] inline void place_coupling_points(const CouplingGeometry& geometry,
                                                         const Real* displacement,
                                                         const Real* velocity,
                                                         PlateKinematics& kinematics) {
    const Eigen::Map<const Vec3> translation(displacement), theta(displacement + 3);
    const Eigen::Map<const Vec3> translation_velocity(velocity), omega(velocity + 3);
    // The rotation is used from a local: read back from `kinematics`, its entries would be
    // loaded across the stores that just wrote them (a store-forwarding stall).
    const Mat3 rotation = rotation_from_vector(theta);
    const Vec3 arm = rotation * (geometry.container_origin - geometry.container_patch_point);
    RigidMotion& container = kinematics.container;
    container.rotation = rotation;
    container.position = geometry.container_patch_point + translation + arm;
    container.velocity = translation_velocity + omega.cross(arm);
    container.angular_velocity = omega;
    kinematics.impact.rest_point = geometry.impact_rest_point;
    kinematics.impact.displacement = Eigen::Map<const Vec3>(displacement + impact_patch_row);
    kinematics.impact.velocity = Eigen::Map<const Vec3>(velocity + impact_patch_row);
}

[[nodiscard]] inline PlateKinematics coupling_kinematics(const CouplingGeometry& geometry,
                                                         const CouplingReadout& displacement,
                                                         const CouplingReadout& velocity) {
    PlateKinematics kinematics;
    place_coupling_points(geometry, displacement.data(), velocity.data(), kinematics);
    return kinematics;
}

/// The loads conjugate to the readouts: the container's force, its moment about the patch
/// point c (the DEM's is about the container origin o: M_c = M_o + (o - c) x F) and the
/// impact force. `patch_point` and `container_origin` are where they are now.
[[nodiscard]] inline CouplingReadout coupling_load(const PlateLoads& loads, const Vec3& patch_point,
                                                   const Vec3& container_origin) {
    CouplingReadout load;
    load.segment<3>(0) = loads.container.force;
    load.segment<3>(3) =
        loads.container.moment + (container_origin - patch_point).cross(loads.container.force);
    load.segment<impact_patch_dofs>(impact_patch_row) = loads.impact_force;
    return load;
}

/// The sub-cycling predictor both plate models use (modal_plate.hpp, full_plate.hpp): the mean
/// load of a plate step of `substeps` DEM steps after `done` of them, taking the loads so far
/// (their sum) and the current one held for the rest of the step. Exact at done == substeps.
/// V: a CouplingReadout, or one of its components.
template <class V>
[[nodiscard]] inline V predicted_mean_load(const V& sum_so_far, const V& current, int done,
                                           int substeps) {
    // The reciprocal does not wait for the loads: a division here would sit on the coupling
    // loop's critical path.
    const Real per_step = 1.0 / static_cast<Real>(substeps);
    return (sum_so_far + static_cast<Real>(substeps - done) * current) * per_step;
}

}  // namespace pdamp
