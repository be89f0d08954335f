#include "pdamp/study/sweep_config.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "pdamp/config/load.hpp"
#include "pdamp/config/toml_value.hpp"
#include "pdamp/core/input_file.hpp"
#include "pdamp/core/units.hpp"
#include "pdamp/study/sweep_design.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

SourceLocation location_of(const toml::node& node, const fs::path& file) {
    const toml::source_region& region = node.source();
    return {file.string(), static_cast<int>(region.begin.line),
            static_cast<int>(region.begin.column)};
}

/// Calls `visit(key, node)` for every value of a table whose dotted keys may be written as
/// nested tables or as one quoted key: `[vary] "time.duration" = ...` or `[vary.time]`.
void for_each_dotted(const toml::table& table, const std::string& prefix,
                     const std::function<void(const std::string&, const toml::node&)>& visit) {
    for (const auto& [name, node] : table) {
        const std::string key =
            prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
        if (const auto* sub = node.as_table()) {
            for_each_dotted(*sub, key, visit);
        } else {
            visit(key, node);
        }
    }
}

/// Reads the lists of [vary].
void read_axes(const toml::table& table, const fs::path& file, std::vector<SweepAxis>& axes) {
    for_each_dotted(table, "", [&](const std::string& key, const toml::node& node) {
        const SourceLocation where = location_of(node, file);
        const auto* list = node.as_array();
        if (!list) {
            throw InputError(where, "vary." + key,
                             "expected a list of values, e.g. [0.05, 0.10] or [\"box\", "
                             "\"cylinder\"]");
        }
        if (list->empty()) {
            throw InputError(where, "vary." + key, "empty list: give at least one value");
        }
        SweepAxis axis{key, {}, where};
        for (const toml::node& element : *list) {
            const std::optional<std::string> text = toml_value_text(element);
            if (!text) {
                throw InputError(location_of(element, file), "vary." + key,
                                 "a value must be a number, a string, a boolean or a list of them");
            }
            const auto* s = element.as_string();
            axis.values.push_back({*text, s ? s->get() : *text});
        }
        if (key == "base" && std::any_of(axis.values.begin(), axis.values.end(),
                                         [](const SweepValue& v) { return v.toml[0] != '"'; })) {
            throw InputError(where, "vary.base", "expected a list of case files (strings)");
        }
        axes.push_back(std::move(axis));
    });
}

const SweepAxis* base_axis(const SweepConfig& sweep) {
    for (const SweepAxis& axis : sweep.axes) {
        if (axis.key == "base") {
            return &axis;
        }
    }
    return nullptr;
}

fs::path resolve(const SweepConfig& sweep, const std::string& path) {
    const fs::path p(path);
    return p.is_absolute() ? p : sweep.file.parent_path() / p;
}

std::string key_of(const std::string& assignment) {
    return assignment.substr(0, assignment.find('='));
}

/// [set]: values every case takes, as `--set key=VALUE` (dotted keys as tables or quoted).
void read_settings(const toml::node& node, const fs::path& file, SweepConfig& sweep) {
    const auto* table = node.as_table();
    if (!table) {
        throw InputError(location_of(node, file), "set",
                         "expected a table of values: [set] \"time.duration\" = \"0.3 s\"");
    }
    for_each_dotted(*table, "", [&](const std::string& key, const toml::node& value) {
        const std::optional<std::string> text = toml_value_text(value);
        if (!text) {
            throw InputError(location_of(value, file), "set." + key,
                             "a value must be a number, a string, a boolean or a list");
        }
        sweep.settings.push_back(key + "=" + *text);
        sweep.settings_locations.push_back(location_of(value, file));
    });
}

