// pdamp contact: one binary collision (sphere-sphere or sphere-wall) with the configured contact
// law, for calibration; writes contact.json.
//
//     pdamp contact --material steel --diameter "4 mm" --speed 1 --angle 30
//     pdamp contact --material steel --target wall --other acrylic --diameter 12.7mm --speed 4.41

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "pdamp/config/load.hpp"
#include "pdamp/core/atomic_file.hpp"
#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/units.hpp"
#include "pdamp/dem/binary_collision.hpp"
#include "pdamp/dem/hertz.hpp"
#include "pdamp/dem/rolling_stop.hpp"
#include "pdamp/sim/case_checks.hpp"

namespace pdamp::app {
namespace {

struct ContactOptions {
    CommonOptions common;
    std::string materials_file = "configs/materials.toml";
    std::string material;
    std::string target = "sphere";
    std::string other;
    std::string diameter;
    std::string other_diameter;
    std::string speed;
    std::string angle = "0";
    std::string omega = "0";
    std::optional<Real> restitution;
    std::optional<Real> friction;
    std::optional<Real> rolling_friction;
    std::string rolling_model;
    std::string dt;
};

Real quantity(const std::string& option, const std::string& text, Dimension dimension) {
    try {
        return parse_quantity(text, dimension);
    } catch (const std::invalid_argument& error) {
        throw InputError(fmt::format("{}: {}", option, error.what()));
    }
}

// --angle: a bare number is in degrees (docs/interface.md); "0.5 rad" or "30 deg" also work.
Real angle_radians(const std::string& text) {
    try {
        std::size_t used = 0;
        const Real degrees = std::stod(text, &used);
        if (text.find_first_not_of(" \t", used) == std::string::npos) {
            return degrees * pi / 180.0;
        }
    } catch (const std::logic_error&) {
        // Not a bare number: read it with its unit below.
    }
    return quantity("--angle", text, Dimension::angle);
}

// --set for this command edits the material library: materials.<name>.<property>=VALUE or
// <restitution|friction_static|friction_kinetic>.<a>-<b>=VALUE.
void apply_override(MaterialTable& table, const std::string& assignment) {
    const SourceLocation where{"--set"};
    const auto equals = assignment.find('=');
    if (equals == std::string::npos) {
        throw InputError(where, assignment, "expected KEY=VALUE");
    }
    const std::string key = assignment.substr(0, equals);
    const std::string value = assignment.substr(equals + 1);
    const auto dot = key.find('.');
    const std::string head = key.substr(0, dot);
    const std::string rest = dot == std::string::npos ? "" : key.substr(dot + 1);
    if (head == "materials") {
        const auto second = rest.find('.');
        if (second == std::string::npos) {
            throw InputError(where, key, "expected materials.<name>.<property>");
        }
        Material material = table.material(rest.substr(0, second));
        const std::string property = rest.substr(second + 1);
        if (property == "density") {
            material.density = quantity(key, value, Dimension::density);
        } else if (property == "youngs_modulus") {
            material.youngs_modulus = quantity(key, value, Dimension::pressure);
        } else if (property == "poisson_ratio") {
            material.poisson_ratio = quantity(key, value, Dimension::dimensionless);
        } else {
            throw InputError(where, key,
                             "unknown material property (density, youngs_modulus, poisson_ratio)");
        }
        table.add_material(material, where);
        return;
    }
    const auto dash = rest.find('-');
    if (dash == std::string::npos ||
        (head != "restitution" && head != "friction_static" && head != "friction_kinetic")) {
        throw InputError(where, key,
                         "pdamp contact takes --set materials.<name>.<property>=V or "
                         "<restitution|friction_static|friction_kinetic>.<a>-<b>=V");
    }
    const std::string a = rest.substr(0, dash);
    const std::string b = rest.substr(dash + 1);
    const Real number = quantity(key, value, Dimension::dimensionless);
    if (head == "restitution") {
        table.set_restitution(a, b, number, where);
    } else if (head == "friction_static") {
        table.set_friction_static(a, b, number, where);
    } else {
        table.set_friction_kinetic(a, b, number, where);
    }
}

nlohmann::json number_or_null(Real x) {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

RollingModel rolling_model_named(const std::string& name) {
    if (name == "cdt") {
        return RollingModel::cdt;
    }
    if (name == "epsd2") {
        return RollingModel::epsd2;
    }
    return RollingModel::none;
}

std::string_view name_of(RollingModel model) {
    return model == RollingModel::cdt ? "cdt" : model == RollingModel::epsd2 ? "epsd2" : "none";
}

/// --target floor: a sphere rolling to a stop on a horizontal wall of the other material
/// (dem/rolling_stop.hpp). The rolling model is --rolling-model, else the table's, else CDT.
int run_rolling_stop(const ContactOptions& options, const MaterialTable& table) {
    const std::string other_name = options.other.empty() ? options.material : options.other;
    RollingStop rolling;
    rolling.sphere = table.material(options.material);
    rolling.floor = table.material(other_name);
    rolling.pair = table.pair(options.material, other_name);
    rolling.radius = 0.5 * quantity("--diameter", options.diameter, Dimension::length);
    rolling.speed = quantity("--speed", options.speed, Dimension::velocity);
    if (options.rolling_friction) {
        rolling.pair.rolling_friction = *options.rolling_friction;
    }
    if (options.friction) {
        rolling.pair.friction_static = *options.friction;
        rolling.pair.friction_kinetic = *options.friction;
    }
    if (!options.rolling_model.empty()) {
        rolling.pair.rolling_model = rolling_model_named(options.rolling_model);
    } else if (rolling.pair.rolling_model == RollingModel::none) {
        rolling.pair.rolling_model = RollingModel::cdt;
    }
    if (!options.dt.empty()) {
        rolling.dt = quantity("--dt", options.dt, Dimension::time);
    }
    const RollingStopResult r = simulate_rolling_stop(rolling);
    nlohmann::json out;
    out["stop_distance_m"] = r.stop_distance_m;
    out["stop_time_s"] = r.stop_time_s;
    out["cdt_stop_distance_m"] = r.cdt_stop_distance_m;
    out["cdt_stop_time_s"] = r.cdt_stop_time_s;
    out["dt_s"] = r.dt_s;
    out["steps"] = r.steps;
    out["energy"] = {{"kinetic_before_j", r.kinetic_energy_before_j},
                     {"kinetic_after_j", r.kinetic_energy_after_j},
                     {"rolling_j", r.rolling_loss_j},
                     {"balance_residual_j", r.energy_residual_j}};
    out["inputs"] = {{"target", "floor"},
                     {"material", {options.material, other_name}},
                     {"radius", rolling.radius},
                     {"speed", rolling.speed},
                     {"rolling_model", name_of(rolling.pair.rolling_model)},
                     {"rolling_friction", rolling.pair.rolling_friction},
                     {"friction", rolling.pair.friction_static},
                     {"friction_kinetic", rolling.pair.friction_kinetic},
                     {"restitution", rolling.pair.restitution},
                     {"materials_file", options.materials_file}};
    const std::filesystem::path dir = options.common.out_dir.empty()
                                          ? std::filesystem::path("results/contact")
                                          : std::filesystem::path(options.common.out_dir);
    write_file_atomically(dir / "contact.json", out.dump(2) + "\n");
    if (!options.common.quiet) {
        fmt::print("{} sphere ({:.4g} mm) rolling on {} at {:.4g} m/s, {} mu_r = {:.4g}\n",
                   options.material, 2e3 * rolling.radius, other_name, rolling.speed,
                   name_of(rolling.pair.rolling_model), rolling.pair.rolling_friction);
        fmt::print("  stops after         {:.5g} m in {:.5g} s (CDT theory {:.5g} m, {:.5g} s)\n",
                   r.stop_distance_m, r.stop_time_s, r.cdt_stop_distance_m, r.cdt_stop_time_s);
        fmt::print("wrote {}\n", (dir / "contact.json").string());
    }
    return 0;
}

int run_contact(const ContactOptions& options) {
    MaterialTable table = load_materials(options.materials_file);
    for (const std::string& assignment : options.common.overrides) {
        apply_override(table, assignment);
    }
    table.validate();
    if (options.target == "floor") {
        return run_rolling_stop(options, table);
    }
    if (options.rolling_friction || !options.rolling_model.empty()) {
        throw InputError("--rolling-friction and --rolling-model are for --target floor");
    }

    const bool wall = options.target == "wall";
    const std::string other_name = options.other.empty() ? options.material : options.other;
    const bool rigid = other_name == "rigid";
    if (rigid && !wall) {
        throw InputError("--other rigid is an infinitely stiff wall: use it with --target wall");
    }
    const Material& material = table.material(options.material);
    const Real radius = 0.5 * quantity("--diameter", options.diameter, Dimension::length);
    if (!(radius > 0.0)) {
        throw InputError("--diameter " + options.diameter + ": expected a diameter > 0");
    }

    BinaryCollision collision;
    collision.body = sphere_body(material, radius);
    Material other_material{"rigid", infinite, infinite, 0.0};
    if (!rigid) {
        other_material = table.material(other_name);
    }
    if (wall) {
        collision.other = rigid ? rigid_wall_body() : wall_body(other_material);
        if (!options.other_diameter.empty()) {
            throw InputError("--other-diameter is for --target sphere");
        }
    } else {
        const Real other_radius =
            options.other_diameter.empty()
                ? radius
                : 0.5 * quantity("--other-diameter", options.other_diameter, Dimension::length);
        if (!(other_radius > 0.0)) {
            throw InputError("--other-diameter " + options.other_diameter +
                             ": expected a diameter > 0");
        }
        collision.other = sphere_body(other_material, other_radius);
    }
    // The pair's table values; a rigid wall takes those of the sphere's material with itself.
    collision.pair = table.pair(options.material, rigid ? options.material : other_name);
    if (options.restitution) {
        if (!(*options.restitution > 0.0 && *options.restitution <= 1.0)) {
            throw InputError(fmt::format("--restitution {}: expected a value > 0 and <= 1",
                                         *options.restitution));
        }
        collision.pair.restitution = *options.restitution;
    }
    if (options.friction) {
        if (!(*options.friction >= 0.0)) {
            throw InputError(
                fmt::format("--friction {}: expected a value >= 0", *options.friction));
        }
        collision.pair.friction_static = *options.friction;
        collision.pair.friction_kinetic = *options.friction;
    }
    collision.speed = quantity("--speed", options.speed, Dimension::velocity);
    if (!(collision.speed > 0.0)) {
        throw InputError("--speed " + options.speed + ": expected a speed of approach > 0");
    }
    collision.angle = angle_radians(options.angle);
    if (!(collision.angle >= 0.0 && collision.angle < 0.5 * pi)) {
        throw InputError("--angle " + options.angle +
                         ": expected an angle from the normal of at least 0 and under 90 degrees");
    }
    collision.spin = quantity("--omega", options.omega, Dimension::angular_velocity);

    const ContactBody& a = collision.body;
    const ContactBody& b = collision.other;
    const Real e_star =
        effective_modulus(a.youngs_modulus, a.poisson_ratio, b.youngs_modulus, b.poisson_ratio);
    const Real r_star = effective_radius(a.radius, b.radius);
    const Real m_star = effective_mass(a.mass, b.mass);
    if (!options.dt.empty()) {
        collision.dt = quantity("--dt", options.dt, Dimension::time);
        // The collision lasts about a Hertz contact time: refuse a step that would take
        // beyond the budget to cross it (sim/case_checks.hpp's WorkBudget).
        const Real contact_s = hertz_contact_time(m_star, r_star, e_star, collision.speed);
        const Real steps = contact_s / collision.dt;
        const Index budget = WorkBudget{}.dem_steps;
        if (collision.dt > 0.0 && steps > static_cast<Real>(budget) && !options.common.force) {
            throw InputError(fmt::format(
                "--dt {}: the contact lasts about {:.3g} s, some {:.3g} steps of {:.3g} s, "
                "beyond the budget of {} steps; --force runs it anyway",
                options.dt, contact_s, steps, collision.dt, budget));
        }
    }

    const BinaryCollisionResult r = simulate_binary_collision(collision);
    nlohmann::json out;
    out["contact_time_s"] = r.contact_time;
    out["max_overlap_m"] = r.max_overlap;
    out["max_normal_force_n"] = r.max_normal_force;
    out["restitution_normal"] = r.restitution_normal;
    out["rebound_speed_m_s"] = r.rebound_speed;
    out["rebound_angle_deg"] = r.rebound_angle * 180.0 / pi;
    out["rebound_omega_rad_s"] = r.rebound_spin;
    out["restitution_tangential"] = number_or_null(r.restitution_tangential);
    out["other_rebound_omega_rad_s"] = r.other_rebound_spin;
    out["dt_s"] = r.dt;
    out["steps"] = r.steps;
    out["hertz_elastic"] = {
        {"contact_time_s", hertz_contact_time(m_star, r_star, e_star, collision.speed)},
        {"max_overlap_m", hertz_max_overlap(m_star, r_star, e_star, collision.speed)},
        {"max_normal_force_n", hertz_max_force(m_star, r_star, e_star, collision.speed)}};
    out["energy"] = {{"kinetic_before_j", r.kinetic_energy_before},
                     {"kinetic_after_j", r.kinetic_energy_after},
                     {"normal_damping_j", r.energy.normal_damping},
                     {"tangential_damping_j", r.energy.tangential_damping},
                     {"friction_j", r.energy.friction},
                     {"tangential_stiffening_j", r.energy.tangential_stiffening},
                     {"separation_j", r.separation_loss}};
    // The two bodies' properties as [sphere, other]; null for an infinite value.
    const std::string other_label = rigid ? "rigid" : other_name;
    out["inputs"] = {{"target", wall ? "wall" : "sphere"},
                     {"material", {options.material, other_label}},
                     {"density",
                      {material.density,
                       wall ? nlohmann::json(nullptr) : number_or_null(other_material.density)}},
                     {"youngs_modulus", {a.youngs_modulus, number_or_null(b.youngs_modulus)}},
                     {"poisson_ratio", {a.poisson_ratio, b.poisson_ratio}},
                     {"radius", {a.radius, number_or_null(b.radius)}},
                     {"mass", {a.mass, number_or_null(b.mass)}},
                     {"effective_modulus", e_star},
                     {"effective_radius", r_star},
                     {"effective_mass", m_star},
                     {"speed", collision.speed},
                     {"angle_deg", collision.angle * 180.0 / pi},
                     {"omega", collision.spin},
                     {"restitution", collision.pair.restitution},
                     {"friction", collision.pair.friction_static},
                     {"friction_kinetic", collision.pair.friction_kinetic},
                     {"materials_file", options.materials_file}};

    const std::filesystem::path dir = options.common.out_dir.empty()
                                          ? std::filesystem::path("results/contact")
                                          : std::filesystem::path(options.common.out_dir);
    write_file_atomically(dir / "contact.json", out.dump(2) + "\n");

    fmt::print(
        "{} sphere ({:.4g} mm) against {} {}: {:.4g} m/s at {:.4g} deg, e = {:.4g}, mu = {:.4g}\n",
        options.material, 2e3 * radius, other_label, wall ? "wall" : "sphere", collision.speed,
        collision.angle * 180.0 / pi, collision.pair.restitution, collision.pair.friction_static);
    fmt::print("  contact time        {:.4g} us ({} steps of {:.3g} ns)\n", r.contact_time * 1e6,
               r.steps, r.dt * 1e9);
    fmt::print("  max overlap         {:.4g} um\n", r.max_overlap * 1e6);
    fmt::print("  max normal force    {:.4g} N\n", r.max_normal_force);
    fmt::print("  restitution         {:.4f} normal, {:.4f} tangential\n", r.restitution_normal,
               r.restitution_tangential);
    fmt::print("  rebound             {:.4g} m/s at {:.4g} deg, spin {:.4g} rad/s\n",
               r.rebound_speed, r.rebound_angle * 180.0 / pi, r.rebound_spin);
    fmt::print("wrote {}\n", (dir / "contact.json").string());
    return 0;
}

}  // namespace

void add_contact_command(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<ContactOptions>();
    CLI::App* command = app.add_subcommand(
        "contact", "A binary collision (sphere-sphere or sphere-wall) with the contact law");
    add_common_options(*command, options->common,
                       set_option | out_option | quiet_option | force_option);
    command->add_option("--materials", options->materials_file, "Material library (TOML)")
        ->capture_default_str();
    command->add_option("--material", options->material, "The sphere's material")->required();
    command->add_option("--target", options->target, "What it strikes")
        ->check(CLI::IsMember({"sphere", "wall", "floor"}))
        ->capture_default_str();
    command->add_option("--other", options->other,
                        "The other body's material, or 'rigid' for an infinitely stiff wall "
                        "(default: the sphere's)");
    command->add_option("--diameter", options->diameter, "The sphere's diameter (m, or '4 mm')")
        ->required();
    command->add_option("--other-diameter", options->other_diameter,
                        "The other sphere's diameter (default: equal)");
    command->add_option("--speed", options->speed, "Speed of approach (m/s)")->required();
    command
        ->add_option("--angle", options->angle,
                     "Angle of the approach velocity from the normal (degrees)")
        ->capture_default_str();
    command
        ->add_option("--omega", options->omega,
                     "Initial spin about the axis normal to the plane of impact (rad/s; "
                     "positive: the rolling sense)")
        ->capture_default_str();
    command->add_option("--restitution", options->restitution,
                        "Coefficient of restitution (default: the pair's)");
    command->add_option("--friction", options->friction,
                        "Friction coefficient, static and kinetic (default: the pair's)");
    command->add_option("--dt", options->dt, "Time step (default: automatic)");
    command
        ->add_option("--rolling-friction", options->rolling_friction,
                     "--target floor: coefficient of rolling friction mu_r (default: the pair's)")
        ->check(CLI::Range(0.0, 1.0));
    command
        ->add_option("--rolling-model", options->rolling_model,
                     "--target floor: none, cdt or epsd2 (default: the table's, else cdt)")
        ->check(CLI::IsMember({"cdt", "epsd2"}));
    command->callback([options, &exit_code] { exit_code = run_contact(*options); });
}

}  // namespace pdamp::app
