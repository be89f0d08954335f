#pragma once
// The outputs of `pdamp modes` (docs/interface.md, "Outputs"): modes.json, the basis file and
// modes.vtu, in one results folder, each written atomically.
//
//     nlohmann::json j = modes_json(offline, config);   // exactly docs/interface.md's keys, and
//     more ModesFiles files = write_modes_outputs("results/plate_bare", offline, config);

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/version.hpp"
#include "pdamp/io/vtu_writer.hpp"
#include "pdamp/modal/offline_stage.hpp"

namespace pdamp {

/// modes.json's content. Keys of docs/interface.md: frequencies_hz, modal_mass_center_kg,
/// k1_n_per_m, m1_kg, plate_mass_kg, container_mass_kg, nodes, dofs, elements, eigensolver
/// {name, converged, time_s}, particle_count, particle_mass_kg, plate {length, width, thickness,
/// density, youngs_modulus, poisson_ratio}, config (the resolved config as an object). Added:
/// k1_footprint_mean_n_per_m, k1_centre_point_n_per_m (the readings beside k1) and
/// k1_definition (modal/equivalent_mass.hpp), container_attachment (with a container),
/// relative_residuals, mass_ratio (as realised by the integer count), mesh, timings_s,
/// basis {file, content_hash}, and eigensolver details (shift, requested, ncv, iterations,
/// operator applications, orthogonality error, ordering, nnz_factor, blas).
[[nodiscard]] nlohmann::json modes_json(const OfflineResult& offline, const CaseConfig& config,
                                        const std::string& basis_file_name = "modes.basis",
                                        const Provenance& provenance = {});

/// The resolved config (CaseConfig::resolved_toml) as JSON: an object, or the TOML text as a
/// string should it not parse.
[[nodiscard]] nlohmann::json config_json(const CaseConfig& config);

/// Adds how a result was made to its JSON: pdamp_version, command_line, started_at (each
/// null when unknown) and config_hash.
void add_provenance(nlohmann::json& j, const CaseConfig& config, const Provenance& provenance);

/// Writes case.toml (config/standalone_case.hpp) into `folder`, atomically.
void write_case_toml(const std::filesystem::path& folder, const CaseConfig& config,
                     const Provenance& provenance);

/// The mode shapes as point fields: mode i as "mode_<i>_<f>Hz", 3 x nodes (zero at clamped
/// nodes), mass-normalised.
[[nodiscard]] std::vector<PointField> mode_shape_fields(const OfflineResult& offline);

struct ModesFiles {
    std::filesystem::path json, basis, vtu;
    Real write_s = 0.0;
};

/// Writes case.toml, modes.json, modes.basis and modes.vtu in `folder`.
ModesFiles write_modes_outputs(const std::filesystem::path& folder, const OfflineResult& offline,
                               const CaseConfig& config, const Provenance& provenance = {});

}  // namespace pdamp
