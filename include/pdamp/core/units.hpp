#pragma once
// Quantities written with a unit ("400 mm", "3.2 GPa", "14.6 %"), converted to SI.
//
//     Real t = parse_quantity("5 mm", Dimension::length);      // 0.005
//     Real E = parse_quantity("3.2 GPa", Dimension::pressure); // 3.2e9

#include <string>
#include <string_view>

#include "pdamp/core/types.hpp"

namespace pdamp {

/// What a quantity measures; each has its SI unit and the other units accepted for it.
enum class Dimension {
    dimensionless,  ///< a pure number; also "14.6 %"
    length,
    mass,
    time,
    frequency,
    velocity,
    acceleration,
    angle,  ///< SI unit rad; "deg" accepted
    angular_velocity,
    force,
    pressure,
    density,
};

/// A readable name for messages ("a length").
[[nodiscard]] std::string_view dimension_name(Dimension dimension);

/// The units accepted for a dimension, comma separated, the SI one first ("m, mm, cm, um, km").
[[nodiscard]] std::string accepted_units(Dimension dimension);

/// Parses "<number> [unit]" and returns the value in SI. A missing unit means SI. Throws
/// std::invalid_argument naming the accepted units when the number or the unit is not understood.
[[nodiscard]] Real parse_quantity(std::string_view text, Dimension dimension);

}  // namespace pdamp
