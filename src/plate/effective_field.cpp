#include "pdamp/plate/effective_field.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"

namespace pdamp {
namespace {

/// The interval [i, i + 1] of `axis` holding x and the weight of i + 1, held at the ends.
std::pair<std::size_t, Real> bracket(const std::vector<Real>& axis, Real x) {
    if (axis.size() == 1 || x <= axis.front()) {
        return {0, 0.0};
    }
    if (x >= axis.back()) {
        return {axis.size() - 2, 1.0};
    }
    const auto upper = std::upper_bound(axis.begin(), axis.end(), x);
    const auto i = static_cast<std::size_t>(upper - axis.begin()) - 1;
    return {i, (x - axis[i]) / (axis[i + 1] - axis[i])};
}

bool ascending(const std::vector<Real>& axis) {
    return !axis.empty() &&
           std::adjacent_find(axis.begin(), axis.end(), std::greater_equal<>()) == axis.end();
}

}  // namespace

void EffectiveFieldTable::check() const {
    const std::size_t points = frequencies_hz.size() * gammas.size();
    if (!ascending(frequencies_hz) || !ascending(gammas) || real_over_mp.size() != points ||
        imag_over_mp.size() != points || !(bed_mass_kg > 0.0)) {
        throw RunError(
            "effective field: expected ascending frequencies and Gammas, " +
            std::to_string(points) + " values of M' and M'' and a positive bed mass; got " +
            std::to_string(real_over_mp.size()) + " and " + std::to_string(imag_over_mp.size()));
    }
}

std::complex<Real> EffectiveFieldTable::at(Real frequency_hz, Real gamma) const {
    check();
    const std::size_t n = gammas.size();
    const auto [fi, fw] = bracket(frequencies_hz, frequency_hz);
    const auto [gi, gw] = bracket(gammas, gamma);
    const auto value = [&](const std::vector<Real>& grid) {
        const auto row = [&](std::size_t f) {
            const Real lo = grid[f * n + gi];
            return n == 1 ? lo : lo + gw * (grid[f * n + gi + 1] - lo);
        };
        const Real lo = row(fi);
        return frequencies_hz.size() == 1 ? lo : lo + fw * (row(fi + 1) - lo);
    };
    Real imag = value(imag_over_mp);
    // Below the table's first Gamma the bed rides with the container: what little it dissipates
    // there falls to nothing at rest.
    if (gamma < gammas.front()) {
        imag *= std::max(0.0, gamma) / gammas.front();
    }
    return {value(real_over_mp), imag};
}

DescribingFunction::DescribingFunction(Real initial_frequency_hz, Real min_hz, Real max_hz)
    : m_frequency_hz(initial_frequency_hz), m_min_hz(min_hz), m_max_hz(max_hz) {
    if (!(min_hz > 0.0) || !(max_hz >= min_hz) || !(initial_frequency_hz > 0.0)) {
        throw RunError(
            "describing function: expected 0 < min <= max frequency and a positive "
            "initial one");
    }
}

Real DescribingFunction::gamma_of(Real largest_displacement_m, Real largest_speed_m_s) const {
    const Real omega = 2.0 * pi * m_frequency_hz;
    return std::max(omega * omega * largest_displacement_m, omega * largest_speed_m_s) /
           standard_gravity;
}

void DescribingFunction::observe(Real time_s, Real displacement_m, Real velocity_m_s) {
    const bool crossed = m_last_displacement * displacement_m < 0.0;
    m_last_displacement = displacement_m;
    // A crossing closer to the last than a quarter of the table's shortest period is the
    // higher modes' ripple about zero, not the end of a half cycle.
    const Real shortest_half_period = 0.25 / m_max_hz;
    if (crossed &&
        (m_last_crossing_s < 0.0 || time_s - m_last_crossing_s >= shortest_half_period)) {
        if (m_last_crossing_s >= 0.0) {
            measure_frequency(time_s - m_last_crossing_s);
        }
        m_last_crossing_s = time_s;
        m_gamma = gamma_of(m_largest_displacement, m_largest_speed);
        m_largest_displacement = std::abs(displacement_m);
        m_largest_speed = std::abs(velocity_m_s);
        ++m_updates;
        return;
    }
    m_largest_displacement = std::max(m_largest_displacement, std::abs(displacement_m));
    m_largest_speed = std::max(m_largest_speed, std::abs(velocity_m_s));
    if (const Real rising = gamma_of(m_largest_displacement, m_largest_speed); rising > m_gamma) {
        m_gamma = rising;
        ++m_updates;
    }
}

void DescribingFunction::measure_frequency(Real half_period_s) {
    // Over a whole period, the last two half periods: a thrown bed makes the half cycle the
    // floor carries it and the one it is in flight unequal.
    const Real period_s =
        m_last_half_period_s > 0.0 ? m_last_half_period_s + half_period_s : 2.0 * half_period_s;
    m_last_half_period_s = half_period_s;
    const Real measured_hz = 1.0 / period_s;
    m_frequency_hz = std::clamp(measured_hz, m_min_hz, m_max_hz);
    m_lowest_hz = m_half_periods == 0 ? measured_hz : std::min(m_lowest_hz, measured_hz);
    m_highest_hz = std::max(m_highest_hz, measured_hz);
    ++m_half_periods;
    m_clamped_half_periods += m_frequency_hz != measured_hz ? 1 : 0;
}

}  // namespace pdamp
