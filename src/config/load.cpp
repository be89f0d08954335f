#include "pdamp/config/load.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/input_file.hpp"
#include "table_reader.hpp"
#include "toml_writer.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;
using config::detail::any_value;
using config::detail::Bounds;
using config::detail::KeyLocations;
using config::detail::location_of;
using config::detail::non_negative;
using config::detail::positive;
using config::detail::TableReader;

toml::table parse_toml(std::string_view text, const std::string& source_name) {
    try {
        return toml::parse(text, source_name);
    } catch (const toml::parse_error& error) {
        const SourceLocation where = location_of(error.source(), source_name);
        throw InputError(where.to_string() +
                         ": TOML syntax error: " + std::string(error.description()));
    }
}

std::string read_text(const fs::path& file, const std::string& what) {
    return read_input_file(file, what, max_text_file_bytes);
}

/// A sweep file given where a case is expected: its top-level keys say so.
void refuse_sweep_file(const toml::table& root, const std::string& file) {
    for (const char* key : {"vary", "seeds", "combine", "base"}) {
        if (root.contains(key)) {
            throw InputError(location_of(root.get(key)->source(), file), key,
                             "this is a sweep file (it has '" + std::string(key) +
                                 "'), not a case file: run it with `pdamp sweep " + file + "`");
        }
    }
}

bool is_bare_key(std::string_view part) {
    return !part.empty() && std::all_of(part.begin(), part.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
}

/// Applies one `--set KEY=VALUE` to the parsed file. The value keeps "--set ..." as its source,
/// so errors about it point at the command line.
void apply_override(toml::table& root, const std::string& assignment) {
    const std::string label = "--set " + assignment;
    const auto equals = assignment.find('=');
    if (equals == std::string::npos) {
        throw InputError(label + ": expected KEY=VALUE, e.g. particles.material=copper");
    }
    const std::string key = assignment.substr(0, equals);
    std::string value = assignment.substr(equals + 1);
    std::vector<std::string> parts;
    for (std::size_t start = 0;;) {
        const auto dot = key.find('.', start);
        parts.push_back(key.substr(start, dot - start));
        if (!is_bare_key(parts.back())) {
            throw InputError(label + ": '" + key +
                             "' is not a dotted key (letters, digits, '_' and '-' between dots)");
        }
        if (dot == std::string::npos) {
            break;
        }
        start = dot + 1;
    }

    // VALUE is a TOML value; a bare word that is not one is a string.
    toml::table parsed;
    try {
        parsed = toml::parse("value = " + value, label);
    } catch (const toml::parse_error&) {
        std::string quoted = "\"";
        for (const char c : value) {
            if (c == '"' || c == '\\') {
                quoted += '\\';
            }
            quoted += c;
        }
        parsed = parse_toml("value = " + quoted + "\"", label);
    }

    toml::table* table = &root;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
        toml::node* next = table->get(parts[i]);
        if (!next) {
            table->insert(parts[i], toml::table{});
            next = table->get(parts[i]);
        }
        if (!next->is_table()) {
            throw InputError(label + ": '" + parts[i] + "' is a value, not a table");
        }
        table = next->as_table();
    }
    table->insert_or_assign(parts.back(), std::move(*parsed.get("value")));
}

/// "1 ms", "50 us", "2.3e-07 s": a time as a reader would write it.
std::string format_seconds(Real seconds) {
    char text[32];
    if (seconds >= 1e-3 && seconds < 1.0) {
        std::snprintf(text, sizeof(text), "%.4g ms", seconds * 1e3);
    } else if (seconds >= 1e-6 && seconds < 1e-3) {
        std::snprintf(text, sizeof(text), "%.4g us", seconds * 1e6);
    } else {
        std::snprintf(text, sizeof(text), "%.4g s", seconds);
    }
    return text;
}

toml::table& section(toml::table& resolved, std::string_view name) {
    if (!resolved.contains(name)) {
        resolved.insert(name, toml::table{});
    }
    return *resolved.get(name)->as_table();
}

