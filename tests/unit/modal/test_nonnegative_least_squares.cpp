// Lawson-Hanson non-negative least squares: it recovers a non-negative solution exactly, and
// where the unconstrained solution has negative entries its answer satisfies the Karush-Kuhn-
// Tucker conditions of the constrained problem (an independent check of optimality).

#include <cmath>

#include <Eigen/QR>
#include <gtest/gtest.h>

#include "pdamp/modal/nonnegative_least_squares.hpp"

namespace pdamp {
namespace {

/// A reproducible matrix of entries in (-1, 1) (a linear congruential generator).
MatX pseudo_random(Index rows, Index cols, unsigned seed) {
    MatX a(rows, cols);
    unsigned state = seed;
    for (Index j = 0; j < cols; ++j) {
        for (Index i = 0; i < rows; ++i) {
            state = state * 1664525u + 1013904223u;
            a(i, j) = static_cast<Real>(state >> 8) / static_cast<Real>(1u << 24) * 2.0 - 1.0;
        }
    }
    return a;
}

TEST(NonnegativeLeastSquares, RecoversANonnegativeSolutionExactly) {
    MatX a = pseudo_random(30, 12, 7);
    // Columns of very different sizes, as (1 - cos w t) / w^2 are over a frequency grid.
    for (Index j = 0; j < a.cols(); ++j) {
        a.col(j) *= std::pow(10.0, static_cast<Real>(j) - 6.0);
    }
    VecX truth = VecX::Zero(12);
    truth << 0.0, 2.0, 0.0, 0.5, 3.0, 0.0, 0.0, 1.5, 0.0, 0.2, 0.0, 4.0;
    for (Index j = 0; j < 12; ++j) {
        truth(j) /= std::pow(10.0, static_cast<Real>(j) - 6.0);
    }
    const NnlsResult fit = nonnegative_least_squares(a, a * truth);
    ASSERT_TRUE(fit.converged);
    for (Index j = 0; j < 12; ++j) {
        EXPECT_NEAR(fit.x(j), truth(j), 1e-9 * truth.cwiseAbs().maxCoeff()) << "entry " << j;
    }
    EXPECT_LT(fit.residual, 1e-9 * (a * truth).norm());
}

TEST(NonnegativeLeastSquares, SatisfiesTheOptimalityConditionsWhereTheBoundIsActive) {
    const MatX a = pseudo_random(25, 10, 11);
    const VecX b = pseudo_random(25, 1, 5).col(0);
    const VecX unconstrained = a.colPivHouseholderQr().solve(b);
    ASSERT_LT(unconstrained.minCoeff(), 0.0);  // the bound matters for this problem
    const NnlsResult fit = nonnegative_least_squares(a, b);
    ASSERT_TRUE(fit.converged);
    const VecX gradient = a.transpose() * (b - a * fit.x);  // minus the objective's gradient / 2
    const Real tolerance = 1e-10 * a.norm() * b.norm();
    int active = 0;
    for (Index j = 0; j < a.cols(); ++j) {
        EXPECT_GE(fit.x(j), 0.0);
        if (fit.x(j) > 0.0) {
            EXPECT_NEAR(gradient(j), 0.0, tolerance) << "free entry " << j;
        } else {
            ++active;
            EXPECT_LE(gradient(j), tolerance) << "bound entry " << j;
        }
    }
    EXPECT_GT(active, 0);
    // And no feasible point nearby does better.
    for (Index j = 0; j < a.cols(); ++j) {
        VecX other = fit.x;
        other(j) += 1e-3;
        EXPECT_GE((a * other - b).norm(), fit.residual - 1e-12);
    }
}

}  // namespace
}  // namespace pdamp
