#pragma once
// The shift-invert operator of the generalised problem K phi = w^2 M phi (Spectra's
// SymShiftInvert, ARPACK's mode 3): OP = (K - sigma M)^-1 M, whose largest eigenvalues
// nu = 1 / (w^2 - sigma) belong to the w^2 nearest the shift. One CHOLMOD factorisation of
// K - sigma M serves every application.
//
//     ShiftInvertOperator op(k, m, -39.5);
//     op.perform_op(x, y);  // y = (K - sigma M)^-1 M x
//
// K and M: symmetric, both triangles stored, same size. With sigma below the lowest eigenvalue
// K - sigma M is positive definite; the factorisation fails (RunError) otherwise. That failure
// is the inertia check of a negative shift: a positive definite K - sigma M has no eigenvalue
// below sigma (Sylvester's law of inertia), so no mode can hide between sigma and the lowest
// one found.

#include <utility>

#include "pdamp/core/types.hpp"
#include "pdamp/modal/sparse_cholesky.hpp"

namespace pdamp {

class ShiftInvertOperator {
  public:
    /// Holds a reference to `m`, which must outlive the operator.
    ShiftInvertOperator(const SpMat& k, const SpMat& m, Real sigma,
                        CholeskyOrdering ordering = CholeskyOrdering::automatic);

    [[nodiscard]] Index rows() const { return m_mass.rows(); }
    [[nodiscard]] Real shift() const { return m_sigma; }

    /// y = (K - sigma M)^-1 M x; x and y hold rows() values and may not overlap.
    void perform_op(const Real* x, Real* y) const;
    /// y = (K - sigma M)^-1 x (when M x is already known).
    void solve(const Real* x, Real* y) const;
    /// y = M x.
    void apply_mass(const Real* x, Real* y) const;

    /// u = K^-1 f by the fixed-point iteration (K - sigma M) u_{k+1} = f - sigma M u_k on the
    /// shifted factorisation, so a static solve needs no factorisation of its own. The error
    /// shrinks by |sigma| / (w1^2 - sigma) an iteration (about 1e-4 for the default shift on a
    /// plate); RunError when `max_iterations` do not reach the relative change `tolerance` (a
    /// shift too far below w1^2: factorise K instead).
    [[nodiscard]] VecX solve_unshifted(Eigen::Ref<const VecX> f, Real tolerance = 1e-14,
                                       int max_iterations = 50) const;
    /// As solve_unshifted for every column of f at once (CHOLMOD's multi-right-hand-side
    /// solves); the tolerance holds for each column.
    [[nodiscard]] MatX solve_unshifted_many(Eigen::Ref<const MatX> f, Real tolerance = 1e-14,
                                            int max_iterations = 50) const;

    [[nodiscard]] const CholeskyStats& factor_stats() const { return m_factor.stats(); }

    /// The factorisation, handed over for another matrix of the same pattern (K + c M; its
    /// ordering is reused); the operator cannot be applied after this.
    [[nodiscard]] SparseCholesky release_factor() && { return std::move(m_factor); }

  private:
    const SpMat& m_mass;
    Real m_sigma;
    SparseCholesky m_factor;
    mutable VecX m_work;
};

}  // namespace pdamp
