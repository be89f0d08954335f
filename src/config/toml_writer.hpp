#pragma once
// Writes a resolved config as TOML text, each value as config/toml_value.hpp writes it.

#include <string>

#include <toml++/toml.h>

namespace pdamp::config::detail {

[[nodiscard]] std::string to_toml_text(const toml::table& root);

}  // namespace pdamp::config::detail