/// Reads [materials.<name>] and the pair tables of `root` into `table`: the library's own, or a
/// case's overrides of it (a known material's values may be overridden one by one).
void read_material_tables(TableReader& root, const std::string& file, MaterialTable& table,
                          toml::table& resolved, KeyLocations& locations) {
    if (const toml::table* materials = root.table("materials")) {
        for (const auto& [name, node] : *materials) {
            const std::string key = "materials." + std::string(name.str());
            if (!node.is_table()) {
                throw InputError(location_of(node.source(), file), key,
                                 "expected a table of density, youngs_modulus, poisson_ratio");
            }
            if (name.str().find('-') != std::string_view::npos) {
                throw InputError(location_of(name.source(), file), key,
                                 "a material name cannot contain '-' (it joins pair names)");
            }
            const Material* known =
                table.contains(name.str()) ? &table.material(name.str()) : nullptr;
            TableReader reader(node.as_table(), key, file,
                               section(section(resolved, "materials"), name.str()), locations);
            Material material;
            material.name = std::string(name.str());
            material.density =
                reader.quantity("density", Dimension::density, positive(),
                                known ? std::optional(known->density) : std::nullopt);
            material.youngs_modulus =
                reader.quantity("youngs_modulus", Dimension::pressure, positive(),
                                known ? std::optional(known->youngs_modulus) : std::nullopt);
            material.poisson_ratio = reader.quantity(
                "poisson_ratio", Dimension::dimensionless, Bounds{-1.0, true, 0.5, true},
                known ? std::optional(known->poisson_ratio) : std::nullopt);
            reader.finish();
            table.add_material(std::move(material), location_of(node.source(), file));
        }
    }
    using Setter =
        void (MaterialTable::*)(std::string_view, std::string_view, Real, SourceLocation);
    const std::pair<std::string_view, Setter> pair_tables[] = {
        {"restitution", &MaterialTable::set_restitution},
        {"friction_static", &MaterialTable::set_friction_static},
        {"friction_kinetic", &MaterialTable::set_friction_kinetic},
        {"rolling_friction", &MaterialTable::set_rolling_friction},
    };
    if (root.has("rolling_model")) {
        table.set_rolling_model(
            root.choice<RollingModel>("rolling_model", {{"none", RollingModel::none},
                                                        {"cdt", RollingModel::cdt},
                                                        {"epsd2", RollingModel::epsd2}}));
    }
    for (const auto& [table_name, setter] : pair_tables) {
        const toml::table* pairs = root.table(table_name);
        if (!pairs) {
            continue;
        }
        TableReader reader(pairs, std::string(table_name), file, section(resolved, table_name),
                           locations);
        for (const auto& [pair_name, node] : *pairs) {
            const std::string_view name = pair_name.str();
            const auto dash = name.find('-');
            if (dash == std::string_view::npos || dash == 0 || dash + 1 == name.size() ||
                name.find('-', dash + 1) != std::string_view::npos) {
                reader.fail(name,
                            "expected a pair of material names joined by '-', e.g. steel-copper");
            }
            // mu_r is a lever over R*: beyond 1 the torque would exceed the contact's reach.
            const Real upper = table_name == "restitution"        ? 1.0
                               : table_name == "rolling_friction" ? 1.0
                                                                  : 10.0;
            const Real value =
                reader.quantity(name, Dimension::dimensionless,
                                Bounds{0.0, table_name == "restitution", upper, false});
            (table.*setter)(name.substr(0, dash), name.substr(dash + 1), value,
                            location_of(node.source(), file));
        }
    }
}

