#pragma once
// Sparse Cholesky factorisation A = L L^T of a symmetric positive definite matrix, over
// CHOLMOD's supernodal factorisation (kept private: no CHOLMOD header leaks out of here).
// The pattern is analysed (fill-reducing ordering, symbolic factor) once; a new matrix with the
// same pattern is refactorised numerically without redoing the ordering, which is what a
// shift-invert eigensolver (K - sigma M) or a Newmark integrator (K + c M) needs.
//
//     SparseCholesky chol;
//     chol.analyse(a);          // pattern only
//     chol.factorise(a);        // numbers; RunError when a is not positive definite
//     VecX x = chol.solve(b);   // one right-hand side; solve_many(B) for many
//     chol.factorise(a2);       // same pattern, new values
//
// Only the lower triangle of the matrix is read; a full symmetric matrix may be passed.
// A factorisation is not safe to use from two threads at once (its solve workspace is shared).

#include <memory>
#include <string>

#include "pdamp/core/types.hpp"

namespace pdamp {

/// The fill-reducing ordering: CHOLMOD's own choice (AMD, METIS when AMD fills badly), or one.
enum class CholeskyOrdering { automatic, amd, metis, nested_dissection };

/// What the last analyse / factorise cost and produced.
struct CholeskyStats {
    Index rows = 0;
    Index nnz_matrix = 0;  ///< of the lower triangle
    Index nnz_factor = 0;  ///< nnz(L)
    Real flops = 0.0;      ///< of the numeric factorisation, as CHOLMOD counts them
    std::string ordering;  ///< the ordering CHOLMOD used ("amd", "metis", ...)
    bool supernodal = false;
    Real analyse_s = 0.0;    ///< ordering + symbolic factorisation, wall seconds
    Real factorise_s = 0.0;  ///< the last numeric factorisation, wall seconds
};

class SparseCholesky {
  public:
    explicit SparseCholesky(CholeskyOrdering ordering = CholeskyOrdering::automatic);
    ~SparseCholesky();
    SparseCholesky(SparseCholesky&&) noexcept;
    SparseCholesky& operator=(SparseCholesky&&) noexcept;
    SparseCholesky(const SparseCholesky&) = delete;
    SparseCholesky& operator=(const SparseCholesky&) = delete;

    /// Orders and symbolically factorises the pattern of `a` (square, compressed, sorted).
    void analyse(const SpMat& a);

    /// Numerically factorises `a`, which must have the analysed pattern (analyses first if
    /// nothing was). RunError when `a` is not positive definite, saying at which column and
    /// what that usually means.
    void factorise(const SpMat& a);

    /// analyse + factorise.
    void compute(const SpMat& a) {
        analyse(a);
        factorise(a);
    }

    [[nodiscard]] bool factorised() const;
    [[nodiscard]] Index rows() const;

    /// x = A^-1 b.
    [[nodiscard]] VecX solve(Eigen::Ref<const VecX> b) const;
    /// X = A^-1 B, all columns at once.
    [[nodiscard]] MatX solve_many(Eigen::Ref<const MatX> b) const;
    /// x = A^-1 b on raw arrays of rows() values (the hot loop of an iterative solver;
    /// x and b may not overlap).
    void solve(const Real* b, Real* x) const;

    [[nodiscard]] const CholeskyStats& stats() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/// Which BLAS the process has loaded (CHOLMOD's supernodal factorisation is only as fast as
/// it): the shared library found in /proc/self/maps, with OpenBLAS's own configuration string
/// when it is OpenBLAS, e.g. "OpenBLAS 0.3.21 ... (/usr/lib/.../openblas-pthread/libblas.so.3)".
[[nodiscard]] std::string loaded_blas();

/// Limits the BLAS to `threads` threads while it lives, and restores the previous count after
/// (OpenBLAS only, found at run time; a no-op for another BLAS). SparseCholesky factorises and
/// solves on one thread: OpenBLAS splits its blocked kernels by its thread count, so the
/// factor's last bits, and with them a basis's, would depend on how many cores the process
/// sees (mpirun binds each rank to its own), and a result must not. The one-vector solves of
/// the full plate and of ARPACK's iteration are BLAS-2 calls on small supernodes, which lose
/// to thread synchronisation anyway.
class BlasThreadLimit {
  public:
    explicit BlasThreadLimit(int threads);
    ~BlasThreadLimit();
    BlasThreadLimit(const BlasThreadLimit&) = delete;
    BlasThreadLimit& operator=(const BlasThreadLimit&) = delete;

  private:
    int m_previous = 0;
};

}  // namespace pdamp
