#include "pdamp/modal/plate_interface.hpp"

#include <algorithm>
#include <limits>

#include "pdamp/core/error.hpp"

namespace pdamp {

PlanarRegion container_footprint(const ContainerConfig& container) {
    const Real wall = 2.0 * container.wall_thickness;
    if (container.shape == ContainerShape::cylinder) {
        return PlanarRegion::circle(Vec2::Zero(), 0.5 * (container.inner_diameter + wall));
    }
    return PlanarRegion::rectangle(Vec2::Zero(), container.inner_length + wall,
                                   container.inner_width + wall);
}

PlateInterface make_plate_interface(const Tet10Mesh& mesh, const DofMap& dofs,
                                    const CaseConfig& config) {
    PlateInterface io;
    if (config.container) {
        const ContainerConfig& c = *config.container;
        // A meshed box moves the DEM's cavity with its floor's outer face (the box is stiff:
        // its walls and lid follow within a fraction of the plate's own bending).
        const bool meshed = c.attachment == ContainerAttachment::meshed;
        io.container = make_rigid_patch(mesh, dofs, meshed ? "container_floor" : "bottom",
                                        container_footprint(c));
        // The container hangs under the bottom face: its centre of mass half its outer height
        // below it, its walls lumped into a closed shell of the outer size. (A meshed box
        // carries its own mass in M; this body is then not used.)
        const Real bottom =
            meshed ? mesh.nodes(2, mesh.node_set("bottom").front()) : mesh.nodes.row(2).minCoeff();
        const Real height = c.inner_height + 2.0 * c.wall_thickness;
        const Vec3 centre(0.0, 0.0, bottom - 0.5 * height);
        const PlanarRegion footprint = container_footprint(c);
        io.container_body =
            c.shape == ContainerShape::cylinder
                ? cylinder_shell_inertia(c.mass, centre, 2.0 * footprint.radius, height)
                : box_shell_inertia(c.mass, centre, footprint.length, footprint.width, height);
    }

    const Vec2 impact_point(config.impactor.x, config.impactor.y);
    io.impact_radius = 0.5 * config.impactor.diameter;
    const auto& top = mesh.node_set("top");
    Real nearest = std::numeric_limits<Real>::infinity();
    for (const Index node : top) {
        nearest = std::min(nearest, (mesh.nodes.col(node).head<2>() - impact_point).norm());
    }
    if (!(nearest <= io.impact_radius)) {
        io.impact_radius = nearest * (1.0 + 1e-6);  // the nearest node(s): the mesh is coarse
    }
    io.impact =
        make_mean_patch(mesh, dofs, "top", PlanarRegion::circle(impact_point, io.impact_radius));

    io.sensor_point = Vec2::Zero();
    io.sensor = point_sensor(mesh, dofs, "top", io.sensor_point);
    return io;
}

}  // namespace pdamp