/// One [ranges] entry: two numbers, or two strings of a number and one unit.
SweepRange read_range(const std::string& key, const toml::node& node, const fs::path& file) {
    SweepRange range;
    range.key = key;
    range.location = location_of(node, file);
    const std::string expected =
        "expected [low, high]: two numbers, or two strings with the same unit "
        "([\"40 g\", \"80 g\"]), low < high";
    const auto* list = node.as_array();
    if (!list || list->size() != 2) {
        throw InputError(range.location, "ranges." + key, expected);
    }
    std::string units[2];
    Real ends[2] = {0.0, 0.0};
    for (std::size_t k = 0; k < 2; ++k) {
        const toml::node& end = *list->get(k);
        if (const std::optional<double> number = end.value<double>(); number && !end.is_string()) {
            ends[k] = *number;
        } else if (const auto* text = end.as_string()) {
            const std::string value = text->get();
            std::size_t used = 0;
            try {
                ends[k] = std::stod(value, &used);
            } catch (const std::exception&) {
                throw InputError(location_of(end, file), "ranges." + key, expected);
            }
            const std::size_t unit = value.find_first_not_of(' ', used);
            units[k] = unit == std::string::npos ? "" : value.substr(unit);
        } else {
            throw InputError(location_of(end, file), "ranges." + key, expected);
        }
    }
    if (units[0] != units[1] || !(ends[0] < ends[1]) || !std::isfinite(ends[0]) ||
        !std::isfinite(ends[1])) {
        throw InputError(range.location, "ranges." + key, expected);
    }
    range.low = ends[0];
    range.high = ends[1];
    range.unit = units[0];
    return range;
}

/// combine = "lhs" or "morris", its counts and [ranges], into sweep.design with its axes.
void read_design(const std::map<std::string, const toml::node*>& keys,
                 const SourceLocation& combine_location, const fs::path& file, SweepConfig& sweep) {
    const bool designed =
        sweep.combine == SweepCombine::lhs || sweep.combine == SweepCombine::morris;
    if (!designed) {
        if (!keys.empty()) {
            const auto& [key, node] = *keys.begin();
            throw InputError(location_of(*node, file), key,
                             "goes with a design over ranges: combine = \"lhs\" or \"morris\"");
        }
        return;
    }
    const auto ranges = keys.find("ranges");
    if (ranges == keys.end() || !ranges->second->as_table() ||
        ranges->second->as_table()->empty()) {
        throw InputError(combine_location, "ranges",
                         "a design needs a [ranges] table of inputs: \"container.mass\" = "
                         "[\"40 g\", \"80 g\"]");
    }
    const auto count = [&](const char* key, int lowest, std::optional<int> otherwise) {
        const auto found = keys.find(key);
        if (found == keys.end()) {
            if (!otherwise) {
                throw InputError(combine_location, key,
                                 fmt::format("missing: combine = \"{}\" needs {} (at least {})",
                                             sweep.combine == SweepCombine::lhs ? "lhs" : "morris",
                                             key, lowest));
            }
            return *otherwise;
        }
        const auto* value = found->second->as_integer();
        if (!value || value->get() < lowest || value->get() > 100000) {
            throw InputError(location_of(*found->second, file), key,
                             fmt::format("expected a whole number from {} to 100000", lowest));
        }
        return static_cast<int>(value->get());
    };
    SweepDesign design;
    const auto seed = keys.find("design_seed");
    if (seed != keys.end()) {
        const auto* value = seed->second->as_integer();
        if (!value || value->get() < 0) {
            throw InputError(location_of(*seed->second, file), "design_seed",
                             "expected a non-negative integer");
        }
        design.seed = static_cast<std::uint64_t>(value->get());
    }
    for_each_dotted(*ranges->second->as_table(), "",
                    [&](const std::string& key, const toml::node& node) {
                        design.ranges.push_back(read_range(key, node, file));
                    });
    std::sort(design.ranges.begin(), design.ranges.end(),
              [](const SweepRange& a, const SweepRange& b) {
                  return std::pair(a.location.line, a.location.column) <
                         std::pair(b.location.line, b.location.column);
              });
    const int inputs = static_cast<int>(design.ranges.size());
    std::vector<std::vector<Real>> unit_points;
    if (sweep.combine == SweepCombine::lhs) {
        if (keys.count("trajectories") || keys.count("levels")) {
            throw InputError(combine_location, "trajectories",
                             "trajectories and levels go with combine = \"morris\"");
        }
        design.samples = count("samples", 2, std::nullopt);
        unit_points = latin_hypercube(inputs, design.samples, design.seed);
    } else {
        if (keys.count("samples")) {
            throw InputError(location_of(*keys.at("samples"), file), "samples",
                             "samples goes with combine = \"lhs\"; a Morris design takes "
                             "trajectories (and levels)");
        }
        design.trajectories = count("trajectories", 1, std::nullopt);
        design.levels = count("levels", 2, 4);
        if (design.levels % 2 != 0) {
            throw InputError(location_of(*keys.at("levels"), file), "levels",
                             "a Morris grid needs an even number of levels (4 is usual)");
        }
        unit_points =
            morris_trajectories(inputs, design.trajectories, design.levels, design.seed).points;
    }
    for (std::size_t k = 0; k < design.ranges.size(); ++k) {
        const SweepRange& range = design.ranges[k];
        SweepAxis axis{range.key, {}, range.location};
        for (const std::vector<Real>& point : unit_points) {
            axis.values.push_back(range.value_at(point[k]));
        }
        design.axes.push_back(std::move(axis));
    }
    sweep.design = std::move(design);
}

