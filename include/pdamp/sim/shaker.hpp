#pragma once
// The virtual shaker: a DEM world's container (with its bed, and nothing else) driven
// harmonically along a fixed unit direction e,
//
//     x_c(t) = x_0 + e A r(t) sin(w t),   A = Gamma g / w^2,
//
// r(t) rising linearly from 0 to 1 over the first cycle (so the walls start from rest and the
// velocity stays continuous: r' jumps where sin(w t) = 0), and the damper's response measured
// the way particle-damper experiments on a shaker measure it (Masmoudi et al., Granular Matter
// 18 (2016) 71; Ferreyra, Baldini, Pugnaloni and Job 2020; Meyer and Seifried, Granular
// Matter 23 (2021)).
//
// A cycle is a whole number n of DEM steps, dt = T / n, so sums over whole cycles of the
// samples t_k = k dt are exact discrete Fourier coefficients. Over the N measured cycles (after
// the discarded ones):
//
// - drive force F(t) = e . (force of the container on the particles) = -e . container_wrench:
//   the force the shaker must add to move an empty container the same way;
// - complex apparent mass M* = M' + i M'' = F_1 / a_1, the first harmonics in the e^{-i w t}
//   convention (F_1 = (2 / N n) sum_k F(t_k) e^{i w t_k}, a_1 = -i A w^2):
//       M'  = -(2 / N n) sum_k F(t_k) sin(w t_k) / (A w^2),
//       M'' =  (2 / N n) sum_k F(t_k) cos(w t_k) / (A w^2).
//   A bed that moves with the container gives F = M_p (a + g e_z . e), so M* = M_p (the weight
//   is the zeroth harmonic); M'' > 0 is power taken from the drive;
// - energy dissipated per cycle, two ways: the drive force's work sum_k F(t_k) v(t_k) dt / N
//   (= pi w^2 A^2 M'', exactly, for these samples), and the DEM ledger's dissipated() over the
//   measured cycles / N (dem/energy.hpp). They differ by the change of the bed's mechanical
//   energy between the window's ends over N (and the ledger's residual). A thrown bed's energy
//   fluctuates from cycle to cycle by several times what a cycle dissipates, so the raw
//   difference falls only as 1 / N (at Gamma 5 a 144-sphere monolayer holds up to 10 cycles'
//   dissipation); the drive's work less that change closes the balance to the integration
//   error whatever N, and checks the measurement chain (the force sampled, its time, the
//   wall's velocity) against the contact law's own accounting;
// - loss factor eta = E_d / (2 pi E_s) with E_s = M_p (A w)^2 / 2, the largest kinetic energy
//   of the bed moving with the container: eta = M'' / M_p, the normalisation under which the
//   inertial regime collapses onto the inelastic bouncing ball's eta ~ 1 / Gamma (Masmoudi et
//   al. 2016; Ferreyra et al. 2020). tan(delta) = M'' / M' is reported beside it;
// - flight fraction: the share of the measured steps with |F| below 1 % of the bed's weight
//   M_p g (the bed exerts next to nothing on the container: it is in flight).
//
//     DemWorld world = ...;              // the container at rest at x_0, a settled bed in it
//     ShakeMeasurement m = shake(world, {.direction = Vec3::UnitZ(), .frequency_hz = 77.0,
//                                        .gamma = 2.0}, {.cycles = 30, .discard_cycles = 10,
//                                        .max_dt_s = 3e-7});

#include <atomic>
#include <complex>
#include <functional>
#include <vector>

#include "pdamp/core/types.hpp"
#include "pdamp/dem/rigid_motion.hpp"

namespace pdamp {

class DemWorld;

struct ShakeDrive {
    Vec3 direction = Vec3::UnitZ();  ///< unit, world axes
    Real frequency_hz = 0.0;
    Real gamma = 0.0;  ///< A w^2 / g

    [[nodiscard]] Real omega() const;
    [[nodiscard]] Real amplitude_m() const;  ///< A
};

struct ShakeSchedule {
    int cycles = 30;          ///< measured
    int discard_cycles = 10;  ///< before them, the first of which ramps the amplitude up
    Real max_dt_s = 0.0;      ///< the DEM step is the largest T / n at most this
    /// Bins of the phase-averaged drive force over a cycle (ShakeMeasurement::waveform_n).
    int waveform_bins = 64;
};

struct ShakeMeasurement {
    ShakeDrive drive;
    Real amplitude_m = 0.0;
    Real particle_mass_kg = 0.0;  ///< M_p, the bed's total mass
    Real dt_s = 0.0;
    int steps_per_cycle = 0;
    int cycles = 0;
    int discard_cycles = 0;

    std::complex<Real> apparent_mass_kg;  ///< M' + i M''
    /// Per cycle, J: the drive force's work, and the ledger's dissipation.
    Real dissipated_drive_j = 0.0;
    Real dissipated_ledger_j = 0.0;
    /// The bed's mechanical energy (kinetic, potential, elastic) at the window's end minus at
    /// its start, J, and the ledger's residual over the window, J.
    Real mechanical_change_j = 0.0;
    Real ledger_residual_j = 0.0;
    Real flight_fraction = 0.0;
    /// The drive force averaged over the measured cycles in waveform_bins bins of phase
    /// w t mod 2 pi, N.
    std::vector<Real> waveform_n;

    [[nodiscard]] Real loss_factor() const;   ///< M'' / M_p
    [[nodiscard]] Real loss_tangent() const;  ///< M'' / M'
    /// (drive - ledger) / ledger per cycle.
    [[nodiscard]] Real drive_ledger_relative_difference() const;
    /// ((drive work - mechanical change) / N - ledger) / ledger: the balance, closed.
    [[nodiscard]] Real energy_balance_relative_error() const;
};

/// Drives the world's container from its current pose (at rest) and measures. RunError for
/// a schedule without cycles or a step it cannot take, or when the state stops being finite
/// or a particle leaves the container (naming the step, time and particle); `stop` set ends
/// the run early with a RunError saying so.
[[nodiscard]] ShakeMeasurement shake(DemWorld& world, const ShakeDrive& drive,
                                     const ShakeSchedule& schedule,
                                     const std::atomic<bool>* stop = nullptr);

}  // namespace pdamp
