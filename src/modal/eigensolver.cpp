#include "pdamp/modal/eigensolver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <arpack/arpack.hpp>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/timing.hpp"
#include "pdamp/modal/shift_invert_operator.hpp"

namespace pdamp {

namespace {

using Clock = std::chrono::steady_clock;

// dsaupd's info codes (arpack-ng SRC/dsaupd.f), with what to change.
std::string saupd_message(int info) {
    switch (info) {
        case 1:
            return "the maximum number of restarts was reached; raise max_iterations or the "
                   "Krylov subspace size (ncv_factor), or move the shift closer to the wanted "
                   "modes";
        case 3:
            return "no shifts could be applied during a restart; enlarge the Krylov subspace "
                   "(ncv_factor)";
        case -1:
            return "N must be positive";
        case -2:
            return "NEV must be positive";
        case -3:
            return "NCV must exceed NEV and not exceed N";
        case -4:
            return "the maximum number of restarts must be positive";
        case -8:
            return "the tridiagonal eigenvalue computation (LAPACK dsteqr) failed";
        case -9:
            return "the starting vector is zero";
        case -9999:
            return "ARPACK could not build an Arnoldi factorisation (the operator may be "
                   "singular or the start vector deficient); try another shift";
        default:
            return "invalid ARPACK argument (see dsaupd's documentation)";
    }
}

[[noreturn]] void fail(const std::string& stage, int info, int converged, int wanted,
                       const std::string& what) {
    throw RunError("eigensolver: ARPACK " + stage + " failed with info = " + std::to_string(info) +
                   " (" + std::to_string(converged) + " of " + std::to_string(wanted) +
                   " modes converged): " + what);
}

}  // namespace

VecX EigenResult::frequencies_hz() const {
    return eigenvalues.array().max(0.0).sqrt() / (2.0 * pi);
}

EigenResult solve_lowest_modes(const SpMat& k, const SpMat& m, const EigenOptions& options) {
    const auto start = Clock::now();
    const ShiftInvertOperator op(k, m, options.shift.value_or(default_modal_shift),
                                 options.ordering);
    const Real factorise_s = seconds_since(start);
    EigenResult result = solve_lowest_modes(op, k, m, options);
    result.factorise_s = factorise_s;
    return result;
}

EigenResult solve_lowest_modes(const ShiftInvertOperator& op, const SpMat& k, const SpMat& m,
                               const EigenOptions& options) {
    const Index n = k.rows();
    if (op.rows() != n || m.rows() != n) {
        throw RunError("eigensolver: the operator, K and M differ in size");
    }
    if (options.count < 1) {
        throw RunError("eigensolver: the mode count must be at least 1 (got " +
                       std::to_string(options.count) + ")");
    }
    if (n < 2 || options.count > n - 1) {
        throw RunError("eigensolver: " + std::to_string(options.count) +
                       " modes asked of a problem with " + std::to_string(n) +
                       " DOFs; ARPACK needs count < DOFs (use a finer mesh or fewer modes)");
    }
    EigenResult result;
    result.shift = op.shift();
    const int extra = options.extra >= 0 ? options.extra : std::max(4, options.count / 5);
    const int nev = static_cast<int>(std::min<Index>(options.count + extra, n - 1));
    const int ncv = static_cast<int>(
        std::min<Index>(std::max<Index>(static_cast<Index>(std::ceil(options.ncv_factor * nev)),
                                        2 * static_cast<Index>(nev) + 1),
                        n));
    result.requested = nev;
    result.ncv = ncv;

    result.cholesky = op.factor_stats();
    result.factorise_s = op.factor_stats().factorise_s + op.factor_stats().analyse_s;

    // ARPACK's BLAS on one thread, dseupd's products included: the same bits whatever the
    // core count (sparse_cholesky.hpp, BlasThreadLimit).
    const BlasThreadLimit one_thread(1);
    auto start = Clock::now();
    const auto dofs = static_cast<a_int>(n);
    // A deterministic start vector, so that a basis is reproducible bit for bit.
    std::vector<Real> resid(static_cast<std::size_t>(n));
    std::mt19937_64 random(options.seed);
    std::uniform_real_distribution<Real> uniform(-1.0, 1.0);
    std::generate(resid.begin(), resid.end(), [&] { return uniform(random); });
    std::vector<Real> v(static_cast<std::size_t>(n) * static_cast<std::size_t>(ncv));
    std::vector<Real> workd(3 * static_cast<std::size_t>(n));
    const a_int lworkl = ncv * (ncv + 8);
    std::vector<Real> workl(static_cast<std::size_t>(lworkl));
    a_int iparam[11] = {};
    a_int ipntr[11] = {};
    iparam[0] = 1;  // exact shifts
    iparam[2] = options.max_iterations;
    iparam[6] = 3;  // shift-invert, B = M
    a_int ido = 0;
    a_int info = 1;  // resid holds the start vector
    const auto at = [&](a_int pointer) { return workd.data() + pointer - 1; };
    Clock::duration in_operator{};
    {
        while (true) {
            arpack::saupd(ido, arpack::bmat::generalized, dofs, arpack::which::largest_magnitude,
                          nev, options.arpack_tolerance, resid.data(), ncv, v.data(), dofs, iparam,
                          ipntr, workd.data(), workl.data(), lworkl, info);
            const auto applied = Clock::now();
            if (ido == -1) {
                op.perform_op(at(ipntr[0]), at(ipntr[1]));
            } else if (ido == 1) {
                op.solve(at(ipntr[2]), at(ipntr[1]));  // M x is already at ipntr[2]
            } else if (ido == 2) {
                op.apply_mass(at(ipntr[0]), at(ipntr[1]));
            } else {
                break;
            }
            in_operator += Clock::now() - applied;
        }
    }
    result.operator_s = std::chrono::duration<Real>(in_operator).count();
    result.iterations = iparam[2];
    result.converged = iparam[4];
    result.operator_applications = iparam[8];
    if (info != 0) {
        fail("dsaupd", info, result.converged, options.count, saupd_message(info));
    }

    std::vector<a_int> select(static_cast<std::size_t>(ncv));
    VecX ritz(nev);
    MatX vectors(n, nev);
    a_int info_eupd = 0;
    arpack::seupd(1, arpack::howmny::ritz_vectors, select.data(), ritz.data(), vectors.data(), dofs,
                  result.shift, arpack::bmat::generalized, dofs, arpack::which::largest_magnitude,
                  nev, options.arpack_tolerance, resid.data(), ncv, v.data(), dofs, iparam, ipntr,
                  workd.data(), workl.data(), lworkl, info_eupd);
    if (info_eupd != 0) {
        fail("dseupd", info_eupd, result.converged, options.count,
             info_eupd == -14 ? "dsaupd found no eigenvalue to sufficient accuracy; raise "
                                "max_iterations or ncv_factor"
                              : "the Ritz vectors could not be computed (see dseupd)");
    }
    result.converged = iparam[4];
    if (result.converged < options.count) {
        fail("dsaupd", info, result.converged, options.count,
             "too few modes converged; raise max_iterations or ncv_factor");
    }
    result.iterate_s = seconds_since(start);

    start = Clock::now();
    const int converged = std::min(result.converged, nev);
    std::vector<int> order(static_cast<std::size_t>(converged));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return ritz(a) < ritz(b); });
    const int count = options.count;
    result.eigenvalues.resize(count);
    result.modes.resize(n, count);
    for (int j = 0; j < count; ++j) {
        result.eigenvalues(j) = ritz(order[static_cast<std::size_t>(j)]);
        result.modes.col(j) = vectors.col(order[static_cast<std::size_t>(j)]);
    }
    MatX mass_modes = m * result.modes;
    for (int j = 0; j < count; ++j) {
        const Real norm = std::sqrt(result.modes.col(j).dot(mass_modes.col(j)));
        result.modes.col(j) /= norm;
        mass_modes.col(j) /= norm;
    }
    const MatX stiff_modes = k * result.modes;
    result.residuals.resize(count);
    for (int j = 0; j < count; ++j) {
        const Real scale = stiff_modes.col(j).norm();
        result.residuals(j) =
            (stiff_modes.col(j) - result.eigenvalues(j) * mass_modes.col(j)).norm() /
            (scale > 0.0 ? scale : 1.0);
    }
    const MatX gram = result.modes.transpose() * mass_modes;
    result.orthogonality_error = (gram - MatX::Identity(count, count)).cwiseAbs().maxCoeff();
    result.check_s = seconds_since(start);

    for (int j = 0; j < count; ++j) {
        if (!(result.residuals(j) <= options.residual_tolerance)) {
            throw RunError("eigensolver: mode " + std::to_string(j + 1) +
                           " has the relative residual " + std::to_string(result.residuals(j)) +
                           " > " + std::to_string(options.residual_tolerance) +
                           "; tighten arpack_tolerance or move the shift closer");
        }
    }
    if (!(result.orthogonality_error <= options.orthogonality_tolerance)) {
        throw RunError("eigensolver: the modes are not M-orthogonal (max |Phi^T M Phi - I| = " +
                       std::to_string(result.orthogonality_error) +
                       "); raise ncv_factor so that ARPACK resolves close eigenvalues");
    }
    return result;
}

}  // namespace pdamp