PlateConfig read_plate(TableReader& reader, const MaterialTable& materials) {
    PlateConfig plate;
    plate.length = reader.quantity("length", Dimension::length, positive());
    plate.width = reader.quantity("width", Dimension::length, positive());
    plate.thickness = reader.quantity("thickness", Dimension::length, positive());
    if (plate.thickness >= std::min(plate.length, plate.width)) {
        reader.fail("thickness", "expected a plate: thickness below the length and the width");
    }
    plate.material = reader.string("material");
    if (!materials.contains(plate.material)) {
        reader.fail("material", "unknown material '" + plate.material + "'");
    }
    plate.model = reader.choice<PlateModelKind>("model",
                                                {{"modal", PlateModelKind::modal},
                                                 {"full", PlateModelKind::full},
                                                 {"rigid", PlateModelKind::rigid},
                                                 {"surrogate", PlateModelKind::surrogate}},
                                                PlateModelKind::modal);
    return plate;
}

MeshConfig read_mesh(TableReader& reader, const fs::path& case_file) {
    MeshConfig mesh;
    mesh.source = reader.choice<MeshSource>(
        "source", {{"structured", MeshSource::structured}, {"gmsh", MeshSource::gmsh}},
        MeshSource::structured);
    if (mesh.source == MeshSource::gmsh) {
        const std::string file = reader.string("file");
        mesh.file = fs::path(file).is_absolute() ? fs::path(file) : case_file.parent_path() / file;
        try {
            check_input_file(mesh.file, "mesh file", max_data_file_bytes);
        } catch (const InputError& error) {
            reader.fail("file", error.what());
        }
    } else {
        // The default mesh: see configs/plate_bare.toml for its convergence.
        mesh.nx = reader.integer("nx", 1, 2000, 24);
        mesh.ny = reader.integer("ny", 1, 2000, 24);
        mesh.nz = reader.integer("nz", 1, 100, 2);
        const Bounds grading{0.0, false, 1.0, true};
        mesh.edge_grading = reader.quantity("edge_grading", Dimension::dimensionless, grading, 0.7);
        mesh.centre_grading =
            reader.quantity("centre_grading", Dimension::dimensionless, grading, 0.0);
        if (reader.has("conform_to_container")) {
            mesh.conform_to_container = reader.boolean("conform_to_container", false);
        }
    }
    return mesh;
}

DampingConfig read_damping(TableReader& reader, int mode_count) {
    DampingConfig damping;
    const bool rayleigh = reader.has("alpha") || reader.has("beta");
    const bool ratios = reader.has("zeta") || reader.has("zeta_modes");
    if (rayleigh && ratios) {
        reader.fail(reader.has("zeta") ? "zeta" : "zeta_modes",
                    "give either alpha and beta, or zeta and zeta_modes, not both");
    }
    if (ratios) {
        const auto zeta = reader.optional_quantity_array("zeta", Dimension::dimensionless,
                                                         Bounds{0.0, false, 1.0, true}, 2);
        if (!zeta) {
            reader.fail("zeta", "missing; expected two damping ratios, e.g. zeta = [0.02, 0.02]");
        }
        damping.zeta = std::array<Real, 2>{(*zeta)[0], (*zeta)[1]};
        const auto modes = reader.optional_integer_array("zeta_modes", 1, mode_count, 2);
        if (modes) {
            damping.zeta_modes = {(*modes)[0], (*modes)[1]};
        } else {
            reader.optional_integer_array("zeta_modes", 1, mode_count, 2);
        }
        if (damping.zeta_modes[0] == damping.zeta_modes[1]) {
            reader.fail("zeta_modes", "expected two different modes");
        }
    } else {
        damping.alpha = reader.quantity("alpha", Dimension::frequency, non_negative(), 0.0);
        damping.beta = reader.quantity("beta", Dimension::time, non_negative(), 0.0);
    }
    // The damping law (plate/plate_damping.hpp). Rayleigh's keys above are read and checked
    // whatever the model, used by "rayleigh" alone: a case file keeps them when a study sets
    // the model to "modal", as modes.ritz_blocks is kept for another enrichment.
    damping.model = reader.choice<DampingModel>(
        "model", {{"rayleigh", DampingModel::rayleigh}, {"modal", DampingModel::modal}},
        DampingModel::rayleigh);
    if (damping.model == DampingModel::modal && !reader.has("zeta_all")) {
        reader.fail("zeta_all",
                    "missing; damping.model = \"modal\" takes one damping ratio for every "
                    "vector of the basis, e.g. zeta_all = 0.015");
    }
    damping.zeta_all =
        reader.quantity("zeta_all", Dimension::dimensionless, Bounds{0.0, false, 1.0, true}, 0.0);
    return damping;
}