/// target_ci, min_seeds and max_seeds into sweep.precision, and the seed sequence they draw
/// from into sweep.seeds.
void read_precision(const std::map<std::string, const toml::node*>& keys, const fs::path& file,
                    SweepConfig& sweep) {
    if (keys.empty()) {
        return;
    }
    const auto target = keys.find("target_ci");
    if (target == keys.end()) {
        const auto& [key, node] = *keys.begin();
        throw InputError(location_of(*node, file), key,
                         "min_seeds and max_seeds go with a precision target: target_ci = "
                         "\"5 %\" (the half-width of the 95 % confidence interval of zeta_eq "
                         "over its mean)");
    }
    PrecisionTarget precision;
    precision.location = location_of(*target->second, file);
    const std::string expected =
        "expected the relative half-width of the 95 % confidence interval of the mean "
        "equivalent damping ratio, a fraction in (0, 1) or a percentage: \"5 %\" or 0.05";
    try {
        if (const auto* text = target->second->as_string()) {
            precision.relative_half_width = parse_quantity(text->get(), Dimension::dimensionless);
        } else if (const std::optional<double> number = target->second->value<double>()) {
            precision.relative_half_width = *number;
        } else {
            throw InputError(precision.location, "target_ci", expected);
        }
    } catch (const std::invalid_argument&) {
        throw InputError(precision.location, "target_ci", expected);
    }
    if (!(precision.relative_half_width > 0.0 && precision.relative_half_width < 1.0)) {
        throw InputError(precision.location, "target_ci", expected);
    }
    const auto count = [&](const char* key, int lowest) -> std::optional<int> {
        const auto found = keys.find(key);
        if (found == keys.end()) {
            return std::nullopt;
        }
        const auto* value = found->second->as_integer();
        if (!value || value->get() < lowest || value->get() > 100000) {
            throw InputError(
                location_of(*found->second, file), key,
                fmt::format("expected a whole number of seeds from {} to 100000", lowest));
        }
        return static_cast<int>(value->get());
    };
    precision.min_seeds = count("min_seeds", 2).value_or(3);
    const std::optional<int> max_seeds = count("max_seeds", 2);
    const SourceLocation max_location =
        keys.count("max_seeds") ? location_of(*keys.at("max_seeds"), file) : precision.location;
    if (!max_seeds && sweep.seeds.empty()) {
        throw InputError(precision.location, "max_seeds",
                         "missing: a precision target needs the most seeds a point may take "
                         "(max_seeds = 20), or a list of seeds to draw from");
    }
    precision.max_seeds = max_seeds.value_or(static_cast<int>(sweep.seeds.size()));
    if (!sweep.seeds.empty() && precision.max_seeds > static_cast<int>(sweep.seeds.size())) {
        throw InputError(
            max_location, "max_seeds",
            fmt::format("{} seeds asked for, but the seeds list (line {}) has {}",
                        precision.max_seeds, sweep.seeds_location.line, sweep.seeds.size()));
    }
    if (precision.min_seeds > precision.max_seeds) {
        throw InputError(max_location, "max_seeds",
                         fmt::format("max_seeds = {} is below min_seeds = {}", precision.max_seeds,
                                     precision.min_seeds));
    }
    if (sweep.seeds.empty()) {
        for (int k = 1; k <= precision.max_seeds; ++k) {
            sweep.seeds.push_back(static_cast<std::uint64_t>(k));
        }
    } else {
        sweep.seeds.resize(static_cast<std::size_t>(precision.max_seeds));
    }
    sweep.precision = precision;
}

