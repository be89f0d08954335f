#include "pdamp/mesh/tet10_mesh.hpp"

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

}  // namespace pdamp
