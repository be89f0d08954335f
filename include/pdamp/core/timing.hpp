#pragma once
// Wall-clock timing of the stages a run reports (phase times, solver breakdowns).

#include <chrono>

#include "pdamp/core/types.hpp"

namespace pdamp {

/// Seconds of wall time since `start` (a std::chrono::steady_clock reading).
[[nodiscard]] inline Real seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<Real>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace pdamp
