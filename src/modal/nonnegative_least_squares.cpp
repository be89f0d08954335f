#include "pdamp/modal/nonnegative_least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/QR>

#include "pdamp/core/error.hpp"

namespace pdamp {

namespace {

/// The least-squares solution on the passive columns (zero elsewhere).
VecX passive_solution(const MatX& a, const VecX& b, const std::vector<bool>& passive) {
    std::vector<Index> columns;
    for (Index j = 0; j < a.cols(); ++j) {
        if (passive[static_cast<std::size_t>(j)]) {
            columns.push_back(j);
        }
    }
    MatX sub(a.rows(), static_cast<Index>(columns.size()));
    for (std::size_t c = 0; c < columns.size(); ++c) {
        sub.col(static_cast<Index>(c)) = a.col(columns[c]);
    }
    const VecX y = sub.colPivHouseholderQr().solve(b);
    VecX z = VecX::Zero(a.cols());
    for (std::size_t c = 0; c < columns.size(); ++c) {
        z(columns[c]) = y(static_cast<Index>(c));
    }
    return z;
}

}  // namespace

NnlsResult nonnegative_least_squares(const MatX& a_unscaled, const VecX& b, int max_iterations) {
    if (a_unscaled.rows() != b.size()) {
        throw RunError("non-negative least squares: " + std::to_string(a_unscaled.rows()) +
                       " rows against a right-hand side of " + std::to_string(b.size()));
    }
    const Index n = a_unscaled.cols();
    VecX scale = a_unscaled.colwise().norm().transpose();
    for (Index j = 0; j < n; ++j) {
        scale(j) = scale(j) > 0.0 ? 1.0 / scale(j) : 0.0;
    }
    const MatX a = a_unscaled * scale.asDiagonal();
    const int limit = max_iterations > 0 ? max_iterations : static_cast<int>(3 * n);
    // Gradient components below this are round-off of a converged fit (Lawson & Hanson's
    // tolerance: a few ulps of the problem's size).
    const Real tolerance = 10.0 * std::numeric_limits<Real>::epsilon() *
                           static_cast<Real>(std::max<Index>(a.rows(), n)) *
                           std::max<Real>(b.norm(), 1e-300);
    std::vector<bool> passive(static_cast<std::size_t>(n), false);
    NnlsResult result;
    VecX x = VecX::Zero(n);
    VecX gradient = a.transpose() * b;
    while (true) {
        Index entering = -1;
        Real largest = tolerance;
        for (Index j = 0; j < n; ++j) {
            if (!passive[static_cast<std::size_t>(j)] && scale(j) > 0.0 && gradient(j) > largest) {
                largest = gradient(j);
                entering = j;
            }
        }
        if (entering < 0) {
            break;
        }
        if (result.iterations >= limit) {
            result.converged = false;
            break;
        }
        ++result.iterations;
        passive[static_cast<std::size_t>(entering)] = true;
        VecX z = passive_solution(a, b, passive);
        // Step back towards x until no passive variable is negative, dropping those that
        // reach zero; the entering one has a positive value in the new solution (its gradient
        // was positive), so the loop ends.
        while (true) {
            Real step = 1.0;
            bool blocked = false;
            for (Index j = 0; j < n; ++j) {
                if (passive[static_cast<std::size_t>(j)] && z(j) <= 0.0) {
                    blocked = true;
                    step = std::min(step, x(j) / (x(j) - z(j)));
                }
            }
            if (!blocked) {
                break;
            }
            x += step * (z - x);
            for (Index j = 0; j < n; ++j) {
                if (passive[static_cast<std::size_t>(j)] && x(j) <= tolerance * 1e-3) {
                    passive[static_cast<std::size_t>(j)] = false;
                    x(j) = 0.0;
                }
            }
            z = passive_solution(a, b, passive);
        }
        x = z;
        gradient = a.transpose() * (b - a * x);
    }
    result.x = scale.asDiagonal() * x;
    result.residual = (a * x - b).norm();
    return result;
}

}  // namespace pdamp
