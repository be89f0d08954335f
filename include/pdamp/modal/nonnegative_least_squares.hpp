#pragma once
// Non-negative least squares, min ||A x - b|| subject to x >= 0, by the active-set method of
// Lawson and Hanson ("Solving Least Squares Problems", 1974, chapter 23): variables enter the
// passive (free) set one at a time by the largest gradient component, each passive subproblem
// is an unconstrained least-squares solve (Householder QR), and a variable that would turn
// negative is stepped back to zero. It terminates in a finite number of steps; for the small
// dense fits it serves here (tens of rows and columns) it costs nothing.
//
//     const NnlsResult fit = nonnegative_least_squares(a, b);
//     fit.x;  // >= 0

#include "pdamp/core/types.hpp"

namespace pdamp {

struct NnlsResult {
    VecX x;                 ///< the solution, every entry >= 0
    Real residual = 0.0;    ///< ||A x - b||
    int iterations = 0;     ///< variables that entered the passive set
    bool converged = true;  ///< false: stopped at the iteration limit (x is still feasible)
};

/// Columns of `a` are scaled to unit norm inside (the answer is for the unscaled problem), so
/// columns of very different sizes are handled alike. `max_iterations` <= 0: 3 x columns.
[[nodiscard]] NnlsResult nonnegative_least_squares(const MatX& a, const VecX& b,
                                                   int max_iterations = 0);

}  // namespace pdamp
