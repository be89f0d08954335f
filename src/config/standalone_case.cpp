#include "pdamp/config/standalone_case.hpp"

#include <algorithm>

#include <toml++/toml.h>

#include "toml_writer.hpp"

namespace pdamp {
namespace {

toml::table material_tables(const MaterialTable& materials) {
    toml::table all;
    for (const auto& [name, material] : materials.materials()) {
        all.insert(name, toml::table{{"density", material.density},
                                     {"youngs_modulus", material.youngs_modulus},
                                     {"poisson_ratio", material.poisson_ratio}});
    }
    return all;
}

}  // namespace

std::string standalone_case_toml(const CaseConfig& config) {
    toml::table root = toml::parse(config.resolved_toml);
    root.insert_or_assign("materials_file", "");
    root.insert_or_assign("materials", material_tables(config.materials));
    toml::table restitution, friction_static, friction_kinetic;
    for (const auto& [key, entry] : config.materials.pair_entries()) {
        if (entry.restitution) {
            restitution.insert(key, *entry.restitution);
        }
        if (entry.friction_static) {
            friction_static.insert(key, *entry.friction_static);
        }
        if (entry.friction_kinetic) {
            friction_kinetic.insert(key, *entry.friction_kinetic);
        }
    }
    root.insert_or_assign("restitution", std::move(restitution));
    root.insert_or_assign("friction_static", std::move(friction_static));
    root.insert_or_assign("friction_kinetic", std::move(friction_kinetic));
    if (config.mesh.source == MeshSource::gmsh) {
        root["mesh"].as_table()->insert_or_assign(
            "file", std::filesystem::absolute(config.mesh.file).lexically_normal().string());
    }
    return config::detail::to_toml_text(root);
}

std::string case_toml_file(const CaseConfig& config, const std::string& made_by) {
    std::string comment = made_by;
    std::replace(comment.begin(), comment.end(), '\n', ' ');
    return "# The resolved case (SI units, every default filled in, the materials included),\n"
           "# runnable as it is: pdamp run case.toml.\n# " +
           comment + "\n" + standalone_case_toml(config);
}

}  // namespace pdamp
