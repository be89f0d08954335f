#include "pdamp/core/units.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <span>
#include <stdexcept>

#include "pdamp/core/constants.hpp"

namespace pdamp {
namespace {

/// value_si = value * multiplier / divisor. Sub-units divide, so that "50 us" is exactly the
/// double nearest 5e-5 (50 * 1e-6 is not: 1e-6 has no exact binary form).
struct Unit {
    std::string_view symbol;
    Real multiplier;
    Real divisor = 1.0;
};

// The SI unit of each dimension is listed first. Symbols are case sensitive ("mm" is not "Mm").
constexpr std::array dimensionless_units{Unit{"", 1.0}, Unit{"%", 1.0, 1e2}};
constexpr std::array length_units{Unit{"m", 1.0}, Unit{"mm", 1.0, 1e3}, Unit{"cm", 1.0, 1e2},
                                  Unit{"um", 1.0, 1e6}, Unit{"km", 1e3}};
constexpr std::array mass_units{Unit{"kg", 1.0}, Unit{"g", 1.0, 1e3}, Unit{"mg", 1.0, 1e6},
                                Unit{"t", 1e3}};
constexpr std::array time_units{Unit{"s", 1.0}, Unit{"ms", 1.0, 1e3}, Unit{"us", 1.0, 1e6},
                                Unit{"ns", 1.0, 1e9}, Unit{"min", 60.0}};
constexpr std::array frequency_units{Unit{"Hz", 1.0}, Unit{"kHz", 1e3}, Unit{"MHz", 1e6}};
constexpr std::array velocity_units{Unit{"m/s", 1.0}, Unit{"mm/s", 1.0, 1e3},
                                    Unit{"cm/s", 1.0, 1e2}, Unit{"km/h", 1.0, 3.6}};
constexpr std::array acceleration_units{Unit{"m/s^2", 1.0}, Unit{"g0", standard_gravity}};
constexpr std::array angle_units{Unit{"rad", 1.0}, Unit{"deg", pi, 180.0}};
constexpr std::array angular_velocity_units{Unit{"rad/s", 1.0}, Unit{"rpm", 2.0 * pi, 60.0},
                                            Unit{"deg/s", pi, 180.0}};
constexpr std::array force_units{Unit{"N", 1.0}, Unit{"mN", 1.0, 1e3}, Unit{"kN", 1e3}};
constexpr std::array pressure_units{Unit{"Pa", 1.0}, Unit{"kPa", 1e3}, Unit{"MPa", 1e6},
                                    Unit{"GPa", 1e9}};
constexpr std::array density_units{Unit{"kg/m^3", 1.0}, Unit{"g/cm^3", 1e3}};

template <std::size_t N>
constexpr std::span<const Unit> as_span(const std::array<Unit, N>& units) {
    return {units.data(), N};
}

std::span<const Unit> units_of(Dimension dimension) {
    switch (dimension) {
        case Dimension::dimensionless:
            return as_span(dimensionless_units);
        case Dimension::length:
            return as_span(length_units);
        case Dimension::mass:
            return as_span(mass_units);
        case Dimension::time:
            return as_span(time_units);
        case Dimension::frequency:
            return as_span(frequency_units);
        case Dimension::velocity:
            return as_span(velocity_units);
        case Dimension::acceleration:
            return as_span(acceleration_units);
        case Dimension::angle:
            return as_span(angle_units);
        case Dimension::angular_velocity:
            return as_span(angular_velocity_units);
        case Dimension::force:
            return as_span(force_units);
        case Dimension::pressure:
            return as_span(pressure_units);
        case Dimension::density:
            return as_span(density_units);
    }
    return {};
}

std::string_view trim(std::string_view text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string_view::npos) {
        return {};
    }
    const auto last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

}  // namespace

std::string_view dimension_name(Dimension dimension) {
    switch (dimension) {
        case Dimension::dimensionless:
            return "a number";
        case Dimension::length:
            return "a length";
        case Dimension::mass:
            return "a mass";
        case Dimension::time:
            return "a time";
        case Dimension::frequency:
            return "a frequency";
        case Dimension::velocity:
            return "a velocity";
        case Dimension::acceleration:
            return "an acceleration";
        case Dimension::angle:
            return "an angle";
        case Dimension::angular_velocity:
            return "an angular velocity";
        case Dimension::force:
            return "a force";
        case Dimension::pressure:
            return "a pressure";
        case Dimension::density:
            return "a density";
    }
    return "a quantity";
}

std::string accepted_units(Dimension dimension) {
    std::string list;
    for (const Unit& unit : units_of(dimension)) {
        if (unit.symbol.empty()) {
            continue;
        }
        if (!list.empty()) {
            list += ", ";
        }
        list += unit.symbol;
    }
    return list;
}

Real parse_quantity(std::string_view text, Dimension dimension) {
    const std::string_view trimmed = trim(text);
    Real number = 0.0;
    const char* begin = trimmed.data();
    const char* end = trimmed.data() + trimmed.size();
    if (!trimmed.empty() && *begin == '+') {
        ++begin;  // from_chars takes no leading '+'
    }
    const auto [number_end, status] = std::from_chars(begin, end, number);
    if (status != std::errc() || !std::isfinite(number)) {
        throw std::invalid_argument("'" + std::string(text) +
                                    "' does not start with a number; expected " +
                                    std::string(dimension_name(dimension)) + " such as \"5 " +
                                    std::string(units_of(dimension).back().symbol) + "\"");
    }
    const std::string_view symbol = trim(std::string_view(number_end, end));
    for (const Unit& unit : units_of(dimension)) {
        if (unit.symbol == symbol || (symbol.empty() && &unit == units_of(dimension).data())) {
            return number * unit.multiplier / unit.divisor;
        }
    }
    throw std::invalid_argument("unknown unit '" + std::string(symbol) + "' for " +
                                std::string(dimension_name(dimension)) +
                                "; accepted: " + accepted_units(dimension));
}

}  // namespace pdamp
