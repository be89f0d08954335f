#pragma once
// The share of a loop's wall time spent in one part of it (the plate model in the coupling
// loop), sampled over windows of consecutive iterations. Each window contributes the ratio of
// the part's time to the window's, both less the clock reads' own cost; the share is the
// median of those ratios. A window in which the process was descheduled (a time slice is
// milliseconds, a window some 100 us) is an outlier the median ignores, where a sum of the
// part's intervals would add the whole slice to the part whenever it fell inside one of them.

#include <vector>

#include "pdamp/core/types.hpp"

namespace pdamp {

class SampledTimeShare {
  public:
    /// `clock_read_s`: what an empty interval between two clock reads measures.
    explicit SampledTimeShare(Real clock_read_s) : m_clock_read_s(clock_read_s) {}

    /// A window of `timed_parts` timed intervals of the part summing to `part_s`, inside a
    /// window of `window_s` that also holds their clock reads.
    void add_window(Real part_s, Real window_s, Index timed_parts);

    [[nodiscard]] Index windows() const { return static_cast<Index>(m_ratios.size()); }
    /// The median window's ratio, in [0, 1]; 0 without windows.
    [[nodiscard]] Real share() const;

  private:
    Real m_clock_read_s = 0.0;
    std::vector<Real> m_ratios;
};

}  // namespace pdamp
