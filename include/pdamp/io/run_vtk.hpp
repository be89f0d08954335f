#pragma once
// ParaView output of a run (output.vtk_interval > 0): in DIR/vtk/, one frame every interval,
//
//   particles_<n>.vtp   the spheres and the ball as points, with radius, velocity and kind
//                       (0 particle, 1 ball): show them with ParaView's Point Gaussian or Glyph
//                       filter scaled by radius
//   plate_<n>.vtu       the plate's top face as 6-node triangles on the deformed geometry, with
//                       the displacement: the modal field (T_top Phi) q of a modal run, the
//                       nodal field u of a full run (its state at the last whole FEM step, at
//                       most time.full_dt before the frame: inside a FEM step only the coupling
//                       points are interpolated), zero for a rigid plate; both include the
//                       preload's static sag, as the modal coordinates do
//   container_<n>.vtp   the container's cavity walls where the plate has carried them
//   run.pvd             the collection of all frames with their times (open this one)
//
// VTK XML, ASCII; every file written atomically, run.pvd rewritten after each frame so an
// interrupted run keeps a valid collection.
//
//     RunVtkWriter vtk(dir / "vtk", plate_surface(compute_modes(config)), geometry);
//     vtk.write_frame(t, world, plate);

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pdamp/dem/container.hpp"
#include "pdamp/dem/world.hpp"
#include "pdamp/mesh/topology.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/plate/plate_model.hpp"

namespace pdamp {

/// The plate's top face for drawing: its nodes, 6-node triangles and the modes on its nodes.
struct PlateSurface {
    Eigen::Matrix<Real, 3, Eigen::Dynamic> rest;  ///< 3 x surface nodes
    std::vector<Tri6> triangles;                  ///< indices into rest's columns
    MatX modes;  ///< (3 surface nodes) x modes: rows 3 i + c, mass-normalised
    /// (3 surface nodes) x system DOFs: the surface's displacements (rows 3 i + c, zero at
    /// clamped nodes) off a full plate's displacement vector, which lives on the system's
    /// DOFs (modal/offline_stage.hpp, PlateSystem).
    SpMat readout;
};

/// The top face of the offline stage's mesh, with its modes and its readout.
[[nodiscard]] PlateSurface plate_surface(const OfflineResult& offline);

class RunVtkWriter {
  public:
    /// No container files for a bare plate (container absent).
    RunVtkWriter(std::filesystem::path folder, PlateSurface surface,
                 std::optional<ContainerGeometry> container);

    /// Writes one frame at run time t (the surface deformed by the modal or full plate's
    /// field; undeformed for a rigid plate) and rewrites run.pvd. RunError when a full plate's
    /// mesh is not the surface's.
    void write_frame(Real time_s, const DemWorld& world, const PlateModel& plate);

    [[nodiscard]] int frames() const { return static_cast<int>(m_times.size()); }

  private:
    std::filesystem::path m_folder;
    PlateSurface m_surface;
    std::optional<ContainerGeometry> m_container;
    std::vector<Real> m_times;
};

}  // namespace pdamp
