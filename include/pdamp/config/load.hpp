#pragma once
// Reading case and material files. Config files are strict: an unknown key, a wrong type, a
// missing required value or an impossible value is an InputError naming the file, line, key
// and what was expected.
//
//     CaseConfig config = load_case("configs/default.toml", {"particles.material=copper"});

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/config/materials.hpp"

namespace pdamp {

/// Reads a case file. `overrides` are `--set` assignments "dotted.key=VALUE", applied in order
/// over the file's values and checked the same way; VALUE is read as a TOML value, and a bare
/// word that is not one is taken as a string. The materials come from the file named by the
/// top-level key `materials_file` (default "materials.toml"), relative to the case file's
/// folder, and may be overridden by the case's own [materials.*], [restitution],
/// [friction_static] and [friction_kinetic] tables.
[[nodiscard]] CaseConfig load_case(const std::filesystem::path& file,
                                   const std::vector<std::string>& overrides = {});

/// As load_case, from TOML text; `source_name` names it in messages and locates the materials
/// file (its folder), as the case file's path does for load_case.
[[nodiscard]] CaseConfig parse_case(std::string_view text, const std::filesystem::path& source_name,
                                    const std::vector<std::string>& overrides = {});

/// Reads a materials library ([materials.<name>] tables and the pair tables).
[[nodiscard]] MaterialTable load_materials(const std::filesystem::path& file);

}  // namespace pdamp
