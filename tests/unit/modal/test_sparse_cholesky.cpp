#include <dlfcn.h>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lattice.hpp"
#include "openblas_threads.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/modal/sparse_cholesky.hpp"

namespace pdamp {
namespace {

using test::Membrane;

TEST(SparseCholesky, SolvesOneAndManyRightHandSides) {
    const Membrane membrane{{20, 3.0, 2.0}};
    const SpMat a = membrane.stiffness();
    SparseCholesky chol;
    chol.compute(a);
    ASSERT_TRUE(chol.factorised());
    EXPECT_EQ(chol.rows(), 400);
    EXPECT_GT(chol.stats().nnz_factor, chol.stats().nnz_matrix);
    EXPECT_FALSE(chol.stats().ordering.empty());

    const VecX b = VecX::LinSpaced(a.rows(), -1.0, 2.0);
    const VecX x = chol.solve(b);
    EXPECT_LT((a * x - b).norm() / b.norm(), 1e-12);

    MatX many(a.rows(), 3);
    many.col(0) = b;
    many.col(1) = VecX::Ones(a.rows());
    many.col(2) = b.cwiseAbs();
    const MatX xs = chol.solve_many(many);
    EXPECT_LT((a * xs - many).norm() / many.norm(), 1e-12);
    EXPECT_LT((xs.col(0) - x).norm(), 1e-12 * x.norm());
}

TEST(SparseCholesky, RefactorisesANewMatrixWithTheSamePattern) {
    const Membrane membrane{{15, 1.0, 1.0}};
    const SpMat k = membrane.stiffness();
    const SpMat m = membrane.mass();
    SparseCholesky chol;
    SpMat a = k + 5.0 * m;
    chol.compute(a);
    const VecX b = VecX::Ones(a.rows());
    SpMat a2 = k + 50.0 * m;
    a2.makeCompressed();
    chol.factorise(a2);
    EXPECT_LT((a2 * chol.solve(b) - b).norm() / b.norm(), 1e-12);
    // A different pattern is analysed anew rather than misread.
    const SpMat d = test::tridiagonal(static_cast<int>(a.rows()), 4.0, 1.0);
    chol.factorise(d);
    EXPECT_LT((d * chol.solve(b) - b).norm() / b.norm(), 1e-12);
}

TEST(SparseCholesky, ReadsOnlyTheLowerTriangle) {
    const SpMat a = test::tridiagonal(50, 4.0, -1.0);
    const SpMat lower = a.triangularView<Eigen::Lower>();
    SparseCholesky full, half;
    full.compute(a);
    half.compute(lower);
    const VecX b = VecX::LinSpaced(50, 0.0, 1.0);
    EXPECT_LT((full.solve(b) - half.solve(b)).norm(), 1e-14);
}

TEST(SparseCholesky, EveryOrderingGivesTheSameSolution) {
    const Membrane membrane{{12, 1.0, 1.0}};
    const SpMat a = membrane.stiffness();
    const VecX b = VecX::LinSpaced(a.rows(), 1.0, 2.0);
    for (CholeskyOrdering ordering :
         {CholeskyOrdering::automatic, CholeskyOrdering::amd, CholeskyOrdering::metis,
          CholeskyOrdering::nested_dissection}) {
        SparseCholesky chol(ordering);
        chol.compute(a);
        EXPECT_LT((a * chol.solve(b) - b).norm() / b.norm(), 1e-12) << chol.stats().ordering;
    }
}

TEST(SparseCholesky, IndefiniteMatrixIsARunErrorThatSaysWhy) {
    // The fixed-fixed bar shifted above its lowest eigenvalue: K - sigma M is indefinite.
    const test::Bar bar{40, 1.0, 1.0};
    SpMat a = bar.stiffness() - 1.5 * bar.eigenvalue(1) * bar.mass();
    a.makeCompressed();
    SparseCholesky chol;
    try {
        chol.compute(a);
        FAIL() << "an indefinite matrix was factorised";
    } catch (const RunError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("not positive definite"), std::string::npos) << message;
        EXPECT_NE(message.find("missing constraint"), std::string::npos) << message;
        EXPECT_NE(message.find("shift"), std::string::npos) << message;
    }
    EXPECT_FALSE(chol.factorised());
    EXPECT_THROW((void)chol.solve(VecX::Ones(40)), RunError);
}

TEST(SparseCholesky, WrongSizedRightHandSideIsRefused) {
    SparseCholesky chol;
    chol.compute(test::tridiagonal(10, 4.0, -1.0));
    EXPECT_THROW((void)chol.solve(VecX::Ones(9)), RunError);
}

TEST(SparseCholesky, ReportsTheLoadedBlas) {
    SparseCholesky chol;
    chol.compute(test::tridiagonal(10, 4.0, -1.0));
    const std::string blas = loaded_blas();
    EXPECT_NE(blas.find("blas"), std::string::npos) << blas;
}

}  // namespace
}  // namespace pdamp

