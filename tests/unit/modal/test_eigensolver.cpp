#include <string>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "lattice.hpp"
#include "openblas_threads.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/modal/eigensolver.hpp"

namespace pdamp {
namespace {

using test::Bar;
using test::Membrane;

TEST(Eigensolver, BarEigenvaluesAndModesMatchTheAnalyticOnes) {
    const Bar bar{300, 2.5e6, 0.7};
    const SpMat k = bar.stiffness(), m = bar.mass();
    EigenOptions options;
    options.count = 12;
    const EigenResult result = solve_lowest_modes(k, m, options);
    ASSERT_EQ(result.eigenvalues.size(), 12);
    ASSERT_EQ(result.modes.cols(), 12);
    EXPECT_GE(result.converged, 12);
    EXPECT_GT(result.requested, 12);
    EXPECT_GE(result.ncv, 2 * result.requested + 1);
    for (int j = 1; j <= 12; ++j) {
        EXPECT_NEAR(result.eigenvalues(j - 1) / bar.eigenvalue(j), 1.0, 1e-8) << "mode " << j;
        // The mode is the sine, up to sign and the mass normalisation.
        VecX exact = bar.mode(j);
        exact /= std::sqrt(exact.dot(m * exact));
        const Real overlap = std::abs(exact.dot(m * result.modes.col(j - 1)));
        EXPECT_NEAR(overlap, 1.0, 1e-8) << "mode " << j;
        EXPECT_LT(result.residuals(j - 1), 1e-8);
    }
    EXPECT_LT(result.orthogonality_error, 1e-10);
    const VecX f = result.frequencies_hz();
    EXPECT_NEAR(f(0), std::sqrt(bar.eigenvalue(1)) / (2.0 * pi), 1e-8 * f(0));
}

TEST(Eigensolver, RepeatedPairsOfTheSquareMembraneAreBothFound) {
    const Membrane membrane{{30, 1.0e4, 0.01}};
    const SpMat k = membrane.stiffness(), m = membrane.mass();
    EigenOptions options;
    options.count = 10;
    const EigenResult result = solve_lowest_modes(k, m, options);
    // (1,1), (1,2)=(2,1), (2,2), (1,3)=(3,1), (2,3)=(3,2), (1,4)=(4,1), (3,3).
    const auto mu = [&](int i) { return membrane.bar.eigenvalue(i); };
    const Real expected[10] = {2 * mu(1),     mu(1) + mu(2), mu(1) + mu(2), 2 * mu(2),
                               mu(1) + mu(3), mu(1) + mu(3), mu(2) + mu(3), mu(2) + mu(3),
                               mu(1) + mu(4), mu(1) + mu(4)};
    for (int j = 0; j < 10; ++j) {
        EXPECT_NEAR(result.eigenvalues(j) / expected[j], 1.0, 1e-8) << "mode " << j + 1;
    }
    EXPECT_LT(result.orthogonality_error, 1e-10);

    // Each pair as a 2-D subspace: the M-projection of the computed pair on the exact one is
    // an orthogonal 2 x 2 matrix (both singular values 1) whichever basis ARPACK picked.
    const std::pair<int, int> pairs[] = {{1, 2}, {1, 3}, {2, 3}, {1, 4}};
    const int first_column[] = {1, 4, 6, 8};
    for (int p = 0; p < 4; ++p) {
        MatX exact(k.rows(), 2);
        exact.col(0) = membrane.mode(pairs[p].first, pairs[p].second);
        exact.col(1) = membrane.mode(pairs[p].second, pairs[p].first);
        for (int c = 0; c < 2; ++c) {
            exact.col(c) /= std::sqrt(exact.col(c).dot(m * exact.col(c)));
        }
        const MatX projection =
            exact.transpose() * (m * result.modes.middleCols(first_column[p], 2));
        const VecX singular = Eigen::JacobiSVD<MatX>(projection).singularValues();
        EXPECT_NEAR(singular(0), 1.0, 1e-8) << "pair " << p;
        EXPECT_NEAR(singular(1), 1.0, 1e-8) << "pair " << p;
    }
}

TEST(Eigensolver, GivenShiftGivesTheSameModes) {
    const Bar bar{200, 1.0, 1.0};
    EigenOptions options;
    options.count = 6;
    options.shift = -0.5 * bar.eigenvalue(1);
    const EigenResult result = solve_lowest_modes(bar.stiffness(), bar.mass(), options);
    EXPECT_DOUBLE_EQ(result.shift, -0.5 * bar.eigenvalue(1));
    for (int j = 1; j <= 6; ++j) {
        EXPECT_NEAR(result.eigenvalues(j - 1) / bar.eigenvalue(j), 1.0, 1e-8);
    }
}

TEST(Eigensolver, IsDeterministic) {
    const Membrane membrane{{12, 1.0, 1.0}};
    EigenOptions options;
    options.count = 5;
    const EigenResult a = solve_lowest_modes(membrane.stiffness(), membrane.mass(), options);
    const EigenResult b = solve_lowest_modes(membrane.stiffness(), membrane.mass(), options);
    EXPECT_EQ(a.eigenvalues, b.eigenvalues);
    EXPECT_EQ(a.modes, b.modes);
}

TEST(Eigensolver, ShiftAboveTheLowestEigenvalueIsRefused) {
    const Bar bar{50, 1.0, 1.0};
    EigenOptions options;
    options.count = 3;
    options.shift = 1.5 * bar.eigenvalue(1);
    try {
        (void)solve_lowest_modes(bar.stiffness(), bar.mass(), options);
        FAIL() << "a shift above w1^2 was accepted";
    } catch (const RunError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("not positive definite"), std::string::npos) << message;
        EXPECT_NE(message.find("sigma"), std::string::npos) << message;
    }
}

TEST(Eigensolver, NonConvergenceIsARunErrorWithTheInfoCode) {
    const Membrane membrane{{30, 1.0, 1.0}};
    EigenOptions options;
    options.count = 40;
    options.max_iterations = 1;
    options.ncv_factor = 1.0;  // the tightest subspace ARPACK accepts: 2 nev + 1
    try {
        (void)solve_lowest_modes(membrane.stiffness(), membrane.mass(), options);
        FAIL() << "one restart was enough";
    } catch (const RunError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("info = 1"), std::string::npos) << message;
        EXPECT_NE(message.find("converged"), std::string::npos) << message;
        EXPECT_NE(message.find("max_iterations"), std::string::npos) << message;
    }
}

