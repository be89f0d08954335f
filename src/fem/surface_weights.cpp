#include "pdamp/fem/surface_weights.hpp"

#include <Eigen/Dense>

#include "pdamp/mesh/topology.hpp"

namespace pdamp {

VecX face_node_areas(const Tet10Mesh& mesh, std::string_view set_name) {
    VecX areas = VecX::Zero(mesh.node_count());
    const auto area = [&](Index a, Index b, Index c) {
        return 0.5 * (mesh.nodes.col(b) - mesh.nodes.col(a))
                         .cross(mesh.nodes.col(c) - mesh.nodes.col(a))
                         .norm();
    };
    for (const Tri6& f : boundary_faces_in(mesh, set_name)) {
        // The four linear sub-triangles of the 6-node triangle (vertices f[0..2], mid-edge
        // nodes f[3] = 0-1, f[4] = 1-2, f[5] = 2-0); each corner takes a third of each.
        const std::array<std::array<Index, 3>, 4> sub{
            {{f[0], f[3], f[5]}, {f[3], f[1], f[4]}, {f[5], f[4], f[2]}, {f[3], f[4], f[5]}}};
        for (const auto& t : sub) {
            const Real third = area(t[0], t[1], t[2]) / 3.0;
            for (const Index n : t) {
                areas[n] += third;
            }
        }
    }
    return areas;
}

}  // namespace pdamp
