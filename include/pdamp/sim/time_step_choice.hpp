#pragma once
// The DEM time step of a case: the Hertz contact time of every pair of bodies the case puts in
// contact (particle-particle, particle-wall, impactor-plate) at the largest expected speed,
// each resolved by dem's steps_per_contact(e) (time_step.hpp).

#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/types.hpp"

namespace pdamp {

struct PairTiming {
    std::string name;  ///< "particle-particle (steel-steel)"
    Real contact_time_s = 0.0;
    Real max_overlap_m = 0.0;
    Real steps_per_contact = 0.0;  ///< the automatic step's resolution of this pair
};

struct TimeStepChoice {
    Real speed_m_s = 0.0;  ///< the largest expected contact speed the step resolves
    std::vector<PairTiming> pairs;
    Real shortest_contact_time_s = 0.0;
    Real automatic_dt_s = 0.0;
    Real largest_dt_s = 0.0;
    Real dt_s = 0.0;  ///< the step the run uses
    bool automatic = true;
};

/// The case's time step: the automatic one, or time.dt when given and within the limit; an
/// InputError at time.dt's line when it is too large. A case with no contact at all takes
/// time.dt, or the output interval.
[[nodiscard]] TimeStepChoice choose_time_step(const CaseConfig& config);

}  // namespace pdamp