TEST(Eigensolver, MoreModesThanDofsIsRefused) {
    const Bar bar{5, 1.0, 1.0};
    EigenOptions options;
    options.count = 5;
    EXPECT_THROW((void)solve_lowest_modes(bar.stiffness(), bar.mass(), options), RunError);
}

TEST(Eigensolver, SmallProblemsClipTheSubspace) {
    const Bar bar{8, 1.0, 1.0};
    EigenOptions options;
    options.count = 6;
    const EigenResult result = solve_lowest_modes(bar.stiffness(), bar.mass(), options);
    EXPECT_LE(result.ncv, 8);
    for (int j = 1; j <= 6; ++j) {
        EXPECT_NEAR(result.eigenvalues(j - 1) / bar.eigenvalue(j), 1.0, 1e-8);
    }
}

}  // namespace
}  // namespace pdamp

namespace pdamp {
namespace {

TEST(ShiftInvertOperator, StaticSolveOnTheShiftedFactorisationIsExact) {
    const test::Bar bar{100, 3.0, 0.5};
    const SpMat k = bar.stiffness(), m = bar.mass();
    const ShiftInvertOperator op(k, m, -0.3 * bar.eigenvalue(1));
    const VecX f = VecX::LinSpaced(100, -1.0, 3.0);
    SparseCholesky direct;
    direct.compute(k);
    const VecX expected = direct.solve(f);
    EXPECT_LT((op.solve_unshifted(f) - expected).norm(), 1e-12 * expected.norm());
    // y = (K - sigma M)^-1 M x, checked by applying K - sigma M.
    VecX y(100);
    op.perform_op(f.data(), y.data());
    const SpMat shifted = k - op.shift() * m;
    EXPECT_LT((shifted * y - m * f).norm(), 1e-12 * (m * f).norm());
}

TEST(ShiftInvertOperator, StaticSolveFarBelowTheSpectrumIsRefused) {
    const test::Bar bar{100, 3.0, 0.5};
    const SpMat k = bar.stiffness(), m = bar.mass();
    const ShiftInvertOperator op(k, m, -1e6 * bar.eigenvalue(1));
    EXPECT_THROW((void)op.solve_unshifted(VecX::Ones(100)), RunError);
}

// The modes are the same bits whatever OpenBLAS's thread count (dseupd's products included):
// a basis must not depend on the cores a process sees (mpirun binds each rank to its own).
TEST(Eigensolver, SameModesWhateverTheBlasThreadCount) {
    const test::OpenBlasThreads blas;
    if (!blas.available() || blas.most() < 2) {
        GTEST_SKIP() << "the BLAS is not OpenBLAS, or runs one thread here";
    }
    const int before = blas.get();
    const Membrane membrane{{60, 3.0, 2.0}};
    const SpMat k = membrane.stiffness(), m = membrane.mass();
    EigenOptions options;
    options.count = 40;
    const auto modes_with = [&](int threads) {
        blas.set(threads);
        return solve_lowest_modes(k, m, options);
    };
    const EigenResult threaded = modes_with(blas.most());
    const EigenResult single = modes_with(1);
    blas.set(before);
    EXPECT_EQ((threaded.modes - single.modes).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((threaded.eigenvalues - single.eigenvalues).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace pdamp
