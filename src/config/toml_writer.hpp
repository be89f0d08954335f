#pragma once
// Writes a resolved config as TOML text with the shortest decimal form of each number that
// reads back to the same double ("0.4", not toml++'s round-trip "0.40000000000000002").

#include <string>

#include <toml++/toml.h>

namespace pdamp::config::detail {

[[nodiscard]] std::string to_toml_text(const toml::table& root);

}  // namespace pdamp::config::detail
