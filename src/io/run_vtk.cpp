#include "pdamp/io/run_vtk.hpp"

#include <map>
#include <string>

#include <fmt/format.h>

#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/plate/full_plate.hpp"
#include "pdamp/plate/modal_plate.hpp"

namespace pdamp {
namespace {

constexpr int vtk_quadratic_triangle = 22;

using Buffer = fmt::memory_buffer;

void append_points(Buffer& out, const std::vector<Vec3>& points) {
    fmt::format_to(std::back_inserter(out),
                   "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
                   "format=\"ascii\">\n");
    for (const Vec3& p : points) {
        fmt::format_to(std::back_inserter(out), "{} {} {}\n", p.x(), p.y(), p.z());
    }
    fmt::format_to(std::back_inserter(out), "</DataArray></Points>\n");
}

template <class Values>
void append_array(Buffer& out, const char* type, const char* name, int components,
                  const Values& values) {
    fmt::format_to(std::back_inserter(out),
                   "<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
                   "format=\"ascii\">\n",
                   type, name, components);
    for (const auto& value : values) {
        fmt::format_to(std::back_inserter(out), "{}\n", value);
    }
    fmt::format_to(std::back_inserter(out), "</DataArray>\n");
}

void append_vectors(Buffer& out, const char* name, const std::vector<Vec3>& values) {
    fmt::format_to(std::back_inserter(out),
                   "<DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"3\" "
                   "format=\"ascii\">\n",
                   name);
    for (const Vec3& v : values) {
        fmt::format_to(std::back_inserter(out), "{} {} {}\n", v.x(), v.y(), v.z());
    }
    fmt::format_to(std::back_inserter(out), "</DataArray>\n");
}

std::string particles_vtp(const DemWorld& world) {
    const Particles& p = world.particles();
    std::vector<Vec3> points(p.position), velocity(p.velocity);
    std::vector<Real> radius(p.radius);
    std::vector<int> kind(p.position.size(), 0);
    if (const auto& ball = world.impactor()) {
        points.push_back(ball->position);
        velocity.push_back(ball->velocity);
        radius.push_back(ball->radius);
        kind.push_back(1);
    }
    const std::size_t n = points.size();
    Buffer out;
    fmt::format_to(std::back_inserter(out),
                   "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
                   "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\"{}\" "
                   "NumberOfVerts=\"{}\">\n",
                   n, n);
    append_points(out, points);
    fmt::format_to(std::back_inserter(out),
                   "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n");
    append_array(out, "Float64", "radius", 1, radius);
    append_vectors(out, "velocity", velocity);
    append_array(out, "Int32", "kind", 1, kind);
    fmt::format_to(std::back_inserter(out), "</PointData>\n<Verts>\n");
    std::vector<std::size_t> connectivity(n), offsets(n);
    for (std::size_t i = 0; i < n; ++i) {
        connectivity[i] = i;
        offsets[i] = i + 1;
    }
    append_array(out, "Int64", "connectivity", 1, connectivity);
    append_array(out, "Int64", "offsets", 1, offsets);
    fmt::format_to(std::back_inserter(out), "</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n");
    return fmt::to_string(out);
}

/// The surface nodes' displacements (3 a node) of the plate as it is now: the modal field
/// (T_top Phi) q of a modal plate, the nodal field u of a full one (at its last whole FEM step),
/// zero for a rigid plate.
VecX surface_displacement(const PlateSurface& surface, const PlateModel& plate) {
    const Index n = surface.rest.cols();
    VecX displacement = VecX::Zero(3 * n);
    if (const auto* modal = dynamic_cast<const ModalPlate*>(&plate)) {
        const VecX& q = modal->modal_coordinates();
        if (q.size() > 0 && surface.modes.cols() == q.size()) {
            displacement = surface.modes * q;
        }
    } else if (const auto* full = dynamic_cast<const FullPlate*>(&plate)) {
        const VecX& u = full->displacement();
        if (u.size() != surface.readout.cols()) {
            throw RunError("vtk: the full plate has " + std::to_string(u.size()) +
                           " DOFs, not the surface's mesh (" +
                           std::to_string(surface.readout.cols()) + ")");
        }
        displacement = surface.readout * u;
    }
    return displacement;
}

std::string plate_vtu(const PlateSurface& surface, const VecX& displacement) {
    const Index n = surface.rest.cols();
    std::vector<Vec3> points(static_cast<std::size_t>(n)), moved(static_cast<std::size_t>(n));
    for (Index i = 0; i < n; ++i) {
        moved[static_cast<std::size_t>(i)] = displacement.segment<3>(3 * i);
        points[static_cast<std::size_t>(i)] = surface.rest.col(i) + displacement.segment<3>(3 * i);
    }
    Buffer out;
    fmt::format_to(std::back_inserter(out),
                   "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
                   "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"{}\" "
                   "NumberOfCells=\"{}\">\n",
                   n, surface.triangles.size());
    append_points(out, points);
    fmt::format_to(std::back_inserter(out), "<PointData Vectors=\"displacement\">\n");
    append_vectors(out, "displacement", moved);
    fmt::format_to(std::back_inserter(out), "</PointData>\n<Cells>\n");
    std::vector<Index> connectivity, offsets;
    std::vector<int> types(surface.triangles.size(), vtk_quadratic_triangle);
    for (const Tri6& triangle : surface.triangles) {
        connectivity.insert(connectivity.end(), triangle.begin(), triangle.end());
        offsets.push_back(static_cast<Index>(connectivity.size()));
    }
    append_array(out, "Int64", "connectivity", 1, connectivity);
    append_array(out, "Int64", "offsets", 1, offsets);
    append_array(out, "UInt8", "types", 1, types);
    fmt::format_to(std::back_inserter(out),
                   "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
    return fmt::to_string(out);
}

/// The cavity's walls as polygons: a box's six faces, or a cylinder's wall (32 panels), floor
/// and lid, placed by the container's current pose.
std::string container_vtp(const ContainerGeometry& geometry, const RigidMotion& pose) {
    std::vector<Vec3> points;
    std::vector<std::vector<Index>> polygons;
    if (geometry.shape == ContainerShape::box) {
        const Vec3 half(geometry.length / 2, geometry.width / 2, geometry.height / 2);
        for (int k = 0; k < 8; ++k) {
            points.push_back(
                pose.to_world(Vec3((k & 1 ? 1 : -1) * half.x(), (k & 2 ? 1 : -1) * half.y(),
                                   (k & 4 ? 1 : -1) * half.z())));
        }
        polygons = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                    {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    } else {
        constexpr int panels = 32;
        const Real r = geometry.diameter / 2;
        for (int k = 0; k < panels; ++k) {
            const Real angle = 2.0 * pi * k / panels;
            for (const Real z : {-geometry.height / 2, geometry.height / 2}) {
                points.push_back(pose.to_world(Vec3(r * std::cos(angle), r * std::sin(angle), z)));
            }
        }
        std::vector<Index> floor, lid;
        for (int k = 0; k < panels; ++k) {
            const Index next = (k + 1) % panels;
            polygons.push_back({2 * k, 2 * next, 2 * next + 1, 2 * k + 1});
            floor.push_back(2 * k);
            lid.push_back(2 * k + 1);
        }
        polygons.push_back(floor);
        polygons.push_back(lid);
    }
    Buffer out;
    fmt::format_to(std::back_inserter(out),
                   "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
                   "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\"{}\" "
                   "NumberOfPolys=\"{}\">\n",
                   points.size(), polygons.size());
    append_points(out, points);
    std::vector<Index> connectivity, offsets;
    for (const auto& polygon : polygons) {
        connectivity.insert(connectivity.end(), polygon.begin(), polygon.end());
        offsets.push_back(static_cast<Index>(connectivity.size()));
    }
    fmt::format_to(std::back_inserter(out), "<Polys>\n");
    append_array(out, "Int64", "connectivity", 1, connectivity);
    append_array(out, "Int64", "offsets", 1, offsets);
    fmt::format_to(std::back_inserter(out), "</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n");
    return fmt::to_string(out);
}

}  // namespace

PlateSurface plate_surface(const OfflineResult& offline) {
    const Tet10Mesh& mesh = offline.mesh;
    PlateSurface surface;
    std::map<Index, Index> local;  // mesh node -> surface node
    std::vector<Index> nodes;
    for (const Tri6& face : boundary_faces_in(mesh, "top")) {
        Tri6 triangle;
        for (std::size_t a = 0; a < face.size(); ++a) {
            const auto [entry, inserted] =
                local.try_emplace(face[a], static_cast<Index>(nodes.size()));
            if (inserted) {
                nodes.push_back(face[a]);
            }
            triangle[a] = entry->second;
        }
        surface.triangles.push_back(triangle);
    }
    const auto n = static_cast<Index>(nodes.size());
    surface.rest.resize(3, n);
    std::vector<Triplet> picks;
    for (Index i = 0; i < n; ++i) {
        const Index node = nodes[static_cast<std::size_t>(i)];
        surface.rest.col(i) = mesh.nodes.col(node);
        for (int c = 0; c < 3; ++c) {
            const int dof = offline.dofs.free_dof(node, c);
            if (dof >= 0) {
                picks.emplace_back(static_cast<int>(3 * i + c), dof, 1.0);
            }
        }
    }
    SpMat on_free_dofs(static_cast<int>(3 * n), static_cast<int>(offline.dofs.free_dof_count()));
    on_free_dofs.setFromTriplets(picks.begin(), picks.end());
    surface.readout = offline.tie ? offline.tie->restrict_operator(on_free_dofs) : on_free_dofs;
    surface.modes = surface.readout * offline.eigen.modes;
    return surface;
}

RunVtkWriter::RunVtkWriter(std::filesystem::path folder, PlateSurface surface,
                           std::optional<ContainerGeometry> container)
    : m_folder(std::move(folder)), m_surface(std::move(surface)), m_container(container) {}

void RunVtkWriter::write_frame(Real time_s, const DemWorld& world, const PlateModel& plate) {
    const int frame = frames();
    const std::string suffix = fmt::format("{:05d}", frame);
    write_file_atomically(m_folder / ("particles_" + suffix + ".vtp"), particles_vtp(world));
    write_file_atomically(m_folder / ("plate_" + suffix + ".vtu"),
                          plate_vtu(m_surface, surface_displacement(m_surface, plate)));
    if (m_container) {
        write_file_atomically(m_folder / ("container_" + suffix + ".vtp"),
                              container_vtp(*m_container, world.container_motion()));
    }
    m_times.push_back(time_s);

    Buffer pvd;
    fmt::format_to(std::back_inserter(pvd),
                   "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
                   "<Collection>\n");
    for (std::size_t k = 0; k < m_times.size(); ++k) {
        const std::string name = fmt::format("{:05d}", k);
        const char* parts[] = {"particles_", "plate_", "container_"};
        const char* extensions[] = {".vtp", ".vtu", ".vtp"};
        for (int part = 0; part < (m_container ? 3 : 2); ++part) {
            fmt::format_to(std::back_inserter(pvd),
                           "<DataSet timestep=\"{}\" part=\"{}\" file=\"{}{}{}\"/>\n", m_times[k],
                           part, parts[part], name, extensions[part]);
        }
    }
    fmt::format_to(std::back_inserter(pvd), "</Collection>\n</VTKFile>\n");
    write_file_atomically(m_folder / "run.pvd", fmt::to_string(pvd));
}

}  // namespace pdamp
