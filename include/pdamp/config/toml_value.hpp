#pragma once
// One TOML value as TOML text that reads back to the same value: a real in its shortest exact
// decimal form ("0.4", not toml++'s round-trip "0.40000000000000002"; "1.0", not "1", which
// would read back as an integer), a string quoted and escaped, a list element by element. The
// resolved config (CaseConfig::resolved_toml) is written with it, and a sweep passes its values
// on as `--set KEY=VALUE` with it (study/sweep_config.hpp).

#include <optional>
#include <string>

#include <toml++/toml.h>

namespace pdamp {

/// nullopt for what has no such text here: a table, a date or a time.
[[nodiscard]] std::optional<std::string> toml_value_text(const toml::node& node);

}  // namespace pdamp
