#include "pdamp/modal/shift_invert_operator.hpp"

#include <string>

#include "pdamp/core/error.hpp"

namespace pdamp {

ShiftInvertOperator::ShiftInvertOperator(const SpMat& k, const SpMat& m, Real sigma,
                                         CholeskyOrdering ordering)
    : m_mass(m), m_sigma(sigma), m_factor(ordering), m_work(m.rows()) {
    if (k.rows() != k.cols() || m.rows() != m.cols() || k.rows() != m.rows()) {
        throw RunError("shift-invert: K (" + std::to_string(k.rows()) + " x " +
                       std::to_string(k.cols()) + ") and M (" + std::to_string(m.rows()) + " x " +
                       std::to_string(m.cols()) + ") must be square and of one size");
    }
    SpMat shifted = k - sigma * m;
    shifted.makeCompressed();
    try {
        m_factor.compute(shifted);
    } catch (const RunError& error) {
        throw RunError("shift-invert at sigma = " + std::to_string(sigma) +
                       " rad^2/s^2: " + error.what());
    }
}

void ShiftInvertOperator::perform_op(const Real* x, Real* y) const {
    apply_mass(x, m_work.data());
    m_factor.solve(m_work.data(), y);
}

void ShiftInvertOperator::solve(const Real* x, Real* y) const {
    m_factor.solve(x, y);
}

VecX ShiftInvertOperator::solve_unshifted(Eigen::Ref<const VecX> f, Real tolerance,
                                          int max_iterations) const {
    if (f.size() != rows()) {
        throw RunError("static solve: load of size " + std::to_string(f.size()) + " for " +
                       std::to_string(rows()) + " DOFs");
    }
    VecX u = m_factor.solve(f);
    if (m_sigma == 0.0) {
        return u;
    }
    VecX rhs(rows());
    for (int iteration = 0; iteration < max_iterations; ++iteration) {
        rhs.noalias() = f - m_sigma * (m_mass * u);
        const VecX next = m_factor.solve(rhs);
        const Real change = (next - u).norm();
        u = next;
        if (change <= tolerance * u.norm()) {
            return u;
        }
    }
    throw RunError("static solve on the shifted factorisation did not converge in " +
                   std::to_string(max_iterations) + " iterations (shift sigma = " +
                   std::to_string(m_sigma) + " is too far below the lowest eigenvalue)");
}

MatX ShiftInvertOperator::solve_unshifted_many(Eigen::Ref<const MatX> f, Real tolerance,
                                               int max_iterations) const {
    if (f.rows() != rows()) {
        throw RunError("static solve: loads of " + std::to_string(f.rows()) + " rows for " +
                       std::to_string(rows()) + " DOFs");
    }
    MatX u = m_factor.solve_many(f);
    if (m_sigma == 0.0 || f.cols() == 0) {
        return u;
    }
    for (int iteration = 0; iteration < max_iterations; ++iteration) {
        const MatX next = m_factor.solve_many(f - m_sigma * (m_mass * u));
        const VecX change = (next - u).colwise().norm().transpose();
        const VecX size = next.colwise().norm().transpose();
        u = next;
        if ((change.array() <= tolerance * size.array()).all()) {
            return u;
        }
    }
    throw RunError("static solve on the shifted factorisation did not converge in " +
                   std::to_string(max_iterations) + " iterations (shift sigma = " +
                   std::to_string(m_sigma) + " is too far below the lowest eigenvalue)");
}

void ShiftInvertOperator::apply_mass(const Real* x, Real* y) const {
    const Eigen::Map<const VecX> in(x, rows());
    Eigen::Map<VecX> out(y, rows());
    out.noalias() = m_mass * in;
}

}  // namespace pdamp