ContainerConfig read_container(TableReader& reader, const PlateConfig& plate,
                               const MeshConfig& mesh, const MaterialTable& materials) {
    ContainerConfig container;
    container.shape = reader.choice<ContainerShape>(
        "shape", {{"box", ContainerShape::box}, {"cylinder", ContainerShape::cylinder}});
    const auto refuse = [&](std::string_view key, const char* shape) {
        if (reader.has(key)) {
            reader.fail(key, std::string("not used by a ") + shape + " container");
        }
    };
    container.wall_thickness =
        reader.quantity("wall_thickness", Dimension::length, positive(), 2e-3);
    Real footprint_x = 0.0;
    Real footprint_y = 0.0;
    if (container.shape == ContainerShape::box) {
        refuse("inner_diameter", "box");
        container.inner_length = reader.quantity("inner_length", Dimension::length, positive());
        container.inner_width = reader.quantity("inner_width", Dimension::length, positive());
        footprint_x = container.inner_length + 2.0 * container.wall_thickness;
        footprint_y = container.inner_width + 2.0 * container.wall_thickness;
    } else {
        refuse("inner_length", "cylinder");
        refuse("inner_width", "cylinder");
        container.inner_diameter = reader.quantity("inner_diameter", Dimension::length, positive());
        footprint_x = footprint_y = container.inner_diameter + 2.0 * container.wall_thickness;
    }
    if (footprint_x >= plate.length || footprint_y >= plate.width) {
        reader.fail(
            container.shape == ContainerShape::box ? "inner_length" : "inner_diameter",
            "the container's footprint (inner size plus two walls) must lie within the plate");
    }
    container.inner_height = reader.quantity("inner_height", Dimension::length, positive());
    container.wall_material = reader.string("wall_material", "steel");
    if (!materials.contains(container.wall_material)) {
        reader.fail("wall_material", "unknown material '" + container.wall_material + "'");
    }
    container.mass = reader.quantity("mass", Dimension::mass, non_negative());
    container.attachment =
        reader.choice<ContainerAttachment>("attachment",
                                           {{"distributed", ContainerAttachment::distributed},
                                            {"rigid", ContainerAttachment::rigid},
                                            {"meshed", ContainerAttachment::meshed}},
                                           ContainerAttachment::distributed);
    if (container.attachment == ContainerAttachment::meshed &&
        (container.shape != ContainerShape::box || mesh.source != MeshSource::structured)) {
        reader.fail("attachment",
                    "\"meshed\" meshes a box container with a structured plate mesh; use "
                    "\"rigid\" or \"distributed\" for a cylinder or a Gmsh plate");
    }
    return container;
}