/// An axis and the index of its value in a case.
using AxisPick = std::pair<const SweepAxis*, std::size_t>;

/// The value of every axis at point `point`, in column order: the design's point (slowest),
/// then the [vary] combination, its first axis slowest (mixed radix), or zipped.
std::vector<AxisPick> picks_of(const SweepConfig& sweep, int point) {
    std::size_t combinations = 1;
    for (const SweepAxis& axis : sweep.axes) {
        combinations = sweep.combine == SweepCombine::zip ? axis.values.size()
                                                          : combinations * axis.values.size();
    }
    const std::size_t design_point = static_cast<std::size_t>(point) / combinations;
    std::size_t combination = static_cast<std::size_t>(point) % combinations;
    std::vector<AxisPick> picks;
    if (sweep.design) {
        for (const SweepAxis& axis : sweep.design->axes) {
            picks.emplace_back(&axis, design_point);
        }
    }
    std::vector<std::size_t> vary(sweep.axes.size());
    for (std::size_t a = sweep.axes.size(); a-- > 0;) {
        const std::size_t size = sweep.axes[a].values.size();
        vary[a] = sweep.combine == SweepCombine::zip ? combination : combination % size;
        if (sweep.combine != SweepCombine::zip) {
            combination /= size;
        }
    }
    for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
        picks.emplace_back(&sweep.axes[a], vary[a]);
    }
    return picks;
}

}  // namespace

std::string_view to_string(SweepCombine combine) {
    switch (combine) {
        case SweepCombine::grid:
            return "grid";
        case SweepCombine::zip:
            return "zip";
        case SweepCombine::lhs:
            return "lhs";
        case SweepCombine::morris:
            return "morris";
    }
    return "grid";
}

SweepValue SweepRange::value_at(Real u) const {
    const Real value = u >= 1.0 ? high : low + u * (high - low);
    const std::string number = fmt::format("{}", value);
    if (unit.empty()) {
        // A real that reads back as one: "1.0", not "1", which TOML reads as an integer.
        const bool integral = number.find_first_of(".eEn") == std::string::npos;
        return {integral ? number + ".0" : number, number};
    }
    const std::string text = number + " " + unit;
    return {"\"" + text + "\"", text};
}

int SweepDesign::point_count() const {
    return axes.empty() ? 0 : static_cast<int>(axes.front().values.size());
}

SweepConfig load_sweep(const fs::path& file) {
    return parse_sweep(read_input_file(file, "sweep file", max_text_file_bytes), file);
}

