#include "pdamp/sim/time_share.hpp"

#include <algorithm>

namespace pdamp {

void SampledTimeShare::add_window(Real part_s, Real window_s, Index timed_parts) {
    // Each timed interval holds about one clock read's cost; the window holds both reads of
    // every interval.
    const Real reads = static_cast<Real>(timed_parts) * m_clock_read_s;
    const Real part = std::max(0.0, part_s - reads);
    const Real window = window_s - 2.0 * reads;
    if (window > 0.0) {
        m_ratios.push_back(std::min(1.0, part / window));
    }
}

Real SampledTimeShare::share() const {
    if (m_ratios.empty()) {
        return 0.0;
    }
    std::vector<Real> ratios = m_ratios;
    const auto middle = ratios.begin() + static_cast<std::ptrdiff_t>(ratios.size() / 2);
    std::nth_element(ratios.begin(), middle, ratios.end());
    if (ratios.size() % 2 == 1) {
        return *middle;
    }
    return 0.5 * (*middle + *std::max_element(ratios.begin(), middle));
}

}  // namespace pdamp
