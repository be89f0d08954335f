#pragma once
// Materials and the contact properties of material pairs (configs/materials.toml).
//
//     const Material& steel = table.material("steel");
//     ContactPair pair = table.pair("steel", "acrylic");  // symmetric in its arguments

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "pdamp/core/error.hpp"
#include "pdamp/core/types.hpp"

namespace pdamp {

/// An isotropic linear-elastic solid.
struct Material {
    std::string name;
    Real density = 0.0;         ///< kg/m^3
    Real youngs_modulus = 0.0;  ///< Pa
    Real poisson_ratio = 0.0;
};

/// What a contact between two materials dissipates: the normal coefficient of restitution and
/// the Coulomb friction coefficients (static one for sticking, kinetic one while sliding).
/// How a contact resists rolling (dem/contact_law.hpp, "Rolling resistance"): not at all, by
/// a constant directional torque (CDT), or by an elastic-plastic rolling spring (EPSD2, as
/// LIGGGHTS defines it).
enum class RollingModel { none, cdt, epsd2 };

struct ContactPair {
    Real restitution = 1.0;
    Real friction_static = 0.0;
    Real friction_kinetic = 0.0;
    /// The coefficient of rolling friction mu_r (the resisting torque's lever over R*), and
    /// the model it acts through (the table's, MaterialTable::rolling_model()).
    Real rolling_friction = 0.0;
    RollingModel rolling_model = RollingModel::none;
};

class MaterialTable {
  public:
    /// Adds or replaces a material (a case config may override the library's values).
    void add_material(Material material, SourceLocation where = {});

    /// Sets one property of a pair, in either order of the names.
    void set_restitution(std::string_view a, std::string_view b, Real value,
                         SourceLocation where = {});
    void set_friction_static(std::string_view a, std::string_view b, Real value,
                             SourceLocation where = {});
    void set_friction_kinetic(std::string_view a, std::string_view b, Real value,
                              SourceLocation where = {});

    /// mu_r of a pair; a pair without one has none (0).
    void set_rolling_friction(std::string_view a, std::string_view b, Real value,
                              SourceLocation where = {});
    /// The rolling model of every pair (default none).
    void set_rolling_model(RollingModel model) { m_rolling_model = model; }
    [[nodiscard]] RollingModel rolling_model() const { return m_rolling_model; }

    [[nodiscard]] bool contains(std::string_view name) const;

    /// The material; InputError naming the known ones when it is not in the table.
    [[nodiscard]] const Material& material(std::string_view name) const;

    /// The pair's properties; InputError when any of the three is not set for the pair.
    [[nodiscard]] ContactPair pair(std::string_view a, std::string_view b) const;

    [[nodiscard]] const std::map<std::string, Material, std::less<>>& materials() const {
        return m_materials;
    }

    /// "a-b" with the names in alphabetical order: the key a pair is stored under.
    [[nodiscard]] static std::string pair_key(std::string_view a, std::string_view b);

    /// Checks every stored pair property: restitution in (0, 1], friction >= 0 and
    /// kinetic <= static; InputError at the value's location otherwise.
    void validate() const;

    /// What a pair has been given (each property may be unset) and where.
    struct PairEntry {
        std::optional<Real> restitution, friction_static, friction_kinetic, rolling_friction;
        SourceLocation where;
    };
    /// Every pair given a property, by pair_key.
    [[nodiscard]] const std::map<std::string, PairEntry, std::less<>>& pair_entries() const {
        return m_pairs;
    }

  private:
    std::map<std::string, Material, std::less<>> m_materials;
    std::map<std::string, PairEntry, std::less<>> m_pairs;
    std::map<std::string, SourceLocation, std::less<>> m_material_locations;
    RollingModel m_rolling_model = RollingModel::none;
};

}  // namespace pdamp
