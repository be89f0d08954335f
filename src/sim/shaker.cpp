#include "pdamp/sim/shaker.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/dem/world.hpp"

namespace pdamp {
namespace {

/// A measured quantity's sums over the measured steps.
struct DriveSums {
    Real force_sin = 0.0;  ///< sum F sin(w t_k)
    Real force_cos = 0.0;  ///< sum F cos(w t_k)
    Index flight_steps = 0;
    std::vector<Real> bin_force;
    std::vector<Index> bin_count;
};

/// RunError naming the first particle more than its radius outside the cavity: it passed
/// through a wall (the step is too large for the contacts).
void check_inside(const DemWorld& world, Index step, Real dt) {
    const Particles& p = world.particles();
    const RigidMotion& container = world.container_motion();
    for (Index k = 0; k < p.size(); ++k) {
        if (!world.container().contains(container.to_body(p.position[k]), 0.0, -p.radius[k])) {
            throw RunError("shaker step " + std::to_string(step) +
                           " (t = " + std::to_string(static_cast<Real>(step) * dt) +
                           " s): particle " + std::to_string(k) +
                           " left the container (the time step is too large for the contacts)");
        }
    }
}

Real bed_mass(const DemWorld& world) {
    Real mass = 0.0;
    for (const Real m : world.particles().mass) {
        mass += m;
    }
    return mass;
}

}  // namespace

Real ShakeDrive::omega() const {
    return 2.0 * pi * frequency_hz;
}

Real ShakeDrive::amplitude_m() const {
    return gamma * standard_gravity / (omega() * omega());
}

Real ShakeMeasurement::loss_factor() const {
    return particle_mass_kg > 0.0 ? apparent_mass_kg.imag() / particle_mass_kg : 0.0;
}

Real ShakeMeasurement::loss_tangent() const {
    return apparent_mass_kg.real() != 0.0 ? apparent_mass_kg.imag() / apparent_mass_kg.real() : 0.0;
}

Real ShakeMeasurement::drive_ledger_relative_difference() const {
    return dissipated_ledger_j != 0.0
               ? (dissipated_drive_j - dissipated_ledger_j) / dissipated_ledger_j
               : 0.0;
}

Real ShakeMeasurement::energy_balance_relative_error() const {
    const Real closed = dissipated_drive_j - mechanical_change_j / cycles;
    return dissipated_ledger_j != 0.0 ? (closed - dissipated_ledger_j) / dissipated_ledger_j : 0.0;
}

ShakeMeasurement shake(DemWorld& world, const ShakeDrive& drive, const ShakeSchedule& schedule,
                       const std::atomic<bool>* stop) {
    if (!(drive.frequency_hz > 0.0) || !(drive.gamma > 0.0) ||
        std::abs(drive.direction.norm() - 1.0) > 1e-12) {
        throw RunError("shaker: expected a positive frequency and Gamma and a unit direction");
    }
    if (schedule.cycles < 1 || schedule.discard_cycles < 0 || !(schedule.max_dt_s > 0.0) ||
        schedule.waveform_bins < 1) {
        throw RunError(
            "shaker: expected at least one measured cycle, a positive step limit "
            "and at least one waveform bin");
    }
    const Real omega = drive.omega();
    const Real period = 1.0 / drive.frequency_hz;
    const int n = std::max(8, static_cast<int>(std::ceil(period / schedule.max_dt_s)));
    const Real dt = period / n;
    const Real amplitude = drive.amplitude_m();

    ShakeMeasurement m;
    m.drive = drive;
    m.amplitude_m = amplitude;
    m.particle_mass_kg = bed_mass(world);
    m.dt_s = dt;
    m.steps_per_cycle = n;
    m.cycles = schedule.cycles;
    m.discard_cycles = schedule.discard_cycles;

    // The phase of step j of a cycle, 2 pi j / n: every cycle takes the same values, so the
    // measured sums see exactly periodic samples whatever the cycle count.
    std::vector<Real> sin_phase(static_cast<std::size_t>(n) + 1),
        cos_phase(static_cast<std::size_t>(n) + 1);
    for (int j = 0; j <= n; ++j) {
        const Real phase = 2.0 * pi * static_cast<Real>(j) / static_cast<Real>(n);
        sin_phase[static_cast<std::size_t>(j)] = std::sin(phase);
        cos_phase[static_cast<std::size_t>(j)] = std::cos(phase);
    }
    const RigidMotion rest = world.container_motion();
    const Vec3 e = drive.direction;
    const Real flight_threshold_n = 1e-2 * m.particle_mass_kg * standard_gravity;
    const auto bins = static_cast<std::size_t>(schedule.waveform_bins);
    DriveSums sums;
    sums.bin_force.assign(bins, 0.0);
    sums.bin_count.assign(bins, 0);
    // The amplitude ramps up over the first cycle when there is a discarded one to ramp in.
    const Index ramp_steps = schedule.discard_cycles > 0 ? n : 0;

    world.evaluate_forces();
    EnergyLedger window_start = world.energy();
    const int total_cycles = schedule.discard_cycles + schedule.cycles;
    for (int cycle = 0; cycle < total_cycles; ++cycle) {
        const bool measured = cycle >= schedule.discard_cycles;
        if (cycle == schedule.discard_cycles) {
            window_start = world.energy();
        }
        for (int j = 1; j <= n; ++j) {
            const Index k = static_cast<Index>(cycle) * n + j;
            const Real s = sin_phase[static_cast<std::size_t>(j)];
            const Real c = cos_phase[static_cast<std::size_t>(j)];
            Real ramp = 1.0, ramp_rate = 0.0;
            if (k < ramp_steps) {
                ramp = static_cast<Real>(k) / static_cast<Real>(ramp_steps);
                ramp_rate = 1.0 / (static_cast<Real>(ramp_steps) * dt);
            }
            RigidMotion motion = rest;
            motion.position += (amplitude * ramp * s) * e;
            motion.velocity = (amplitude * (ramp_rate * s + ramp * omega * c)) * e;
            world.set_container_motion(motion);
            world.step(dt);
            if (!measured) {
                continue;
            }
            const Real force = -e.dot(world.container_wrench().force);
            sums.force_sin += force * s;
            sums.force_cos += force * c;
            sums.flight_steps += std::abs(force) < flight_threshold_n ? 1 : 0;
            const std::size_t bin =
                static_cast<std::size_t>(j) * bins / static_cast<std::size_t>(n) % bins;
            sums.bin_force[bin] += force;
            ++sums.bin_count[bin];
        }
        check_inside(world, static_cast<Index>(cycle + 1) * n, dt);
        if (stop && stop->load()) {
            throw RunError("shaker: interrupted after cycle " + std::to_string(cycle + 1) + " of " +
                           std::to_string(total_cycles));
        }
    }
    const EnergyLedger window_end = world.energy();

    const auto samples = static_cast<Real>(schedule.cycles) * static_cast<Real>(n);
    const Real acceleration = amplitude * omega * omega;
    m.apparent_mass_kg = {-2.0 * sums.force_sin / (samples * acceleration),
                          2.0 * sums.force_cos / (samples * acceleration)};
    m.dissipated_drive_j = amplitude * omega * dt * sums.force_cos / schedule.cycles;
    m.dissipated_ledger_j = (window_end.dissipated() - window_start.dissipated()) / schedule.cycles;
    m.mechanical_change_j = window_end.mechanical() - window_start.mechanical();
    m.ledger_residual_j = window_end.residual() - window_start.residual();
    m.flight_fraction = static_cast<Real>(sums.flight_steps) / samples;
    m.waveform_n.resize(bins);
    for (std::size_t b = 0; b < bins; ++b) {
        m.waveform_n[b] =
            sums.bin_count[b] > 0 ? sums.bin_force[b] / static_cast<Real>(sums.bin_count[b]) : 0.0;
    }
    return m;
}

}  // namespace pdamp
