#include "pdamp/mesh/tet10_mesh.hpp"

#include <algorithm>
#include <string>

#include "pdamp/core/error.hpp"

namespace pdamp {

Tet10Coordinates Tet10Mesh::element_coordinates(Index e) const {
    Tet10Coordinates x;
    for (int a = 0; a < 10; ++a) {
        x.col(a) = nodes.col(elements(a, e));
    }
    return x;
}

bool Tet10Mesh::has_node_set(std::string_view name) const {
    return node_sets.find(name) != node_sets.end();
}

const std::vector<Index>& Tet10Mesh::node_set(std::string_view name) const {
    const auto it = node_sets.find(name);
    if (it == node_sets.end()) {
        std::string known;
        for (const auto& [set_name, set] : node_sets) {
            known += (known.empty() ? "" : ", ") + set_name;
        }
        throw RunError("mesh has no node set '" + std::string(name) +
                       "' (it has: " + (known.empty() ? std::string("none") : known) + ")");
    }
    return it->second;
}

namespace {

Tet10Mesh subset(const Tet10Mesh& mesh, const std::vector<Index>& listed, bool keep_listed) {
    std::vector<bool> keep(static_cast<std::size_t>(mesh.element_count()), !keep_listed);
    for (const Index e : listed) {
        keep[static_cast<std::size_t>(e)] = keep_listed;
    }
    Tet10Mesh part;
    part.nodes = mesh.nodes;
    part.elements.resize(10, std::count(keep.begin(), keep.end(), true));
    Index kept = 0;
    for (Index e = 0; e < mesh.element_count(); ++e) {
        if (keep[static_cast<std::size_t>(e)]) {
            part.elements.col(kept++) = mesh.elements.col(e);
        }
    }
    return part;
}

}  // namespace

Tet10Mesh Tet10Mesh::with_elements(const std::vector<Index>& listed) const {
    return subset(*this, listed, true);
}

Tet10Mesh Tet10Mesh::without_elements(const std::vector<Index>& listed) const {
    return subset(*this, listed, false);
}

}  // namespace pdamp
