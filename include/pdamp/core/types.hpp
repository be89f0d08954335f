#pragma once
// The scalar, index and linear-algebra types every pdamp module shares.

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace pdamp {

using Real = double;
using Index = std::int64_t;

using Vec2 = Eigen::Matrix<Real, 2, 1>;
using Vec3 = Eigen::Matrix<Real, 3, 1>;
using Mat3 = Eigen::Matrix<Real, 3, 3>;
using Vec6 = Eigen::Matrix<Real, 6, 1>;
using Mat6 = Eigen::Matrix<Real, 6, 6>;
using VecX = Eigen::Matrix<Real, Eigen::Dynamic, 1>;
using MatX = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;

/// Sparse matrices are compressed-column with 32-bit indices: what CHOLMOD's int interface takes,
/// and enough for the meshes pdamp runs (a 1M-DOF TET10 plate has about 6e7 non-zeros).
using SpMat = Eigen::SparseMatrix<Real, Eigen::ColMajor, int>;
using Triplet = Eigen::Triplet<Real, int>;

}  // namespace pdamp
