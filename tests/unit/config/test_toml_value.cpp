// TOML values written back as TOML text: each reads back to the same value.

#include <gtest/gtest.h>

#include "pdamp/config/toml_value.hpp"

namespace pdamp {
namespace {

/// The value of `text` ("value = ...") written again and read back.
toml::table round_trip(const std::string& text) {
    const toml::table first = toml::parse("value = " + text);
    const std::optional<std::string> written = toml_value_text(*first.get("value"));
    EXPECT_TRUE(written) << text;
    return toml::parse("value = " + written.value_or("0"));
}

TEST(TomlValue, RealsTakeTheirShortestExactFormAndStayReals) {
    EXPECT_EQ(toml_value_text(toml::value<double>(0.4)), "0.4");
    EXPECT_EQ(toml_value_text(toml::value<double>(1.0)), "1.0");
    EXPECT_EQ(toml_value_text(toml::value<double>(3e-2)), "0.03");
    for (const double x : {0.1 + 0.2, 1e-300, 6.02214076e23, -2.5}) {
        EXPECT_EQ(round_trip(std::to_string(x)).get("value")->value_exact<double>(),
                  toml::parse("value = " + std::to_string(x)).get("value")->value_exact<double>());
    }
    const double third = 1.0 / 3.0;
    const std::string written = *toml_value_text(toml::value<double>(third));
    EXPECT_EQ(toml::parse("value = " + written).get("value")->value_exact<double>(), third);
}

TEST(TomlValue, StringsAreEscapedListsWrittenElementByElement) {
    EXPECT_EQ(toml_value_text(toml::value<std::string>("14.6 %")), "\"14.6 %\"");
    const std::string awkward = "a \"quoted\" \\ path\twith\nlines and \x01";
    EXPECT_EQ(round_trip(*toml_value_text(toml::value<std::string>(awkward)))
                  .get("value")
                  ->value_exact<std::string>(),
              awkward);
    EXPECT_EQ(toml_value_text(*toml::parse("value = [1, 2.0, \"x\", true]").get("value")),
              "[1, 2.0, \"x\", true]");
    EXPECT_FALSE(toml_value_text(*toml::parse("value = { a = 1 }").get("value")));
    EXPECT_FALSE(toml_value_text(*toml::parse("value = 1979-05-27").get("value")));
}

}  // namespace
}  // namespace pdamp
