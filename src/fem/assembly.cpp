#include "pdamp/fem/assembly.hpp"

#include <algorithm>
#include <array>
#include <functional>

#include <Eigen/Geometry>

#include "pdamp/core/error.hpp"
#include "pdamp/mesh/topology.hpp"

namespace pdamp {
namespace {

// Compressed rows: for each node, the nodes it shares an element with (itself included),
// ascending.
struct NodeGraph {
    std::vector<Index> offsets;
    std::vector<Index> neighbours;
};

NodeGraph node_graph(const Tet10Mesh& mesh) {
    const Index n = mesh.node_count();
    std::vector<Index> element_offsets(static_cast<std::size_t>(n + 1), 0);
    for (Index e = 0; e < mesh.element_count(); ++e) {
        for (int a = 0; a < 10; ++a) {
            ++element_offsets[static_cast<std::size_t>(mesh.elements(a, e) + 1)];
        }
    }
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
        element_offsets[i + 1] += element_offsets[i];
    }
    std::vector<Index> incident(static_cast<std::size_t>(element_offsets.back()));
    std::vector<Index> fill(element_offsets.begin(), element_offsets.end() - 1);
    for (Index e = 0; e < mesh.element_count(); ++e) {
        for (int a = 0; a < 10; ++a) {
            incident[static_cast<std::size_t>(
                fill[static_cast<std::size_t>(mesh.elements(a, e))]++)] = e;
        }
    }
    NodeGraph graph;
    graph.offsets.reserve(static_cast<std::size_t>(n + 1));
    // A TET10 vertex of a structured mesh has up to ~65 neighbours, a mid-edge node fewer.
    graph.neighbours.reserve(static_cast<std::size_t>(40 * n));
    graph.offsets.push_back(0);
    std::vector<Index> scratch;
    for (Index node = 0; node < n; ++node) {
        scratch.clear();
        for (Index k = element_offsets[static_cast<std::size_t>(node)];
             k < element_offsets[static_cast<std::size_t>(node + 1)]; ++k) {
            const Index e = incident[static_cast<std::size_t>(k)];
            for (int a = 0; a < 10; ++a) {
                scratch.push_back(mesh.elements(a, e));
            }
        }
        std::sort(scratch.begin(), scratch.end());
        scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
        graph.neighbours.insert(graph.neighbours.end(), scratch.begin(), scratch.end());
        graph.offsets.push_back(static_cast<Index>(graph.neighbours.size()));
    }
    return graph;
}

// Adds element matrices into matrices sharing one compressed pattern.
class Scatterer {
  public:
    Scatterer(const SpMat& pattern, const DofMap& dofs, MatrixStorage storage)
        : m_outer(pattern.outerIndexPtr())
        , m_inner(pattern.innerIndexPtr())
        , m_dofs(dofs)
        , m_upper(storage == MatrixStorage::upper) {}

    /// values[k] += element(row, column) for each of the element's entries in the pattern.
    void add(const Eigen::Matrix<Index, 10, 1>& nodes, const Tet10Matrix& element,
             Real* values) const {
        std::array<std::array<int, 3>, 10> free{};
        for (int a = 0; a < 10; ++a) {
            for (int c = 0; c < 3; ++c) {
                free[static_cast<std::size_t>(a)][static_cast<std::size_t>(c)] =
                    m_dofs.free_dof(nodes[a], c);
            }
        }
        for (int b = 0; b < 10; ++b) {
            for (int cb = 0; cb < 3; ++cb) {
                const int j = free[static_cast<std::size_t>(b)][static_cast<std::size_t>(cb)];
                if (j < 0) {
                    continue;
                }
                const int* begin = m_inner + m_outer[j];
                const int* end = m_inner + m_outer[j + 1];
                for (int a = 0; a < 10; ++a) {
                    const auto& rows = free[static_cast<std::size_t>(a)];
                    // The rows of node a in column j are contiguous (free DOFs are numbered
                    // node by node): find the first, step through the others.
                    const int* p = nullptr;
                    for (int ca = 0; ca < 3; ++ca) {
                        const int r = rows[static_cast<std::size_t>(ca)];
                        if (r < 0 || (m_upper && r > j)) {
                            continue;
                        }
                        p = p == nullptr ? std::lower_bound(begin, end, r) : p + 1;
                        PDAMP_ASSERT(p != end && *p == r);
                        values[p - m_inner] += element(3 * a + ca, 3 * b + cb);
                    }
                }
            }
        }
    }

  private:
    const int* m_outer;
    const int* m_inner;
    const DofMap& m_dofs;
    bool m_upper;
};

void assemble_into(const Tet10Mesh& mesh, const DofMap& dofs, MatrixStorage storage,
                   std::vector<SpMat*> targets,
                   const std::function<void(const Tet10Coordinates&, std::vector<Tet10Matrix>&)>&
                       element_matrices) {
    const Scatterer scatter(*targets.front(), dofs, storage);
    std::vector<Tet10Matrix> local(targets.size());
    for (Index e = 0; e < mesh.element_count(); ++e) {
        element_matrices(mesh.element_coordinates(e), local);
        const Eigen::Matrix<Index, 10, 1> nodes = mesh.elements.col(e);
        for (std::size_t t = 0; t < targets.size(); ++t) {
            scatter.add(nodes, local[t], targets[t]->valuePtr());
        }
    }
}

}  // namespace