ParticlesConfig read_particles(TableReader& reader, const std::optional<ContainerConfig>& container,
                               const MaterialTable& materials) {
    ParticlesConfig particles;
    if (reader.has("mass_ratio") && reader.has("count")) {
        reader.fail("count", "give either mass_ratio or count, not both");
    }
    particles.mass_ratio = reader.optional_quantity("mass_ratio", Dimension::dimensionless,
                                                    Bounds{0.0, false, 1.0, true});
    particles.count = reader.optional_integer("count", 0, 10'000'000);
    if (!particles.mass_ratio && !particles.count) {
        if (reader.present()) {
            reader.fail("mass_ratio",
                        "missing; expected mass_ratio (lambda, e.g. \"14.6 %\") or count");
        }
        particles.count = reader.integer("count", 0, 0, 0);  // no [particles]: no particles
    }
    // An empty bed (count or lambda zero) may still name its particles, for a sweep to vary.
    const bool empty = particles.empty();
    particles.material =
        reader.string("material", empty ? std::optional<std::string>("") : std::nullopt);
    if (!(empty && particles.material.empty()) && !materials.contains(particles.material)) {
        reader.fail("material", "unknown material '" + particles.material + "'");
    }
    particles.diameter =
        reader.quantity("diameter", Dimension::length, empty ? non_negative() : positive(),
                        empty ? std::optional<Real>(0.0) : std::nullopt);
    particles.seed = static_cast<std::uint64_t>(reader.integer("seed", 0, 2'147'483'647, 1));
    if (empty) {
        return particles;
    }
    if (!container) {
        reader.fail(particles.count ? "count" : "mass_ratio",
                    "particles need a container: add a [container] table");
    }
    const Real smallest_cavity_size = std::min(
        container->inner_height, container->shape == ContainerShape::box
                                     ? std::min(container->inner_length, container->inner_width)
                                     : container->inner_diameter);
    if (particles.diameter >= smallest_cavity_size) {
        reader.fail("diameter", "the particles must be smaller than the container's cavity");
    }
    // Whether they fit the cavity is sim/case_checks.hpp's to say, by the lattice the bed is
    // filled on: one rule for `pdamp check` and the run.
    return particles;
}

ImpactorConfig read_impactor(TableReader& reader, const PlateConfig& plate,
                             const MaterialTable& materials) {
    ImpactorConfig impactor;
    impactor.enabled = reader.boolean("enabled", reader.present());
    // A disabled (or absent) ball keeps its keys (a sweep may switch it on), checked the same
    // way; absent ones take the study's ball.
    const auto required = [&](Real fallback) {
        return impactor.enabled ? std::nullopt : std::optional<Real>(fallback);
    };
    impactor.material = reader.string("material", "steel");
    if (!materials.contains(impactor.material)) {
        reader.fail("material", "unknown material '" + impactor.material + "'");
    }
    impactor.diameter =
        reader.quantity("diameter", Dimension::length, positive(), required(0.0127));
    impactor.drop_height =
        reader.quantity("drop_height", Dimension::length, positive(), required(1.0));
    impactor.x = reader.quantity("x", Dimension::length,
                                 Bounds{-plate.length / 2, true, plate.length / 2, true}, 0.0);
    impactor.y = reader.quantity("y", Dimension::length,
                                 Bounds{-plate.width / 2, true, plate.width / 2, true}, 0.0);
    return impactor;
}

TimeConfig read_time(TableReader& reader) {
    TimeConfig time;
    time.duration = reader.quantity("duration", Dimension::time, positive());
    time.dt = reader.quantity("dt", Dimension::time, non_negative(), 0.0);
    time.output_interval = reader.quantity("output_interval", Dimension::time,
                                           Bounds{0.0, true, time.duration, false}, 5e-5);
    // A DEM step is of the order of 0.1 us and an output interval of 10 us or more: a step
    // longer than the interval is the step at fault far more often than the interval.
    if (time.dt > 0.0 && time.output_interval < time.dt) {
        reader.fail("dt", "a step of " + format_seconds(time.dt) +
                              " is longer than the output interval (time.output_interval = " +
                              format_seconds(time.output_interval) +
                              "); expected a step at most the interval (DEM steps are of the "
                              "order of 0.1 us; 0: automatic)");
    }
    time.settle_time = reader.quantity("settle_time", Dimension::time, non_negative(), 0.3);
    time.max_contact_speed =
        reader.quantity("max_contact_speed", Dimension::velocity, non_negative(), 0.0);
    time.full_dt = reader.quantity("full_dt", Dimension::time, positive(), 5e-6);
    time.full_impact_dt = reader.quantity("full_impact_dt", Dimension::time, non_negative(), 5e-6);
    time.modal_dt = reader.quantity("modal_dt", Dimension::time, non_negative(), 2e-6);
    return time;
}

/// [shake]: read whatever the command, so a case file may keep its shaker for `pdamp shake`.
ShakeConfig read_shake(TableReader& reader, std::uint64_t particle_seed) {
    ShakeConfig shake;
    shake.direction = reader.choice<ShakeDirection>(
        "direction", {{"x", ShakeDirection::x}, {"y", ShakeDirection::y}, {"z", ShakeDirection::z}},
        ShakeDirection::z);
    // Absent: f1 of the case's basis, known only once it is computed (sim/shake_run.hpp).
    if (auto f = reader.optional_quantity_array("frequency", Dimension::frequency, positive(), 0)) {
        shake.frequency_hz = std::move(*f);
    }
    shake.acceleration = reader.quantity_list("acceleration", Dimension::dimensionless, positive(),
                                              {0.5, 1.0, 1.5, 2.0, 3.0, 5.0, 8.0, 12.0});
    // A thrown monolayer of the study's damper takes some 15 cycles to forget how it started.
    shake.cycles = reader.integer("cycles", 1, 100'000, 30);
    shake.discard_cycles = reader.integer("discard_cycles", 0, 100'000, 20);
    // Three beds by default, from the case's own seed on.
    constexpr int largest_seed = 2'147'483'647;
    const int first = static_cast<int>(std::min<std::uint64_t>(particle_seed, largest_seed - 2));
    const std::vector<int> seeds =
        reader.integer_list("seeds", 0, largest_seed, {first, first + 1, first + 2});
    for (const int seed : seeds) {
        if (std::count(seeds.begin(), seeds.end(), seed) > 1) {
            reader.fail("seeds", "seed " + std::to_string(seed) + " is repeated");
        }
        shake.seeds.push_back(static_cast<std::uint64_t>(seed));
    }
    return shake;
}

/// The pairs a case puts in contact must all have their properties.
void check_pairs(const CaseConfig& config) {
    std::vector<std::pair<std::string, std::string>> pairs;
    if (!config.particles.empty()) {
        pairs.emplace_back(config.particles.material, config.particles.material);
        pairs.emplace_back(config.particles.material, config.container->wall_material);
    }
    if (config.impactor.enabled) {
        pairs.emplace_back(config.impactor.material, config.plate.material);
    }
    for (const auto& [a, b] : pairs) {
        try {
            (void)config.materials.pair(a, b);
        } catch (const InputError& error) {
            throw InputError(config.source_file.string() + ": " + error.what());
        }
    }
}

CaseConfig read_case(toml::table root, const fs::path& source,
                     const std::vector<std::string>& overrides) {
    refuse_sweep_file(root, source.string());
    for (const std::string& assignment : overrides) {
        apply_override(root, assignment);
    }
    CaseConfig config;
    config.source_file = source;
    const std::string file = source.string();
    toml::table resolved;
    KeyLocations& locations = config.key_locations;

    TableReader top(&root, "", file, resolved, locations);
    config.description = top.string("description", "");
    const std::string materials_name = top.string("materials_file", "materials.toml");
    // "": no library, the case's own tables hold every material (a results folder's case.toml).
    if (!materials_name.empty()) {
        const fs::path materials_file = fs::path(materials_name).is_absolute()
                                            ? fs::path(materials_name)
                                            : source.parent_path() / materials_name;
        try {
            check_input_file(materials_file, "materials file", max_text_file_bytes);
        } catch (const InputError& error) {
            top.fail("materials_file", std::string(error.what()) +
                                           " (materials_file names it, relative to the case file)");
        }
        config.materials = load_materials(materials_file);
    }
    read_material_tables(top, file, config.materials, resolved, locations);
    config.materials.validate();

    const auto reader_for = [&](std::string_view name) {
        return TableReader(top.table(name), std::string(name), file, section(resolved, name),
                           locations);
    };
    TableReader plate = reader_for("plate");
    config.plate = read_plate(plate, config.materials);
    plate.finish();

    TableReader mesh = reader_for("mesh");
    config.mesh = read_mesh(mesh, source);
    mesh.finish();

    TableReader modes = reader_for("modes");
    // The defaults: 15 eigenmodes and 7 load-dependent Ritz blocks (30 vectors with a
    // container), from the basis study (validation/basis_study.py, configs/default.toml).
    config.modes.count = modes.integer("count", 1, 5000, 15);
    config.modes.shift = modes.optional_quantity("shift", Dimension::dimensionless, any_value());
    config.modes.enrichment = modes.choice<ModeEnrichment>(
        "enrichment",
        {{"none", ModeEnrichment::none},
         {"residual_flexibility", ModeEnrichment::residual_flexibility},
         {"ritz", ModeEnrichment::ritz}},
        ModeEnrichment::ritz);
    // Read (and checked) whatever the enrichment, used by "ritz" alone: a case file may keep
    // its ritz_blocks when a study sets the enrichment to something else.
    config.modes.ritz_blocks = modes.integer("ritz_blocks", 1, 20, 7);
    // The impact's residual band (modal/impact_residual.hpp): on by default; its window must
    // outlast a contact, which the run checks.
    config.modes.impact_residual = modes.boolean("impact_residual", true);
    config.modes.impact_modes = modes.integer("impact_modes", 0, 400, 40);
    config.modes.impact_residual_window = modes.quantity("impact_residual_window", Dimension::time,
                                                         Bounds{0.0, false, 0.05, true}, 300e-6);
    modes.finish();

    TableReader damping = reader_for("damping");
    config.damping = read_damping(damping, config.modes.count);
    damping.finish();

    const toml::table* container_table = top.table("container");
    if (container_table) {
        TableReader container(container_table, "container", file, section(resolved, "container"),
                              locations);
        config.container = read_container(container, config.plate, config.mesh, config.materials);
        container.finish();
    }

    TableReader particles = reader_for("particles");
    config.particles = read_particles(particles, config.container, config.materials);
    particles.finish();

    TableReader impactor = reader_for("impactor");
    config.impactor = read_impactor(impactor, config.plate, config.materials);
    impactor.finish();

    TableReader time = reader_for("time");
    config.time = read_time(time);
    time.finish();

    TableReader output = reader_for("output");
    config.output.vtk_interval =
        output.quantity("vtk_interval", Dimension::time, non_negative(), 0.0);
    output.finish();

    TableReader shake = reader_for("shake");
    config.shake = read_shake(shake, config.particles.seed);
    shake.finish();

    top.finish();
    check_pairs(config);

    config.resolved_toml = config::detail::to_toml_text(resolved);
    return config;
}

}  // namespace

SourceLocation CaseConfig::location_of(const std::string& dotted_key) const {
    const auto found = key_locations.find(dotted_key);
    return found != key_locations.end() ? found->second
                                        : SourceLocation{source_file.string(), 0, 0};
}

MaterialTable load_materials(const fs::path& file) {
    const std::string name = file.string();
    toml::table root = parse_toml(read_text(file, "materials file"), name);
    toml::table resolved;
    KeyLocations locations;
    TableReader top(&root, "", name, resolved, locations);
    (void)top.string("description", "");
    MaterialTable table;
    read_material_tables(top, name, table, resolved, locations);
    top.finish();
    table.validate();
    return table;
}

CaseConfig load_case(const fs::path& file, const std::vector<std::string>& overrides) {
    const std::string name = file.string();
    return read_case(parse_toml(read_text(file, "case file"), name), file, overrides);
}

CaseConfig parse_case(std::string_view text, const fs::path& source_name,
                      const std::vector<std::string>& overrides) {
    return read_case(parse_toml(text, source_name.string()), source_name, overrides);
}

}  // namespace pdamp