SweepConfig parse_sweep(std::string_view text, const fs::path& file) {
    toml::table root;
    try {
        root = toml::parse(text, file.string());
    } catch (const toml::parse_error& error) {
        const auto& begin = error.source().begin;
        if (begin.line == 0) {
            throw InputError("cannot read sweep file '" + file.string() +
                             "': " + std::string(error.description()));
        }
        throw InputError(SourceLocation{file.string(), static_cast<int>(begin.line),
                                        static_cast<int>(begin.column)}
                             .to_string() +
                         ": TOML syntax error: " + std::string(error.description()));
    }
    SweepConfig sweep;
    sweep.file = file;
    const SourceLocation whole{file.string(), 0, 0};
    const auto string_of = [&](const toml::node& node, const std::string& key) {
        const auto* s = node.as_string();
        if (!s) {
            throw InputError(location_of(node, file), key, "expected a string");
        }
        return s->get();
    };

    const toml::node* base = nullptr;
    SourceLocation combine_location = whole;
    std::map<std::string, const toml::node*> precision_keys, design_keys;
    for (const auto& [name, node] : root) {
        const std::string key(name.str());
        if (key == "description") {
            sweep.description = string_of(node, key);
        } else if (key == "base") {
            base = &node;
        } else if (key == "combine") {
            const std::string combine = string_of(node, key);
            static const std::map<std::string, SweepCombine> kinds = {
                {"grid", SweepCombine::grid},
                {"zip", SweepCombine::zip},
                {"lhs", SweepCombine::lhs},
                {"morris", SweepCombine::morris}};
            const auto kind = kinds.find(combine);
            if (kind == kinds.end()) {
                throw InputError(location_of(node, file), key,
                                 "expected \"grid\" (every combination), \"zip\" (the i-th "
                                 "value of every list together), \"lhs\" (a Latin hypercube "
                                 "over [ranges]) or \"morris\" (Morris trajectories over "
                                 "[ranges]), not \"" +
                                     combine + "\"");
            }
            sweep.combine = kind->second;
            combine_location = location_of(node, file);
        } else if (key == "seeds") {
            sweep.seeds_location = location_of(node, file);
            const auto* list = node.as_array();
            if (!list || list->empty()) {
                throw InputError(sweep.seeds_location, key,
                                 "expected a non-empty list of seeds, e.g. [1, 2, 3]");
            }
            std::set<std::uint64_t> seen;
            for (const toml::node& element : *list) {
                const auto* seed = element.as_integer();
                if (!seed || seed->get() < 0) {
                    throw InputError(location_of(element, file), key,
                                     "a seed is a non-negative integer");
                }
                const auto value = static_cast<std::uint64_t>(seed->get());
                if (!seen.insert(value).second) {
                    throw InputError(location_of(element, file), key,
                                     "seed " + std::to_string(value) +
                                         " is listed twice (its cases would be identical)");
                }
                sweep.seeds.push_back(value);
            }
        } else if (key == "target_ci" || key == "min_seeds" || key == "max_seeds") {
            precision_keys[key] = &node;
        } else if (key == "samples" || key == "trajectories" || key == "levels" ||
                   key == "design_seed" || key == "ranges") {
            design_keys[key] = &node;
        } else if (key == "set") {
            read_settings(node, file, sweep);
        } else if (key == "vary") {
            const auto* vary = node.as_table();
            if (!vary) {
                throw InputError(location_of(node, file), key,
                                 "expected a table of lists: [vary] \"particles.mass_ratio\" = "
                                 "[...]");
            }
            read_axes(*vary, file, sweep.axes);
        } else {
            throw InputError(location_of(node, file), key,
                             "unknown key (a sweep has description, base, combine, seeds, "
                             "target_ci, min_seeds, max_seeds, samples, trajectories, levels, "
                             "design_seed, [ranges], [set] and [vary])");
        }
    }

    read_design(design_keys, combine_location, file, sweep);
    // toml++ keeps a table's keys sorted; the file's order is the one a reader expects.
    std::sort(sweep.axes.begin(), sweep.axes.end(), [](const SweepAxis& a, const SweepAxis& b) {
        return std::pair(a.location.line, a.location.column) <
               std::pair(b.location.line, b.location.column);
    });
    std::set<std::string> keys;
    for (const SweepAxis& axis : sweep.axes) {
        if (!keys.insert(axis.key).second) {
            throw InputError(axis.location, "vary." + axis.key, "varied twice");
        }
    }
    if (sweep.design) {
        for (const SweepAxis& axis : sweep.design->axes) {
            if (!keys.insert(axis.key).second) {
                throw InputError(axis.location, "ranges." + axis.key,
                                 "the key is also in [vary]: give it in one place");
            }
        }
    }
    if (!sweep.seeds.empty() && keys.count("particles.seed") > 0) {
        throw InputError(sweep.seeds_location, "seeds",
                         "the seeds and [vary] \"particles.seed\" set the same key: give one");
    }

    const SweepAxis* varied_base = base_axis(sweep);
    if (base && varied_base) {
        throw InputError(location_of(*base, file), "base",
                         "the base is also varied ([vary] base, line " +
                             std::to_string(varied_base->location.line) + "): give one");
    }
    if (!base && !varied_base) {
        throw InputError(whole, "base",
                         "missing: the case file the sweep varies, relative to the sweep file "
                         "(base = \"../fig8b.toml\")");
    }
    if (base) {
        sweep.base_location = location_of(*base, file);
        sweep.base = resolve(sweep, string_of(*base, "base"));
        std::error_code ignored;
        if (fs::equivalent(sweep.base, file, ignored)) {
            throw InputError(sweep.base_location, "base",
                             "names this sweep file itself; expected the case file it varies");
        }
    }
    read_precision(precision_keys, file, sweep);
    if (sweep.axes.empty() && sweep.seeds.empty() && !sweep.design) {
        throw InputError(whole, "vary", "nothing to sweep: give [vary] lists or seeds");
    }
    for (const std::string& setting : sweep.settings) {
        if (keys.count(key_of(setting)) > 0) {
            throw InputError(
                sweep
                    .settings_locations[static_cast<std::size_t>(&setting - sweep.settings.data())],
                "set." + key_of(setting), "the key is also varied: give it in one place");
        }
    }
    if (sweep.combine == SweepCombine::zip) {
        for (const SweepAxis& axis : sweep.axes) {
            const SweepAxis& first = sweep.axes.front();
            if (axis.values.size() != first.values.size()) {
                throw InputError(axis.location, "vary." + axis.key,
                                 fmt::format("combine = \"zip\" takes the i-th value of every "
                                             "list together: this list has {} values, '{}' has {}",
                                             axis.values.size(), first.key, first.values.size()));
            }
        }
    }
    return sweep;
}

