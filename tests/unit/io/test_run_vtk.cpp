// The ParaView frames of a run: a ball and particles as points, the plate's top face moved by
// its modal or full field, the container where the plate put it, and a collection of the
// frames.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pdamp/config/load.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/io/run_vtk.hpp"
#include "pdamp/io/timeseries_csv.hpp"
#include "pdamp/plate/full_plate.hpp"
#include "pdamp/plate/modal_plate.hpp"
#include "pdamp/plate/rigid_plate.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
        ++n;
    }
    return n;
}

TEST(RunVtk, PlateSurfaceCarriesTheModesOfTheTopFace) {
    const CaseConfig config = load_case(
        fs::path(PDAMP_SOURCE_DIR) / "configs" / "plate_bare.toml",
        {"mesh.nx=6", "mesh.ny=6", "mesh.nz=1", "modes.count=4", "damping.zeta_modes=[1, 2]"});
    const OfflineResult offline = compute_modes(config);
    const PlateSurface surface = plate_surface(offline);
    // A 6 x 6 box grid split in 6 tets a box gives 2 triangles a box on the top face.
    EXPECT_EQ(surface.triangles.size(), 72u);
    EXPECT_EQ(surface.rest.cols(), 13 * 13);
    EXPECT_EQ(surface.modes.cols(), 4);
    for (Index i = 0; i < surface.rest.cols(); ++i) {
        EXPECT_NEAR(surface.rest(2, i), config.plate.thickness / 2.0, 1e-12);
    }
    // The first mode's largest vertical motion on the face is at the centre.
    Index largest = 0;
    for (Index i = 0; i < surface.rest.cols(); ++i) {
        if (std::abs(surface.modes(3 * i + 2, 0)) > std::abs(surface.modes(3 * largest + 2, 0))) {
            largest = i;
        }
    }
    EXPECT_NEAR(surface.rest.col(largest).head<2>().norm(), 0.0, 1e-12);
}

TEST(RunVtk, FramesAndTheirCollection) {
    const fs::path folder = fs::temp_directory_path() / "pdamp_run_vtk_test";
    fs::remove_all(folder);
    PlateSurface surface;
    surface.rest = Eigen::Matrix<Real, 3, Eigen::Dynamic>::Zero(3, 6);
    surface.triangles = {Tri6{0, 1, 2, 3, 4, 5}};
    surface.modes = MatX::Zero(18, 1);
    const CaseConfig config = load_case(fs::path(PDAMP_SOURCE_DIR) / "configs" / "fig8b.toml");
    const ContainerGeometry geometry = ContainerGeometry::from_config(*config.container);
    DemWorld world(config.materials, geometry, config.container->wall_material);
    world.add_particle(Vec3(0, 0, -0.002), 0.002, "steel");
    world.add_particle(Vec3(0.01, 0, -0.002), 0.002, "steel");
    RunVtkWriter writer(folder, surface, geometry);
    const RigidPlate plate;
    writer.write_frame(0.0, world, plate);
    writer.write_frame(1e-3, world, plate);
    EXPECT_EQ(writer.frames(), 2);
    for (const char* file : {"particles_00001.vtp", "plate_00001.vtu", "container_00001.vtp"}) {
        EXPECT_TRUE(fs::exists(folder / file)) << file;
    }
    const std::string pvd = read_all(folder / "run.pvd");
    EXPECT_EQ(count(pvd, "<DataSet "), 6u);
    EXPECT_NE(pvd.find("timestep=\"0.001\" part=\"2\" file=\"container_00001.vtp\""),
              std::string::npos);
    const std::string particles = read_all(folder / "particles_00000.vtp");
    EXPECT_NE(particles.find("NumberOfPoints=\"2\""), std::string::npos);
    EXPECT_NE(particles.find("Name=\"radius\""), std::string::npos);
    EXPECT_NE(read_all(folder / "container_00000.vtp").find("NumberOfPolys=\"6\""),
              std::string::npos);
    fs::remove_all(folder);
}

/// The "displacement" point data of a plate_<n>.vtu, one vector a surface node.
std::vector<Vec3> written_displacements(const fs::path& file) {
    std::istringstream text(read_all(file));
    std::string line;
    while (std::getline(text, line) && line.find("Name=\"displacement\"") == std::string::npos) {
    }
    std::vector<Vec3> out;
    Vec3 v;
    while (text >> v.x() >> v.y() >> v.z()) {
        out.push_back(v);
    }
    return out;
}

// A full run's frame draws the plate's own nodal field: at the centre node of the top face it
// is what the centre sensor (the FE field interpolated at (0, 0)) reads, and it is not zero.
TEST(RunVtk, FullPlateFrameIsItsNodalDisplacement) {
    const CaseConfig config =
        load_case(fs::path(PDAMP_SOURCE_DIR) / "tests" / "data" / "modal_small_plate.toml");
    const PlateSurface surface = plate_surface(compute_modes(config));
    PlateSystem system = assemble_plate_system(config);
    CouplingGeometry geometry;
    const Real half = config.plate.thickness / 2.0;
    geometry.container_patch_point = system.io.container->reference_point;
    geometry.container_origin = Vec3(
        0.0, 0.0, -half - config.container->wall_thickness - config.container->inner_height / 2);
    geometry.impact_rest_point = Vec3(0.0, 0.0, half);
    const Real dt = 2e-5;
    FullPlate plate(std::move(system), RayleighDamping{}, geometry, {.dt = dt, .substeps = 1});
    // A 200 us half-sine push of the ball, then free ringing to 1 ms.
    for (int s = 0; s < 50; ++s) {
        PlateLoads loads;
        if (s < 10) {
            loads.impact_force = Vec3(0.0, 0.0, -300.0 * std::sin(pi * (s + 0.5) / 10.0));
        }
        plate.advance(loads, dt);
    }
    const fs::path folder = fs::temp_directory_path() / "pdamp_run_vtk_full_test";
    fs::remove_all(folder);
    RunVtkWriter writer(folder, surface, std::nullopt);
    const CaseConfig box = load_case(fs::path(PDAMP_SOURCE_DIR) / "configs" / "fig8b.toml");
    const ContainerGeometry container = ContainerGeometry::from_config(*box.container);
    const DemWorld world(box.materials, container, box.container->wall_material);
    writer.write_frame(plate.time(), world, plate);

    const std::vector<Vec3> written = written_displacements(folder / "plate_00000.vtu");
    ASSERT_EQ(static_cast<Index>(written.size()), surface.rest.cols());
    Index centre = -1;
    for (Index i = 0; i < surface.rest.cols(); ++i) {
        if (surface.rest.col(i).head<2>().norm() < 1e-12) {
            centre = i;
        }
    }
    ASSERT_GE(centre, 0);
    const Real sensor = plate.sensors().center_displacement;
    ASSERT_GT(std::abs(sensor), 1e-7);
    EXPECT_NEAR(written[static_cast<std::size_t>(centre)].z(), sensor, 1e-12 * std::abs(sensor));
    // Clamped edge nodes do not move; the face as a whole does.
    Real largest = 0.0;
    for (Index i = 0; i < surface.rest.cols(); ++i) {
        largest = std::max(largest, written[static_cast<std::size_t>(i)].norm());
        if (std::abs(std::abs(surface.rest(0, i)) - config.plate.length / 2) < 1e-12) {
            EXPECT_EQ(written[static_cast<std::size_t>(i)].norm(), 0.0);
        }
    }
    EXPECT_GE(largest, std::abs(sensor));
    fs::remove_all(folder);
}

}  // namespace
}  // namespace pdamp
