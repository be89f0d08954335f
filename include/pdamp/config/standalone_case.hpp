#pragma once
// The resolved case as a TOML document that stands alone: every key with its value (SI, as
// `pdamp check` prints them), the whole material library in the case's own tables with
// `materials_file = ""` (no library file), and a Gmsh mesh by its absolute path. Every results
// folder keeps it as case.toml, and `pdamp run RESULTS/case.toml` repeats the run bit for bit.
//
//     write_file_atomically(folder / "case.toml", case_toml_file(config, "Made by ..."));
//
// Loading it gives a case of the same config hash (config/case_hash.hpp).

#include <string>

#include "pdamp/config/case_config.hpp"

namespace pdamp {

/// The document, without comments.
[[nodiscard]] std::string standalone_case_toml(const CaseConfig& config);

/// case.toml's text: a comment saying what made it, then standalone_case_toml.
[[nodiscard]] std::string case_toml_file(const CaseConfig& config, const std::string& made_by);

}  // namespace pdamp