std::vector<std::string> sweep_columns(const SweepConfig& sweep) {
    std::vector<std::string> columns = point_columns(sweep);
    if (!sweep.seeds.empty()) {
        columns.emplace_back("particles.seed");
    }
    return columns;
}

int sweep_case_count(const SweepConfig& sweep) {
    std::size_t combinations = 1;
    for (const SweepAxis& axis : sweep.axes) {
        combinations = sweep.combine == SweepCombine::zip ? axis.values.size()
                                                          : combinations * axis.values.size();
    }
    if (sweep.design) {
        combinations *= static_cast<std::size_t>(sweep.design->point_count());
    }
    return static_cast<int>(combinations * std::max<std::size_t>(1, sweep.seeds.size()));
}

int seeds_per_point(const SweepConfig& sweep) {
    return std::max(1, static_cast<int>(sweep.seeds.size()));
}

int sweep_point_count(const SweepConfig& sweep) {
    return sweep_case_count(sweep) / seeds_per_point(sweep);
}

int point_of_case(const SweepConfig& sweep, int case_index) {
    return case_index / seeds_per_point(sweep);
}

std::vector<std::string> point_columns(const SweepConfig& sweep) {
    std::vector<std::string> columns;
    if (sweep.design) {
        for (const SweepAxis& axis : sweep.design->axes) {
            columns.push_back(axis.key);
        }
    }
    for (const SweepAxis& axis : sweep.axes) {
        columns.push_back(axis.key);
    }
    return columns;
}

