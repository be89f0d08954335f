#include "pdamp/modal/basis_enrichment.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "pdamp/core/error.hpp"

namespace pdamp {

namespace {

/// r -= b (b^T M r) for the M-orthonormal columns of b.
void project_out(const SpMat& m, const MatX& b, MatX& r) {
    if (b.cols() == 0 || r.cols() == 0) {
        return;
    }
    const MatX mr = m * r;
    r.noalias() -= b * (b.transpose() * mr);
}

/// The M-orthonormal directions of span(r) not yet in span(modes, kept): r projected out of
/// both twice, each column scaled to unit M-norm as offered, then the Gram matrix's
/// eigendirections whose share of the norm is below the tolerance dropped.
MatX orthonormal_block(const SpMat& m, const MatX& modes, const MatX& kept, MatX r, Real tolerance,
                       Enrichment& out) {
    out.candidates += static_cast<int>(r.cols());
    if (r.cols() == 0) {
        return MatX(r.rows(), 0);
    }
    VecX scale = (r.transpose() * (m * r)).diagonal().cwiseMax(0.0).cwiseSqrt();
    std::vector<Index> offered;
    for (Index j = 0; j < r.cols(); ++j) {
        if (scale(j) > 0.0) {
            offered.push_back(j);
        } else {
            ++out.dropped;  // a load with no free DOF under it: nothing to add
        }
    }
    MatX x(r.rows(), static_cast<Index>(offered.size()));
    for (std::size_t j = 0; j < offered.size(); ++j) {
        x.col(static_cast<Index>(j)) = r.col(offered[j]) / scale(offered[j]);
    }
    for (int pass = 0; pass < 2; ++pass) {
        project_out(m, modes, x);
        project_out(m, kept, x);
    }
    // x^T M x = V S V^T; a direction's s is the square of the M-norm it keeps of unit offered
    // vectors, so sqrt(s) < tolerance means it was (to round-off) in the span already.
    if (x.cols() == 0) {
        return x;
    }
    const MatX gram = x.transpose() * (m * x);
    const Eigen::SelfAdjointEigenSolver<MatX> eigen(gram);
    std::vector<Index> keep;
    for (Index i = 0; i < gram.rows(); ++i) {
        const Real fraction = std::sqrt(std::max(eigen.eigenvalues()(i), 0.0));
        if (fraction >= tolerance) {
            keep.push_back(i);
            out.smallest_kept_fraction = out.smallest_kept_fraction > 0.0
                                             ? std::min(out.smallest_kept_fraction, fraction)
                                             : fraction;
        } else {
            ++out.dropped;
        }
    }
    MatX w(x.rows(), static_cast<Index>(keep.size()));
    for (std::size_t i = 0; i < keep.size(); ++i) {
        const Index c = keep[i];
        w.col(static_cast<Index>(i)) =
            x * eigen.eigenvectors().col(c) / std::sqrt(eigen.eigenvalues()(c));
    }
    // Dividing by a small sqrt(s) amplifies what round-off left in span(modes, kept): project
    // once more and re-orthonormalise (w^T M w is now I to about eps / s, so Cholesky is safe).
    project_out(m, modes, w);
    project_out(m, kept, w);
    if (w.cols() > 0) {
        const MatX g = w.transpose() * (m * w);
        const Eigen::LLT<MatX> llt(g);
        if (llt.info() != Eigen::Success) {
            throw RunError(
                "basis enrichment: the M-Gram matrix of a block is not positive "
                "definite after orthogonalisation");
        }
        w = llt.matrixU().solve<Eigen::OnTheRight>(w);
    }
    return w;
}

}  // namespace

const char* to_string(ModeEnrichment kind) {
    switch (kind) {
        case ModeEnrichment::none:
            return "none";
        case ModeEnrichment::residual_flexibility:
            return "residual_flexibility";
        case ModeEnrichment::ritz:
            return "ritz";
    }
    return "none";
}

Enrichment enrich_basis(const SpMat& k, const SpMat& m, const MatX& modes, const MatX& loads,
                        const StaticSolver& solve_static, const EnrichmentOptions& options) {
    Enrichment out;
    out.eigenvalues.resize(0);
    out.vectors.resize(m.rows(), 0);
    if (options.kind == ModeEnrichment::none || loads.cols() == 0) {
        return out;
    }
    if (loads.rows() != m.rows() || (modes.size() > 0 && modes.rows() != m.rows())) {
        throw RunError("basis enrichment: loads (" + std::to_string(loads.rows()) +
                       " rows) and modes (" + std::to_string(modes.rows()) + " rows) for " +
                       std::to_string(m.rows()) + " DOFs");
    }
    const int blocks = options.kind == ModeEnrichment::ritz ? std::max(options.blocks, 1) : 1;
    std::vector<Index> continued = options.continued_columns;
    if (continued.empty()) {
        for (Index j = 0; j < loads.cols(); ++j) {
            continued.push_back(j);
        }
    }
    std::vector<Index> others;
    for (Index j = 0; j < loads.cols(); ++j) {
        if (std::find(continued.begin(), continued.end(), j) == continued.end()) {
            others.push_back(j);
        }
    }
    const MatX statics = solve_static(loads);
    const auto columns = [&](const std::vector<Index>& which) {
        MatX picked(statics.rows(), static_cast<Index>(which.size()));
        for (std::size_t j = 0; j < which.size(); ++j) {
            if (which[j] < 0 || which[j] >= statics.cols()) {
                throw RunError("basis enrichment: continued column " + std::to_string(which[j]) +
                               " of " + std::to_string(statics.cols()) + " loads");
            }
            picked.col(static_cast<Index>(j)) = statics.col(which[j]);
        }
        return picked;
    };
    MatX q(m.rows(), 0);
    const auto append = [&](const MatX& block) {
        MatX grown(q.rows(), q.cols() + block.cols());
        grown << q, block;
        q = std::move(grown);
    };
    // The first block: the static response to every load, the continued ones first.
    MatX block = orthonormal_block(m, modes, q, columns(continued), options.drop_tolerance, out);
    append(block);
    append(orthonormal_block(m, modes, q, columns(others), options.drop_tolerance, out));
    for (int b = 1; b < blocks && block.cols() > 0; ++b) {
        block =
            orthonormal_block(m, modes, q, solve_static(m * block), options.drop_tolerance, out);
        append(block);  // an empty block: the Krylov sequence is exhausted
    }
    if (q.cols() == 0) {
        return out;
    }
    MatX reduced = q.transpose() * (k * q);
    reduced = 0.5 * (reduced + reduced.transpose()).eval();
    const Eigen::SelfAdjointEigenSolver<MatX> ritz(reduced);
    if (ritz.info() != Eigen::Success || !(ritz.eigenvalues()(0) > 0.0)) {
        throw RunError(
            "basis enrichment: the Rayleigh-Ritz of the appended vectors gives a "
            "non-positive w^2 (K is not positive definite on them)");
    }
    out.eigenvalues = ritz.eigenvalues();
    out.vectors = q * ritz.eigenvectors();
    return out;
}

}  // namespace pdamp
