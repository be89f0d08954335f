#pragma once
// The coupling points' motion from their nine readouts (plate_model.hpp, "Frames and signs"),
// shared by every model that reads them off nodal or modal displacements (T u, T Phi q):
// rows 0-2 the container patch's translation t at its reference point c, rows 3-5 its small
// rotation theta, rows 6-8 the impact patch's translation.

#include "pdamp/core/types.hpp"
#include "pdamp/plate/plate_model.hpp"

namespace pdamp {

/// Where the coupling points sit on the undeformed plate, world frame.
struct ModalPlateGeometry {
    Vec3 container_patch_point = Vec3::Zero();  ///< c, where the basis's (t, theta) are taken
    Vec3 container_origin = Vec3::Zero();       ///< the container frame origin (cavity centre)
    Vec3 impact_rest_point = Vec3::Zero();      ///< impact patch centre on the top face
};

using CouplingReadout = Eigen::Matrix<Real, 9, 1>;

/// The container frame moved rigidly with the patch (rotation_from_vector(theta), its origin
/// carried about c) and the impact patch translated.
[[nodiscard]] PlateKinematics coupling_kinematics(const ModalPlateGeometry& geometry,
                                                  const CouplingReadout& displacement,
                                                  const CouplingReadout& velocity);

/// The loads conjugate to the readouts: the container's force, its moment about the patch
/// point c (the DEM's is about the container origin o: M_c = M_o + (o - c) x F) and the
/// impact force. `patch_point` and `container_origin` are where they are now.
[[nodiscard]] CouplingReadout coupling_load(const PlateLoads& loads, const Vec3& patch_point,
                                            const Vec3& container_origin);

/// The sub-cycling predictor both plate models use (modal_plate.hpp, full_plate.hpp): the mean
/// load of a plate step of `substeps` DEM steps after `done` of them, taking the loads so far
/// (their sum) and the current one held for the rest of the step. Exact at done == substeps.
[[nodiscard]] inline CouplingReadout predicted_mean_load(const CouplingReadout& sum_so_far,
                                                         const CouplingReadout& current, int done,
                                                         int substeps) {
    return (sum_so_far + static_cast<Real>(substeps - done) * current) /
           static_cast<Real>(substeps);
}

}  // namespace pdamp
