#include "pdamp/modal/impact_residual.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/QR>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/modal/nonnegative_least_squares.hpp"

namespace pdamp {

namespace {

/// (1 - cos w t) / w^2: an undamped unit-mass oscillator's response to a unit force from t = 0.
Real step_response(Real omega, Real t) {
    return (1.0 - std::cos(omega * t)) / (omega * omega);
}

}  // namespace

Real ImpactResidual::static_compliance() const {
    return impact_weight.cwiseQuotient(omega.cwiseProduct(omega)).sum();
}

MatX trapezoidal_step_response(SparseCholesky& factor, const SpMat& k, const SpMat& m,
                               const VecX& load, const SpMat& readout, Real h, int steps) {
    if (!(h > 0.0) || steps < 1 || load.size() != k.rows() || readout.cols() != k.rows()) {
        throw RunError("trapezoidal step response: a step of " + std::to_string(h) + " s, " +
                       std::to_string(steps) + " steps, a load of " + std::to_string(load.size()) +
                       " for " + std::to_string(k.rows()) + " DOFs");
    }
    SpMat effective = k + (4.0 / (h * h)) * m;
    effective.makeCompressed();
    factor.factorise(effective);
    effective = SpMat();
    // From rest, the first step is K_eff u1 = 2 f (full_plate.hpp); after it, for a load held
    // constant, the trapezoidal rule is the three-term recurrence
    //     u_{n+1} = 2 u_n - u_{n-1} + 4 K_eff^-1 (f - K u_n),
    // one solve and one product a step.
    MatX samples(steps, readout.rows());
    VecX previous = VecX::Zero(k.rows());
    VecX current = factor.solve(2.0 * load);
    samples.row(0) = (readout * current).transpose();
    VecX rhs(k.rows()), increment(k.rows());
    for (int s = 1; s < steps; ++s) {
        rhs.noalias() = 4.0 * load;
        rhs.noalias() -= 4.0 * (k * current);
        factor.solve(rhs.data(), increment.data());
        VecX next = 2.0 * current - previous + increment;
        previous = std::move(current);
        current = std::move(next);
        samples.row(s) = (readout * current).transpose();
    }
    return samples;
}

ImpactResidual fit_impact_residual(const MatX& response, const VecX& eigenvalues,
                                   const MatX& participations, const Vec2& static_residual,
                                   const ImpactResidualOptions& options) {
    const Index samples = response.rows();
    if (samples < 2 || response.cols() != 2 || participations.rows() != 2 ||
        participations.cols() != eigenvalues.size() || eigenvalues.size() == 0) {
        throw RunError("impact residual: a response of " + std::to_string(samples) + " x " +
                       std::to_string(response.cols()) + " samples against " +
                       std::to_string(eigenvalues.size()) + " eigenmodes");
    }
    const Real h = options.step_s;
    // What the eigenmodes give of the response, taken out: the rest is the truncated band's.
    MatX band = response;
    for (Index k = 0; k < samples; ++k) {
        const Real t = static_cast<Real>(k + 1) * h;
        for (Index i = 0; i < eigenvalues.size(); ++i) {
            const Real g = step_response(std::sqrt(eigenvalues(i)), t);
            band(k, 0) -= participations(0, i) * participations(0, i) * g;
            band(k, 1) -= participations(0, i) * participations(1, i) * g;
        }
    }
    const Real largest = band.col(0).cwiseAbs().maxCoeff();
    if (!(band.col(0).maxCoeff() > 0.0) || !(static_residual(0) > 0.0)) {
        throw RunError(
            "impact residual: the full model's response at the impact patch is not above "
            "what the eigenmodes give (K and M do not match the basis?)");
    }
    // The grid: from a little below the highest eigenmode (the band starts right above it) to
    // pi / h, the trapezoidal rule's highest frequency ((2 / h) atan(w h / 2) < pi / h).
    const Real lowest = 0.8 * std::sqrt(eigenvalues.maxCoeff());
    const Real highest = pi / h;
    const int grid = std::max(options.frequencies, 2);
    VecX omega(grid);
    for (int j = 0; j < grid; ++j) {
        omega(j) =
            lowest * std::pow(highest / lowest, static_cast<Real>(j) / static_cast<Real>(grid - 1));
    }
    // One row a sample, and the static residual as one more row weighted like all the
    // samples together: the fit holds it to round-off.
    const Real static_weight = std::sqrt(static_cast<Real>(samples));
    MatX design(samples + 1, grid);
    for (int j = 0; j < grid; ++j) {
        for (Index k = 0; k < samples; ++k) {
            design(k, j) = step_response(omega(j), static_cast<Real>(k + 1) * h);
        }
        design(samples, j) = static_weight / (omega(j) * omega(j));
    }
    VecX target(samples + 1);
    target << band.col(0), static_weight * static_residual(0);
    const NnlsResult impact = nonnegative_least_squares(design, target);

    // The sensor's weights on the same oscillators, signed (a cross response), by least
    // squares on the oscillators the impact kept.
    std::vector<Index> kept;
    for (int j = 0; j < grid; ++j) {
        if (impact.x(j) > 0.0) {
            kept.push_back(j);
        }
    }
    MatX sub(samples + 1, static_cast<Index>(kept.size()));
    for (std::size_t c = 0; c < kept.size(); ++c) {
        sub.col(static_cast<Index>(c)) = design.col(kept[c]);
    }
    VecX sensor_target(samples + 1);
    sensor_target << band.col(1), static_weight * static_residual(1);
    const VecX sensor = sub.colPivHouseholderQr().solve(sensor_target);

    ImpactResidual residual;
    const auto size = static_cast<Index>(kept.size());
    residual.omega.resize(size);
    residual.impact_weight.resize(size);
    residual.sensor_weight = sensor;
    for (std::size_t c = 0; c < kept.size(); ++c) {
        residual.omega(static_cast<Index>(c)) = omega(kept[c]);
        residual.impact_weight(static_cast<Index>(c)) = impact.x(kept[c]);
    }
    residual.window_s = static_cast<Real>(samples) * h;
    residual.step_s = h;
    const VecX fitted = design.topRows(samples) * impact.x;
    residual.fit_error = (fitted - band.col(0)).cwiseAbs().maxCoeff() / largest;
    return residual;
}

}  // namespace pdamp
