#include "pdamp/fem/rigid_tie.hpp"

#include <algorithm>
#include <string>

#include <Eigen/Eigenvalues>

#include "pdamp/core/error.hpp"

namespace pdamp {
namespace {

// Whether the points span a plane at least: the second moment about their centroid has at
// most one (near-)zero principal value. Collinear points leave a rotation undetermined.
bool spans_a_plane(const Tet10Mesh& mesh, const std::vector<Index>& nodes) {
    if (nodes.size() < 3) {
        return false;
    }
    Vec3 centroid = Vec3::Zero();
    for (const Index n : nodes) {
        centroid += mesh.nodes.col(n);
    }
    centroid /= static_cast<Real>(nodes.size());
    Mat3 second = Mat3::Zero();
    for (const Index n : nodes) {
        const Vec3 r = mesh.nodes.col(n) - centroid;
        second += r * r.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(second);
    return eigen.eigenvalues()(1) > 1e-10 * eigen.eigenvalues()(2);
}

}  // namespace

RigidTie make_rigid_tie(const Tet10Mesh& mesh, const DofMap& dofs, std::vector<Index> nodes,
                        const Vec3& reference_point) {
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    for (const Index n : nodes) {
        if (dofs.is_clamped(n)) {
            throw InputError("the rigid attachment ties node " + std::to_string(n) +
                             ", which is clamped: the container would be clamped with it; "
                             "keep the footprint off the clamped faces");
        }
    }
    if (!spans_a_plane(mesh, nodes)) {
        throw InputError("the rigid attachment's " + std::to_string(nodes.size()) +
                         " nodes do not span a plane: the container's rotation about their "
                         "line is undetermined; enlarge the footprint or refine the mesh");
    }

    const Index free = dofs.free_dof_count();
    std::vector<bool> tied(static_cast<std::size_t>(free), false);
    for (const Index n : nodes) {
        for (int c = 0; c < 3; ++c) {
            tied[static_cast<std::size_t>(dofs.free_dof(n, c))] = true;
        }
    }
    const auto tied_count = static_cast<Index>(3 * nodes.size());
    const Index columns = free - tied_count + 6;
    const Index master = columns - 6;

    std::vector<Triplet> entries;
    entries.reserve(static_cast<std::size_t>(master + 3 * tied_count));
    Index next = 0;
    for (Index d = 0; d < free; ++d) {
        if (!tied[static_cast<std::size_t>(d)]) {
            entries.emplace_back(static_cast<int>(d), static_cast<int>(next++), 1.0);
        }
    }
    // u_i = t + theta x r_i: row c of [I  -[r_i]x] is e_c for t and (r_i x e_c)^T for theta
    // (theta x r . e_c = theta . (r x e_c)).
    for (const Index n : nodes) {
        const Vec3 r = mesh.nodes.col(n) - reference_point;
        for (int c = 0; c < 3; ++c) {
            const auto row = static_cast<int>(dofs.free_dof(n, c));
            entries.emplace_back(row, static_cast<int>(master + c), 1.0);
            const Vec3 arm = r.cross(Vec3::Unit(c));
            for (int k = 0; k < 3; ++k) {
                if (arm(k) != 0.0) {
                    entries.emplace_back(row, static_cast<int>(master + 3 + k), arm(k));
                }
            }
        }
    }
    RigidTie tie;
    tie.nodes = std::move(nodes);
    tie.reference_point = reference_point;
    tie.expansion.resize(static_cast<int>(free), static_cast<int>(columns));
    tie.expansion.setFromTriplets(entries.begin(), entries.end());
    tie.expansion.makeCompressed();
    return tie;
}

SpMat RigidTie::condense(const SpMat& a) const {
    const SpMat pt = expansion.transpose();
    const SpMat product = pt * (a * expansion);
    SpMat symmetric = 0.5 * (product + SpMat(product.transpose()));
    symmetric.makeCompressed();
    return symmetric;
}

SpMat RigidTie::restrict_operator(const SpMat& r) const {
    SpMat restricted = r * expansion;
    restricted.makeCompressed();
    return restricted;
}

SpMat RigidTie::master_operator() const {
    SpMat selector(6, static_cast<int>(dof_count()));
    std::vector<Triplet> entries;
    for (int k = 0; k < 6; ++k) {
        entries.emplace_back(k, static_cast<int>(master_dof(k)), 1.0);
    }
    selector.setFromTriplets(entries.begin(), entries.end());
    return selector;
}

}  // namespace pdamp
