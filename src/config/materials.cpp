#include "pdamp/config/materials.hpp"

#include <algorithm>

namespace pdamp {

void MaterialTable::add_material(Material material, SourceLocation where) {
    m_material_locations[material.name] = std::move(where);
    std::string name = material.name;
    m_materials.insert_or_assign(std::move(name), std::move(material));
}

std::string MaterialTable::pair_key(std::string_view a, std::string_view b) {
    return a <= b ? std::string(a) + "-" + std::string(b) : std::string(b) + "-" + std::string(a);
}

void MaterialTable::set_restitution(std::string_view a, std::string_view b, Real value,
                                    SourceLocation where) {
    PairEntry& entry = m_pairs[pair_key(a, b)];
    entry.restitution = value;
    entry.where = std::move(where);
}

void MaterialTable::set_friction_static(std::string_view a, std::string_view b, Real value,
                                        SourceLocation where) {
    PairEntry& entry = m_pairs[pair_key(a, b)];
    entry.friction_static = value;
    entry.where = std::move(where);
}

void MaterialTable::set_friction_kinetic(std::string_view a, std::string_view b, Real value,
                                         SourceLocation where) {
    PairEntry& entry = m_pairs[pair_key(a, b)];
    entry.friction_kinetic = value;
    entry.where = std::move(where);
}

void MaterialTable::set_rolling_friction(std::string_view a, std::string_view b, Real value,
                                         SourceLocation where) {
    PairEntry& entry = m_pairs[pair_key(a, b)];
    entry.rolling_friction = value;
    entry.where = std::move(where);
}

bool MaterialTable::contains(std::string_view name) const {
    return m_materials.contains(name);
}

const Material& MaterialTable::material(std::string_view name) const {
    const auto found = m_materials.find(name);
    if (found == m_materials.end()) {
        std::string known;
        for (const auto& [key, value] : m_materials) {
            known += (known.empty() ? "" : ", ") + key;
        }
        throw InputError("unknown material '" + std::string(name) + "'; known: " + known);
    }
    return found->second;
}

ContactPair MaterialTable::pair(std::string_view a, std::string_view b) const {
    const std::string key = pair_key(a, b);
    const auto found = m_pairs.find(key);
    const auto missing = [&](const char* table) {
        return InputError("no " + std::string(table) + " for the material pair '" + key +
                          "': add `" + key + " = ...` to the [" + table +
                          "] table of the materials file or the case");
    };
    if (found == m_pairs.end() || !found->second.restitution) {
        throw missing("restitution");
    }
    if (!found->second.friction_static) {
        throw missing("friction_static");
    }
    if (!found->second.friction_kinetic) {
        throw missing("friction_kinetic");
    }
    const PairEntry& entry = found->second;
    return {*entry.restitution, *entry.friction_static, *entry.friction_kinetic,
            entry.rolling_friction.value_or(0.0), m_rolling_model};
}

void MaterialTable::validate() const {
    for (const auto& [name, material] : m_materials) {
        const SourceLocation& where = m_material_locations.at(name);
        if (!(material.density > 0.0)) {
            throw InputError(where, "materials." + name + ".density", "expected a value > 0");
        }
        if (!(material.youngs_modulus > 0.0)) {
            throw InputError(where, "materials." + name + ".youngs_modulus",
                             "expected a value > 0");
        }
        if (!(material.poisson_ratio > -1.0 && material.poisson_ratio < 0.5)) {
            throw InputError(where, "materials." + name + ".poisson_ratio",
                             "expected a value > -1 and < 0.5");
        }
    }
    for (const auto& [key, entry] : m_pairs) {
        const std::string_view name(key);
        const auto dash = name.find('-');
        for (const std::string_view part : {name.substr(0, dash), name.substr(dash + 1)}) {
            if (!contains(part)) {
                throw InputError(entry.where, key,
                                 "the pair names the unknown material '" + std::string(part) + "'");
            }
        }
        if (entry.restitution && !(*entry.restitution > 0.0 && *entry.restitution <= 1.0)) {
            throw InputError(entry.where, "restitution." + key, "expected a value > 0 and <= 1");
        }
        if (entry.friction_static && *entry.friction_static < 0.0) {
            throw InputError(entry.where, "friction_static." + key, "expected a value >= 0");
        }
        if (entry.friction_kinetic && *entry.friction_kinetic < 0.0) {
            throw InputError(entry.where, "friction_kinetic." + key, "expected a value >= 0");
        }
        if (entry.friction_static && entry.friction_kinetic &&
            *entry.friction_kinetic > *entry.friction_static) {
            throw InputError(entry.where, "friction_kinetic." + key,
                             "expected a value <= friction_static." + key +
                                 " (sliding friction cannot exceed static friction)");
        }
    }
}

}  // namespace pdamp