SpMat sparsity_pattern(const Tet10Mesh& mesh, const DofMap& dofs, MatrixStorage storage) {
    const NodeGraph graph = node_graph(mesh);
    const auto n = static_cast<int>(dofs.free_dof_count());
    // Two passes over the same loop, counting then filling, so the index arrays are allocated
    // once at their final size (on a 270k-DOF mesh they hold some 1.8e7 entries).
    const auto for_each_row = [&](int j, auto&& visit) {
        const Index node = dofs.free_to_full()[static_cast<std::size_t>(j)] / DofMap::dofs_per_node;
        for (Index k = graph.offsets[static_cast<std::size_t>(node)];
             k < graph.offsets[static_cast<std::size_t>(node + 1)]; ++k) {
            const Index other = graph.neighbours[static_cast<std::size_t>(k)];
            for (int c = 0; c < DofMap::dofs_per_node; ++c) {
                const int r = dofs.free_dof(other, c);
                if (r >= 0 && (storage == MatrixStorage::full || r <= j)) {
                    visit(r);
                }
            }
        }
    };
    SpMat pattern(n, n);
    int* outer = pattern.outerIndexPtr();
    outer[0] = 0;
    for (int j = 0; j < n; ++j) {
        int count = 0;
        for_each_row(j, [&](int) { ++count; });
        outer[j + 1] = outer[j] + count;
    }
    pattern.resizeNonZeros(outer[n]);
    int* inner = pattern.innerIndexPtr();
    for (int j = 0; j < n; ++j) {
        int* column = inner + outer[j];
        for_each_row(j, [&](int r) { *column++ = r; });
    }
    std::fill_n(pattern.valuePtr(), outer[n], Real{0});
    return pattern;
}

SpMat assemble_stiffness(const Tet10Mesh& mesh, const ElasticMaterial& material, const DofMap& dofs,
                         MatrixStorage storage) {
    SpMat k = sparsity_pattern(mesh, dofs, storage);
    assemble_into(mesh, dofs, storage, {&k},
                  [&](const Tet10Coordinates& x, std::vector<Tet10Matrix>& out) {
                      out[0] = tet10_stiffness(x, material);
                  });
    return k;
}

SpMat assemble_mass(const Tet10Mesh& mesh, Real density, const DofMap& dofs,
                    MatrixStorage storage) {
    SpMat m = sparsity_pattern(mesh, dofs, storage);
    assemble_into(mesh, dofs, storage, {&m},
                  [&](const Tet10Coordinates& x, std::vector<Tet10Matrix>& out) {
                      out[0] = tet10_mass(x, density);
                  });
    return m;
}

PlateMatrices assemble_stiffness_and_mass(const Tet10Mesh& mesh, const ElasticMaterial& material,
                                          const DofMap& dofs, MatrixStorage storage) {
    PlateMatrices result;
    result.stiffness = sparsity_pattern(mesh, dofs, storage);
    result.mass = result.stiffness;
    assemble_into(mesh, dofs, storage, {&result.stiffness, &result.mass},
                  [&](const Tet10Coordinates& x, std::vector<Tet10Matrix>& out) {
                      out[0] = tet10_stiffness(x, material);
                      out[1] = tet10_mass(x, material.density);
                  });
    return result;
}

VecX assemble_body_force(const Tet10Mesh& mesh, Real density, const Vec3& acceleration,
                         const DofMap& dofs) {
    VecX f = VecX::Zero(dofs.free_dof_count());
    for (Index e = 0; e < mesh.element_count(); ++e) {
        const Tet10Vector fe = tet10_body_force(mesh.element_coordinates(e), density, acceleration);
        for (int a = 0; a < 10; ++a) {
            for (int c = 0; c < 3; ++c) {
                const int i = dofs.free_dof(mesh.elements(a, e), c);
                if (i >= 0) {
                    f[i] += fe[3 * a + c];
                }
            }
        }
    }
    return f;
}

VecX assemble_face_traction(const Tet10Mesh& mesh, std::string_view face_set, const Vec3& traction,
                            const DofMap& dofs) {
    std::vector<bool> in_set(static_cast<std::size_t>(mesh.node_count()), false);
    for (const Index n : mesh.node_set(face_set)) {
        in_set[static_cast<std::size_t>(n)] = true;
    }
    VecX f = VecX::Zero(dofs.free_dof_count());
    for (const Tri6& face : boundary_faces(mesh)) {
        if (!std::all_of(face.begin(), face.end(),
                         [&](Index n) { return in_set[static_cast<std::size_t>(n)]; })) {
            continue;
        }
        // int N dA of the 6-node triangle: 0 at the vertices, A / 3 at the mid-edge nodes.
        const Real area = 0.5 * (mesh.nodes.col(face[1]) - mesh.nodes.col(face[0]))
                                    .cross(mesh.nodes.col(face[2]) - mesh.nodes.col(face[0]))
                                    .norm();
        for (std::size_t k = 3; k < 6; ++k) {
            for (int c = 0; c < 3; ++c) {
                const int i = dofs.free_dof(face[k], c);
                if (i >= 0) {
                    f[i] += area / 3.0 * traction[c];
                }
            }
        }
    }
    return f;
}

}  // namespace pdamp
