#pragma once
// The damper's effective field: its complex apparent mass M* = M' + i M'' against the drive's
// frequency and acceleration amplitude Gamma, as `pdamp shake` measures it (sim/shaker.hpp,
// e^{-i w t} convention, M'' > 0 takes energy), and the describing function that reads it
// along a transient: the amplitude and dominant frequency of the container's motion, updated
// once per half cycle.
//
// Under a harmonic container motion z(t) the bed's first-harmonic force on the container is
//
//     F_bed(t) = -M_p g - M' z''(t) - M'' w z'(t)
//
// (the weight, an apparent mass, and a viscous force of coefficient M'' w whose work per cycle
// is the measured E_d = pi w^2 A^2 M''). The surrogate plate (plate/surrogate_plate.hpp) applies
// it with M*(f, Gamma) read off this table at the describing function's current point, the
// quasi-static describing-function approximation of a nonlinear element (Gelb and Vander
// Velde 1968; for particle dampers, Meyer and Seifried, Granular Matter 23 (2021)).
//
//     EffectiveFieldTable table{...};       // from sim/effective_field_cache.hpp
//     std::complex<Real> m = table.at(77.0, 3.5);  // M* / M_p

#include <complex>
#include <vector>

#include "pdamp/core/types.hpp"

namespace pdamp {

struct EffectiveFieldTable {
    std::vector<Real> frequencies_hz;  ///< ascending, at least one
    std::vector<Real> gammas;          ///< ascending, at least one
    /// M' / M_p and M'' / M_p (the seeds' means), frequency-major: [f * gammas.size() + g].
    std::vector<Real> real_over_mp, imag_over_mp;
    Real bed_mass_kg = 0.0;  ///< M_p

    /// M* / M_p at (f, Gamma): bilinear in f and Gamma between the table's points, held at its
    /// edges beyond them (below its smallest Gamma the bed rides: M' / M_p of that point, M''
    /// scaled down linearly to 0 at Gamma = 0). RunError for a table whose sizes disagree.
    [[nodiscard]] std::complex<Real> at(Real frequency_hz, Real gamma) const;

    /// RunError unless both axes are ascending and non-empty and the grids match them.
    void check() const;
};

/// The describing function's operating point along a transient, from the container's
/// displacement x along the drive axis about its rest position and its velocity v, sampled
/// every step. The zero crossings of x give the dominant frequency f, over the last whole
/// period (two half periods: a thrown bed makes the half cycle the floor carries it and the one
/// it flies unequal); of x rather than v, because the higher modes' share of the container's
/// motion is smaller in x than in v by their frequency ratio, so its crossings are the first
/// mode's. The amplitude over a half cycle is A = max(|x|_max, |v|_max / w), w = 2 pi f, both
/// a harmonic motion's amplitude, and Gamma = w^2 A / g (the shaker's definition): the
/// velocity term makes an impact's velocity jump raise Gamma at once, as the floor falling
/// away from the bed does, before x has grown. Gamma is raised as soon as the current half
/// cycle's A exceeds what it gives and released (lowered) only at a crossing, once per half
/// cycle.
class DescribingFunction {
  public:
    /// Until the first half period is measured, the frequency is `initial_frequency_hz`;
    /// measured ones are clamped to [min_hz, max_hz] (the higher modes' ripple crosses zero
    /// too: a half period shorter than the table's range is not the damper's drive).
    DescribingFunction(Real initial_frequency_hz, Real min_hz, Real max_hz);

    /// The displacement from rest and the velocity at time t (strictly increasing).
    void observe(Real time_s, Real displacement_m, Real velocity_m_s);

    [[nodiscard]] Real frequency_hz() const { return m_frequency_hz; }
    [[nodiscard]] Real gamma() const { return m_gamma; }
    /// Gamma's updates so far (for tests and the run's summary).
    [[nodiscard]] int updates() const { return m_updates; }
    /// Half periods measured so far, and of them those whose frequency fell outside
    /// [min_hz, max_hz] and was clamped (the table's frequencies held at an edge).
    [[nodiscard]] int half_periods() const { return m_half_periods; }
    [[nodiscard]] int clamped_half_periods() const { return m_clamped_half_periods; }
    /// The lowest and highest frequency measured, before clamping (0 until one is).
    [[nodiscard]] Real lowest_measured_hz() const { return m_lowest_hz; }
    [[nodiscard]] Real highest_measured_hz() const { return m_highest_hz; }

  private:
    [[nodiscard]] Real gamma_of(Real largest_displacement_m, Real largest_speed_m_s) const;
    void measure_frequency(Real half_period_s);

    Real m_frequency_hz, m_min_hz, m_max_hz;
    Real m_gamma = 0.0;
    Real m_last_crossing_s = -1.0;
    Real m_largest_displacement = 0.0, m_largest_speed = 0.0;  ///< since the last crossing
    Real m_last_half_period_s = 0.0;
    Real m_last_displacement = 0.0;
    int m_updates = 0;
    int m_half_periods = 0, m_clamped_half_periods = 0;
    Real m_lowest_hz = 0.0, m_highest_hz = 0.0;
};

}  // namespace pdamp
