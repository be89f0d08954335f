#include <stdexcept>

#include <gtest/gtest.h>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/units.hpp"

namespace pdamp {
namespace {

TEST(Units, BareNumberIsSi) {
    EXPECT_DOUBLE_EQ(parse_quantity("0.4", Dimension::length), 0.4);
    EXPECT_DOUBLE_EQ(parse_quantity("  -2.5e3 ", Dimension::force), -2.5e3);
    EXPECT_DOUBLE_EQ(parse_quantity("+7", Dimension::mass), 7.0);
}

TEST(Units, ConvertsToSi) {
    EXPECT_DOUBLE_EQ(parse_quantity("400 mm", Dimension::length), 0.4);
    EXPECT_DOUBLE_EQ(parse_quantity("8.5mm", Dimension::length), 8.5e-3);
    EXPECT_DOUBLE_EQ(parse_quantity("3.2 GPa", Dimension::pressure), 3.2e9);
    EXPECT_DOUBLE_EQ(parse_quantity("14.6 %", Dimension::dimensionless), 0.146);
    EXPECT_DOUBLE_EQ(parse_quantity("7.85 g/cm^3", Dimension::density), 7850.0);
    EXPECT_DOUBLE_EQ(parse_quantity("10 us", Dimension::time), 1e-5);
    EXPECT_DOUBLE_EQ(parse_quantity("90 deg", Dimension::angle), pi / 2.0);
    EXPECT_DOUBLE_EQ(parse_quantity("60 rpm", Dimension::angular_velocity), 2.0 * pi);
    EXPECT_DOUBLE_EQ(parse_quantity("36 km/h", Dimension::velocity), 10.0);
    EXPECT_DOUBLE_EQ(parse_quantity("1.5 kHz", Dimension::frequency), 1500.0);
    EXPECT_DOUBLE_EQ(parse_quantity("12 g", Dimension::mass), 0.012);
}

TEST(Units, SubUnitsGiveTheNearestDouble) {
    // "50 us" must be the literal 5e-5, not 50 * 1e-6 = 4.9999999999999996e-05.
    EXPECT_EQ(parse_quantity("50 us", Dimension::time), 5e-5);
    EXPECT_EQ(parse_quantity("8.5 mm", Dimension::length), 0.0085);
    EXPECT_EQ(parse_quantity("14.6 %", Dimension::dimensionless), 0.146);
    EXPECT_EQ(parse_quantity("60 g", Dimension::mass), 0.06);
}

TEST(Units, UnknownUnitNamesTheAcceptedOnes) {
    try {
        (void)parse_quantity("400 inch", Dimension::length);
        FAIL() << "no error for an unknown unit";
    } catch (const std::invalid_argument& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("unknown unit 'inch'"), std::string::npos) << message;
        EXPECT_NE(message.find("a length"), std::string::npos) << message;
        EXPECT_NE(message.find("m, mm, cm"), std::string::npos) << message;
    }
}

TEST(Units, UnitOfAnotherDimensionIsRefused) {
    EXPECT_THROW((void)parse_quantity("3 GPa", Dimension::length), std::invalid_argument);
    EXPECT_THROW((void)parse_quantity("5 mm", Dimension::pressure), std::invalid_argument);
    EXPECT_THROW((void)parse_quantity("5 MM", Dimension::length), std::invalid_argument);
}

TEST(Units, TextWithoutNumberIsRefused) {
    EXPECT_THROW((void)parse_quantity("mm", Dimension::length), std::invalid_argument);
    EXPECT_THROW((void)parse_quantity("", Dimension::length), std::invalid_argument);
    EXPECT_THROW((void)parse_quantity("nan", Dimension::length), std::invalid_argument);
    EXPECT_THROW((void)parse_quantity("inf m", Dimension::length), std::invalid_argument);
}

}  // namespace
}  // namespace pdamp
