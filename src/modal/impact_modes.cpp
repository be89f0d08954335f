#include "pdamp/modal/impact_modes.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "pdamp/core/error.hpp"

namespace pdamp {

namespace {

/// x minus its M-projection on the M-orthonormal columns of b, twice; b's M-images given
/// (blocks of the sequence's storage, by reference: a copy would cost more than the solve).
void orthogonalise(Eigen::Ref<const MatX> b, Eigen::Ref<const MatX> mass_b, VecX& x) {
    if (b.cols() == 0) {
        return;
    }
    for (int pass = 0; pass < 2; ++pass) {
        const VecX coefficients = mass_b.transpose() * x;
        x.noalias() -= b * coefficients;
    }
}

}  // namespace

ImpactModes impact_modes(const SpMat& k, const SpMat& m, const MatX& eigenmodes,
                         const VecX& statics, const ShiftedSolve& solve,
                         const ImpactModesOptions& options) {
    const Index n = m.rows();
    if (statics.size() != n || (eigenmodes.size() > 0 && eigenmodes.rows() != n)) {
        throw RunError("impact modes: a static response of " + std::to_string(statics.size()) +
                       " values and modes of " + std::to_string(eigenmodes.rows()) + " rows for " +
                       std::to_string(n) + " DOFs");
    }
    const MatX mass_modes = m * eigenmodes;
    MatX q(n, std::max(options.steps, 1));
    MatX mass_q(n, q.cols());
    Index count = 0;
    VecX x = statics;
    for (int step = 0; step < options.steps; ++step) {
        const Real offered = std::sqrt(std::max(x.dot(m * x), 0.0));
        if (!(offered > 0.0)) {
            break;
        }
        x /= offered;
        orthogonalise(eigenmodes, mass_modes, x);
        orthogonalise(q.leftCols(count), mass_q.leftCols(count), x);
        VecX mass_x = m * x;
        const Real kept = std::sqrt(std::max(x.dot(mass_x), 0.0));
        if (kept < options.drop_tolerance) {
            break;  // the sequence is exhausted: the load reaches no further direction
        }
        x /= kept;
        mass_x /= kept;
        q.col(count) = x;
        mass_q.col(count) = mass_x;
        ++count;
        if (step + 1 < options.steps) {
            x = solve(mass_x);
        }
    }
    ImpactModes out;
    out.offered = static_cast<int>(count);
    if (count == 0) {
        out.eigenvalues.resize(0);
        out.vectors.resize(n, 0);
        out.residuals.resize(0);
        return out;
    }
    q.conservativeResize(Eigen::NoChange, count);
    mass_q.conservativeResize(Eigen::NoChange, count);
    const MatX& basis = q;
    const MatX stiff_basis = k * basis;
    MatX reduced = basis.transpose() * stiff_basis;
    reduced = 0.5 * (reduced + reduced.transpose()).eval();
    const Eigen::SelfAdjointEigenSolver<MatX> ritz(reduced);
    if (ritz.info() != Eigen::Success || !(ritz.eigenvalues()(0) > 0.0)) {
        throw RunError(
            "impact modes: the Rayleigh-Ritz gives a non-positive w^2 (K is not positive "
            "definite on the Lanczos vectors)");
    }
    // Residuals from the reduced products: K z = (K Q) y, M z = (M Q) y.
    const MatX stiff_z = stiff_basis * ritz.eigenvectors();
    const MatX mass_z = mass_q * ritz.eigenvectors();
    std::vector<Index> kept;
    std::vector<Real> residuals;
    for (Index j = 0; j < count; ++j) {
        const Real theta = ritz.eigenvalues()(j);
        const Real scale = stiff_z.col(j).norm();
        const Real residual =
            (stiff_z.col(j) - theta * mass_z.col(j)).norm() / (scale > 0.0 ? scale : 1.0);
        if (residual <= options.residual_tolerance) {
            kept.push_back(j);
            residuals.push_back(residual);
        }
    }
    const auto size = static_cast<Index>(kept.size());
    out.eigenvalues.resize(size);
    out.residuals.resize(size);
    out.vectors.resize(n, size);
    for (Index c = 0; c < size; ++c) {
        const Index j = kept[static_cast<std::size_t>(c)];
        out.eigenvalues(c) = ritz.eigenvalues()(j);
        out.residuals(c) = residuals[static_cast<std::size_t>(c)];
        out.vectors.col(c) = basis * ritz.eigenvectors().col(j);
    }
    return out;
}

}  // namespace pdamp