std::vector<SweepCase> expand_sweep(const SweepConfig& sweep,
                                    const std::vector<std::string>& overrides) {
    const std::vector<std::string> columns = sweep_columns(sweep);
    for (const std::string& assignment : overrides) {
        if (std::find(columns.begin(), columns.end(), key_of(assignment)) != columns.end()) {
            throw InputError("--set " + assignment + ": key '" + key_of(assignment) +
                             "' is varied by the sweep " + sweep.file.string() +
                             "; change it there");
        }
    }
    const int count = sweep_case_count(sweep);
    std::vector<SweepCase> cases;
    cases.reserve(static_cast<std::size_t>(count));
    for (int index = 0; index < count; ++index) {
        SweepCase c;
        c.index = index;
        c.base = sweep.base;
        c.overrides = overrides;
        c.overrides.insert(c.overrides.end(), sweep.settings.begin(), sweep.settings.end());
        const std::vector<AxisPick> picks = picks_of(sweep, point_of_case(sweep, index));
        for (const auto& [axis_pointer, pick] : picks) {
            const SweepAxis& axis = *axis_pointer;
            const SweepValue& value = axis.values[pick];
            c.values.push_back(value.text);
            if (axis.key == "base") {
                c.base = resolve(sweep, value.text);
            } else {
                c.overrides.push_back(axis.key + "=" + value.toml);
            }
        }
        if (!sweep.seeds.empty()) {
            const std::uint64_t seed =
                sweep.seeds[static_cast<std::size_t>(index) % sweep.seeds.size()];
            c.values.push_back(std::to_string(seed));
            c.overrides.push_back("particles.seed=" + std::to_string(seed));
        }

        try {
            c.config = load_case(c.base, c.overrides);
        } catch (const InputError& error) {
            // Point at the sweep's line for the value the case refused: load_case names a
            // `--set` value by its assignment.
            const std::string what = error.what();
            const std::string in_case = fmt::format("case {}: {}", index, what);
            for (const auto& [axis_pointer, pick] : picks) {
                const SweepAxis& axis = *axis_pointer;
                const std::string label = axis.key == "base"
                                              ? "'" + c.base.string() + "'"
                                              : "--set " + axis.key + "=" + axis.values[pick].toml;
                if (what.find(label) != std::string::npos) {
                    const bool ranged =
                        sweep.design && axis_pointer >= sweep.design->axes.data() &&
                        axis_pointer < sweep.design->axes.data() + sweep.design->axes.size();
                    throw InputError(axis.location, (ranged ? "ranges." : "vary.") + axis.key,
                                     "value " + axis.values[pick].text + ", " + in_case);
                }
            }
            for (const std::string& assignment : overrides) {
                if (what.find("--set " + assignment) != std::string::npos) {
                    throw;  // the command line's own value: its message names it
                }
            }
            for (std::size_t k = 0; k < sweep.settings.size(); ++k) {
                if (what.find("--set " + sweep.settings[k]) != std::string::npos) {
                    throw InputError(sweep.settings_locations[k],
                                     "set." + key_of(sweep.settings[k]), in_case);
                }
            }
            if (!sweep.seeds.empty() && what.find("--set particles.seed=") != std::string::npos) {
                throw InputError(sweep.seeds_location, "seeds", in_case);
            }
            if (const SweepAxis* varied = base_axis(sweep)) {
                throw InputError(varied->location, "vary.base", in_case);
            }
            throw InputError(sweep.base_location, "base", in_case);
        }
        cases.push_back(std::move(c));
    }
    return cases;
}

}  // namespace pdamp