namespace pdamp {
namespace {

TEST(BlasThreadLimit, LimitsAndRestoresOpenBlasThreads) {
    using GetThreads = int (*)();
    const auto get =
        reinterpret_cast<GetThreads>(::dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    if (get == nullptr) {
        GTEST_SKIP() << "the BLAS is not OpenBLAS";
    }
    const int before = get();
    {
        const BlasThreadLimit limit(1);
        EXPECT_EQ(get(), 1);
        SparseCholesky chol;
        const SpMat a = test::tridiagonal(30, 4.0, -1.0);
        chol.compute(a);
        const VecX b = VecX::Ones(30);
        EXPECT_LT((a * chol.solve(b) - b).norm(), 1e-12);
    }
    EXPECT_EQ(get(), before);
}

}  // namespace
}  // namespace pdamp

namespace pdamp {
namespace {

/// A 7-point Laplacian on an n^3 grid: supernodes large enough for OpenBLAS to thread its
/// BLAS-3 kernels.
SpMat laplacian_3d(int n) {
    std::vector<Triplet> entries;
    const auto at = [n](int i, int j, int k) { return (i * n + j) * n + k; };
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            for (int k = 0; k < n; ++k) {
                entries.emplace_back(at(i, j, k), at(i, j, k), 6.1);
                if (i + 1 < n) {
                    entries.emplace_back(at(i + 1, j, k), at(i, j, k), -1.0);
                    entries.emplace_back(at(i, j, k), at(i + 1, j, k), -1.0);
                }
                if (j + 1 < n) {
                    entries.emplace_back(at(i, j + 1, k), at(i, j, k), -1.0);
                    entries.emplace_back(at(i, j, k), at(i, j + 1, k), -1.0);
                }
                if (k + 1 < n) {
                    entries.emplace_back(at(i, j, k + 1), at(i, j, k), -1.0);
                    entries.emplace_back(at(i, j, k), at(i, j, k + 1), -1.0);
                }
            }
        }
    }
    SpMat a(n * n * n, n * n * n);
    a.setFromTriplets(entries.begin(), entries.end());
    return a;
}

// A basis must not depend on how many cores the process sees (mpirun binds each rank to its
// cores, and OpenBLAS partitions its blocked kernels by its thread count): the factorisation
// and the many-column solves give the same bits whatever OpenBLAS's thread count.
TEST(SparseCholesky, SameBitsWhateverTheBlasThreadCount) {
    const test::OpenBlasThreads blas;
    if (!blas.available() || blas.most() < 2) {
        GTEST_SKIP() << "the BLAS is not OpenBLAS, or runs one thread here";
    }
    const int before = blas.get();
    const SpMat a = laplacian_3d(22);
    const MatX b = MatX::Random(a.rows(), 24);
    const auto solve_with = [&](int threads) {
        blas.set(threads);
        SparseCholesky chol;
        chol.compute(a);
        return chol.solve_many(b);
    };
    const MatX threaded = solve_with(blas.most());
    const MatX single = solve_with(1);
    blas.set(before);
    EXPECT_EQ((threaded - single).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_LT((a * single - b).norm() / b.norm(), 1e-12);
}

}  // namespace
}  // namespace pdamp
