#pragma once
// The small, coarse plate of tests/data/modal_small_plate.toml as the plate models' tests take
// it: its case, its coupling points and a load on the impact patch alone.

#include <filesystem>
#include <string>
#include <vector>

#include "pdamp/config/load.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/plate/coupling_points.hpp"
#include "pdamp/plate/plate_model.hpp"

namespace pdamp {

inline CaseConfig small_plate(const std::vector<std::string>& overrides = {}) {
    return load_case(
        std::filesystem::path(PDAMP_SOURCE_DIR) / "tests" / "data" / "modal_small_plate.toml",
        overrides);
}

/// The coupling points of the small plate (the container hangs under the bottom face).
inline CouplingGeometry geometry_of(const PlateSystem& system, const CaseConfig& config) {
    CouplingGeometry geometry;
    const Real half = config.plate.thickness / 2.0;
    geometry.container_patch_point =
        system.io.container ? system.io.container->reference_point : Vec3(0.0, 0.0, -half);
    geometry.container_origin = Vec3(
        0.0, 0.0, -half - config.container->wall_thickness - config.container->inner_height / 2);
    geometry.impact_rest_point = Vec3(0.0, 0.0, half);
    return geometry;
}

/// A vertical force on the impact patch, nothing else.
inline PlateLoads impact_load(Real force_z) {
    PlateLoads loads;
    loads.impact_force = Vec3(0.0, 0.0, force_z);
    return loads;
}

}  // namespace pdamp
