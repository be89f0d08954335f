#include "pdamp/io/modes_output.hpp"

#include <chrono>
#include <cstdio>
#include <sstream>

#include <toml++/toml.h>

#include "pdamp/config/case_hash.hpp"
#include "pdamp/config/standalone_case.hpp"
#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/hash.hpp"

namespace pdamp {

namespace {

nlohmann::json to_json(const VecX& values) {
    nlohmann::json list = nlohmann::json::array();
    for (Index i = 0; i < values.size(); ++i) {
        list.push_back(values(i));
    }
    return list;
}

}  // namespace

nlohmann::json config_json(const CaseConfig& config) {
    try {
        const toml::table table = toml::parse(config.resolved_toml);
        std::ostringstream text;
        text << toml::json_formatter{table};
        return nlohmann::json::parse(text.str());
    } catch (const std::exception&) {
        return config.resolved_toml;
    }
}

void add_provenance(nlohmann::json& j, const CaseConfig& config, const Provenance& provenance) {
    const auto text_or_null = [](const std::string& text) {
        return text.empty() ? nlohmann::json(nullptr) : nlohmann::json(text);
    };
    j["pdamp_version"] = std::string(pdamp_version());
    j["command_line"] = text_or_null(provenance.command_line);
    j["started_at"] = text_or_null(provenance.started_at);
    j["config_hash"] = hash_hex(case_config_hash(config));
}

void write_case_toml(const std::filesystem::path& folder, const CaseConfig& config,
                     const Provenance& provenance) {
    std::string made_by = "Made by pdamp " + std::string(pdamp_version());
    if (!provenance.command_line.empty()) {
        made_by += " (" + provenance.command_line + ", " + provenance.started_at + ")";
    }
    write_file_atomically(folder / "case.toml",
                          case_toml_file(config, made_by + " from " + config.source_file.string()));
}

nlohmann::json modes_json(const OfflineResult& offline, const CaseConfig& config,
                          const std::string& basis_file_name, const Provenance& provenance) {
    const ModalBasis& basis = offline.basis;
    const EigenResult& eigen = offline.eigen;
    nlohmann::json j;
    // The eigenmodes' frequencies; the enrichment's Ritz values under their own key.
    const Index eigenmodes = basis.eigenmode_count();
    j["frequencies_hz"] = to_json(basis.frequencies_hz.head(eigenmodes));
    j["basis_vectors"] = basis.mode_count();
    j["enrichment"] = {
        {"kind", to_string(config.modes.enrichment)},
        {"ritz_blocks",
         config.modes.enrichment == ModeEnrichment::none ? 0 : config.modes.ritz_blocks},
        {"vectors", basis.enrichment_count},
        {"offered", offline.enrichment.candidates},
        {"dropped", offline.enrichment.dropped},
        {"smallest_kept_fraction", offline.enrichment.smallest_kept_fraction},
        {"ritz_frequencies_hz", to_json(basis.frequencies_hz.tail(basis.enrichment_count))},
        {"time_s", offline.timings.enrichment_s},
    };
    j["modal_mass_center_kg"] = basis.modal_mass_center_kg(0);
    j["k1_n_per_m"] = basis.k1_n_per_m;
    j["k1_footprint_mean_n_per_m"] = basis.k1_footprint_mean_n_per_m;
    j["k1_centre_point_n_per_m"] = basis.k1_centre_point_n_per_m;
    j["k1_definition"] = k1_definition;
    if (config.container) {
        j["container_attachment"] = to_string(config.container->attachment);
    }
    j["m1_kg"] = basis.m1_kg;
    j["plate_mass_kg"] = basis.plate_mass_kg;
    j["container_mass_kg"] = basis.container_mass_kg;
    j["nodes"] = basis.nodes;
    j["dofs"] = basis.dofs;
    j["elements"] = basis.elements;
    j["eigensolver"] = {
        {"name", "arpack-ng shift-invert (mode 3) on a CHOLMOD supernodal Cholesky factorisation"},
        {"converged", eigen.converged},
        {"time_s", offline.timings.factorise_s + offline.timings.iterate_s},
        {"shift", eigen.shift},
        {"requested", eigen.requested},
        {"ncv", eigen.ncv},
        {"iterations", eigen.iterations},
        {"operator_applications", eigen.operator_applications},
        {"max_relative_residual", eigen.residuals.maxCoeff()},
        {"orthogonality_error", eigen.orthogonality_error},
        {"ordering", eigen.cholesky.ordering},
        {"nnz_factor", eigen.cholesky.nnz_factor},
        {"blas", offline.blas},
    };
    j["relative_residuals"] = to_json(eigen.residuals);
    j["particle_count"] = offline.particles.count;
    // particle_mass_kg is the bed's total here (summary.json's is one sphere's): both files
    // also say which by name.
    j["particle_mass_kg"] = offline.particles.total_mass_kg;
    j["particle_mass_total_kg"] = offline.particles.total_mass_kg;
    j["particle_mass_each_kg"] = offline.particles.particle_mass_kg;
    j["mass_ratio"] = offline.particles.mass_ratio;
    j["plate"] = {
        {"length", config.plate.length},
        {"width", config.plate.width},
        {"thickness", config.plate.thickness},
        {"density", offline.material.density},
        {"youngs_modulus", offline.material.youngs_modulus},
        {"poisson_ratio", offline.material.poisson_ratio},
    };
    nlohmann::json mesh = {
        {"source", config.mesh.source == MeshSource::gmsh ? "gmsh" : "structured"}};
    if (config.mesh.source == MeshSource::gmsh) {
        mesh["file"] = config.mesh.file.string();
    } else {
        mesh["nx"] = config.mesh.nx;
        mesh["ny"] = config.mesh.ny;
        mesh["nz"] = config.mesh.nz;
    }
    j["mesh"] = mesh;
    j["timings_s"] = {
        {"mesh", offline.timings.mesh_s},           {"assembly", offline.timings.assembly_s},
        {"factorise", offline.timings.factorise_s}, {"iterate", offline.timings.iterate_s},
        {"static", offline.timings.static_s},       {"enrichment", offline.timings.enrichment_s},
        {"total", offline.timings.total_s},
    };
    j["basis"] = {{"file", basis_file_name}, {"content_hash", hash_hex(basis.content_hash)}};
    j["config"] = config_json(config);
    add_provenance(j, config, provenance);
    return j;
}

std::vector<PointField> mode_shape_fields(const OfflineResult& offline) {
    const MatX full = offline.dofs.expand(free_dof_vectors(offline.tie, offline.eigen.modes));
    std::vector<PointField> fields;
    const Index count = full.cols();
    const int width = count >= 100 ? 3 : (count >= 10 ? 2 : 1);
    for (Index i = 0; i < count; ++i) {
        char name[64];
        std::snprintf(name, sizeof(name), "mode_%0*ld_%.2fHz", width, static_cast<long>(i + 1),
                      offline.basis.frequencies_hz(i));
        PointField field;
        field.name = name;
        field.values = full.col(i).reshaped(3, offline.mesh.node_count());
        fields.push_back(std::move(field));
    }
    return fields;
}

ModesFiles write_modes_outputs(const std::filesystem::path& folder, const OfflineResult& offline,
                               const CaseConfig& config, const Provenance& provenance) {
    const auto start = std::chrono::steady_clock::now();
    ModesFiles files;
    files.json = folder / "modes.json";
    files.basis = folder / "modes.basis";
    files.vtu = folder / "modes.vtu";
    write_case_toml(folder, config, provenance);
    write_basis_file(files.basis, offline.basis);
    write_vtu(files.vtu, offline.mesh, mode_shape_fields(offline));
    write_file_atomically(
        files.json,
        modes_json(offline, config, files.basis.filename().string(), provenance).dump(2) + "\n");
    files.write_s = std::chrono::duration<Real>(std::chrono::steady_clock::now() - start).count();
    return files;
}

}  // namespace pdamp
