#pragma once

#include <numbers>

#include "pdamp/core/types.hpp"

namespace pdamp {

inline constexpr Real pi = std::numbers::pi_v<Real>;

/// Standard gravity (CGPM 1901), m/s^2.
inline constexpr Real standard_gravity = 9.80665;

}  // namespace pdamp
