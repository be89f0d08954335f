#include "pdamp/config/case_hash.hpp"

#include <cstdio>

#include <toml++/toml.h>

#include "pdamp/core/hash.hpp"
#include "toml_writer.hpp"

namespace pdamp {
namespace {

std::string exact(Real value) {
    char text[64];
    std::snprintf(text, sizeof(text), "%a", value);
    return text;
}

/// One line a material and one a pair that has all three properties, in name order.
std::string materials_text(const MaterialTable& table) {
    std::string text;
    for (const auto& [name, m] : table.materials()) {
        text += "material." + name + "=" + exact(m.density) + "," + exact(m.youngs_modulus) + "," +
                exact(m.poisson_ratio) + "\n";
    }
    for (auto a = table.materials().begin(); a != table.materials().end(); ++a) {
        for (auto b = a; b != table.materials().end(); ++b) {
            try {
                const ContactPair pair = table.pair(a->first, b->first);
                text += "pair." + MaterialTable::pair_key(a->first, b->first) + "=" +
                        exact(pair.restitution) + "," + exact(pair.friction_static) + "," +
                        exact(pair.friction_kinetic) +
                        // Rolling friction only where a model uses it (the hash follows what
                        // changes results).
                        (pair.rolling_model == RollingModel::none
                             ? std::string()
                             : "," + std::to_string(static_cast<int>(pair.rolling_model)) + "," +
                                   exact(pair.rolling_friction)) +
                        "\n";
            } catch (const InputError&) {
                // A pair never set: no case can use it.
            }
        }
    }
    return text;
}

}  // namespace

std::string case_identity_text(const CaseConfig& config, bool with_seed) {
    toml::table resolved = toml::parse(config.resolved_toml);
    resolved.erase("description");
    resolved.erase("materials_file");
    // The case's own material and pair tables (case.toml holds the whole library in them) are
    // in the merged table below: where they were given does not make another case.
    for (const char* table : {"materials", "restitution", "friction_static", "friction_kinetic"}) {
        resolved.erase(table);
    }
    if (!with_seed) {
        if (toml::table* particles = resolved["particles"].as_table()) {
            particles->erase("seed");
        }
        // The shaker's beds default to seeds from particles.seed on (config/case_config.hpp).
        if (toml::table* shake = resolved["shake"].as_table()) {
            shake->erase("seeds");
        }
    }
    return config::detail::to_toml_text(resolved) + "\n# materials\n" +
           materials_text(config.materials);
}

std::uint64_t case_config_hash(const CaseConfig& config) {
    return fnv1a64(case_identity_text(config, true));
}

std::uint64_t ensemble_config_hash(const CaseConfig& config) {
    return fnv1a64(case_identity_text(config, false));
}

}  // namespace pdamp
