#include "pdamp/fem/dof_map.hpp"

#include <limits>

#include "pdamp/core/error.hpp"

namespace pdamp {

DofMap::DofMap(Index node_count, const std::vector<Index>& clamped_nodes)
    : m_node_count(node_count)
    , m_full_to_free(static_cast<std::size_t>(dofs_per_node * node_count), 0) {
    if (dofs_per_node * node_count > std::numeric_limits<int>::max()) {
        throw RunError("mesh too large for 32-bit sparse indices: " +
                       std::to_string(dofs_per_node * node_count) + " DOFs");
    }
    for (const Index n : clamped_nodes) {
        if (n < 0 || n >= node_count) {
            throw RunError("clamped node " + std::to_string(n) + " is not a mesh node");
        }
        for (int c = 0; c < dofs_per_node; ++c) {
            m_full_to_free[static_cast<std::size_t>(full_dof(n, c))] = -1;
        }
    }
    int next = 0;
    for (std::size_t d = 0; d < m_full_to_free.size(); ++d) {
        if (m_full_to_free[d] == 0) {
            m_full_to_free[d] = next++;
            m_free_to_full.push_back(static_cast<Index>(d));
        }
    }
}

MatX DofMap::expand(const Eigen::Ref<const MatX>& free) const {
    PDAMP_ASSERT(free.rows() == free_dof_count());
    MatX full = MatX::Zero(full_dof_count(), free.cols());
    for (std::size_t i = 0; i < m_free_to_full.size(); ++i) {
        full.row(m_free_to_full[i]) = free.row(static_cast<Index>(i));
    }
    return full;
}

MatX DofMap::restrict_to_free(const Eigen::Ref<const MatX>& full) const {
    PDAMP_ASSERT(full.rows() == full_dof_count());
    MatX free(free_dof_count(), full.cols());
    for (std::size_t i = 0; i < m_free_to_full.size(); ++i) {
        free.row(static_cast<Index>(i)) = full.row(m_free_to_full[i]);
    }
    return free;
}

}  // namespace pdamp
