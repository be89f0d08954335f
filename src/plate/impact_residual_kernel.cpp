#include "pdamp/plate/impact_residual_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/plate/damped_oscillator.hpp"

namespace pdamp {

namespace {

/// An oscillator of the residual: its w^2, damping ratio and the weights of its step response
/// at the impact patch and at the sensor.
struct Oscillator {
    Real omega2, zeta, impact, sensor;
};

std::vector<Oscillator> residual_oscillators(const ModalBasis& basis, const PlateDamping& damping) {
    std::vector<Oscillator> oscillators;
    const ImpactResidual& band = basis.impact_residual;
    for (Index j = 0; j < band.omega.size(); ++j) {
        const Real omega = band.omega(j);
        oscillators.push_back(
            {omega * omega, damping.ratio(omega), band.impact_weight(j), band.sensor_weight(j)});
    }
    for (Index i = basis.eigenmode_count(); i < basis.mode_count(); ++i) {
        const Real omega2 = basis.eigenvalues(i);
        const Real phi = basis.impact(2, i);
        oscillators.push_back(
            {omega2, damping.ratio(std::sqrt(omega2)), -phi * phi, -phi * basis.sensor(2, i)});
    }
    return oscillators;
}

/// g(t), g'(t) at the patch and at the sensor.
struct Response {
    Real impact = 0.0, impact_rate = 0.0, sensor = 0.0, sensor_rate = 0.0;
};

Response response_at(const std::vector<Oscillator>& oscillators, Real t) {
    Response r;
    for (const Oscillator& o : oscillators) {
        const OscillatorPropagator e = damped_oscillator_propagator(o.omega2, o.zeta, t);
        const Real x = (1.0 - e.e11) / o.omega2, rate = -e.e21 / o.omega2;
        r.impact += o.impact * x;
        r.impact_rate += o.impact * rate;
        r.sensor += o.sensor * x;
        r.sensor_rate += o.sensor * rate;
    }
    return r;
}

}  // namespace

ImpactResidualKernel make_impact_residual_kernel(const ModalBasis& basis,
                                                 const PlateDamping& damping, Real plate_dt) {
    if (basis.impact_residual.empty()) {
        throw RunError("impact residual kernel: the basis has no impact residual");
    }
    if (!(plate_dt > 0.0)) {
        throw RunError("impact residual kernel: a plate step of " + std::to_string(plate_dt) +
                       " s");
    }
    const std::vector<Oscillator> oscillators = residual_oscillators(basis, damping);
    Real static_impact = 0.0, static_sensor = 0.0;
    for (const Oscillator& o : oscillators) {
        static_impact += o.impact / o.omega2;
        static_sensor += o.sensor / o.omega2;
    }
    const Real window = basis.impact_residual.window_s;
    const Real blend_end = window * 4.0 / 3.0;
    const auto taps = static_cast<Index>(std::ceil(blend_end / plate_dt - 1e-9));
    // The step response blended into its static value past the window, and its slope.
    const auto blended = [&](Real t) {
        Response r = response_at(oscillators, t);
        if (t <= window) {
            return r;
        }
        const Real s = std::min((t - window) / (blend_end - window), 1.0);
        const Real b = 0.5 - 0.5 * std::cos(pi * s);
        const Real b_rate = s < 1.0 ? 0.5 * pi * std::sin(pi * s) / (blend_end - window) : 0.0;
        Response out;
        out.impact = (1.0 - b) * r.impact + b * static_impact;
        out.impact_rate = (1.0 - b) * r.impact_rate - b_rate * (r.impact - static_impact);
        out.sensor = (1.0 - b) * r.sensor + b * static_sensor;
        out.sensor_rate = (1.0 - b) * r.sensor_rate - b_rate * (r.sensor - static_sensor);
        return out;
    };
    ImpactResidualKernel kernel;
    kernel.plate_dt = plate_dt;
    kernel.window_s = window;
    kernel.static_compliance = static_impact;
    kernel.displacement.resize(taps);
    kernel.velocity.resize(taps);
    kernel.sensor.resize(taps);
    kernel.sensor_velocity.resize(taps);
    Response before;  // g(0) = g'(0) = 0: from rest
    for (Index m = 0; m < taps; ++m) {
        const Response after = blended(static_cast<Real>(m + 1) * plate_dt);
        kernel.displacement(m) = after.impact - before.impact;
        kernel.velocity(m) = after.impact_rate - before.impact_rate;
        kernel.sensor(m) = after.sensor - before.sensor;
        kernel.sensor_velocity(m) = after.sensor_rate - before.sensor_rate;
        before = after;
    }
    // The last tap ends on the static value: the taps sum to it (to round-off).
    return kernel;
}

}  // namespace pdamp
