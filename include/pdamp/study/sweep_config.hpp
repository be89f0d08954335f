#pragma once
// A sweep (docs/design.md, "Sweeps, and past one machine"): a base case and lists of values for any
// of its keys, expanded to a numbered list of cases, each a full CaseConfig. A case is
// addressable by its index alone, so the same sweep runs on a thread pool or as a scheduler's
// job array.
//
//     # configs/sweeps/fig5_mass_ratio.toml
//     base = "../fig5_lambda_15.toml"       # relative to the sweep file
//     combine = "grid"                      # "grid": every combination; "zip": the i-th of each
//     seeds = [1, 2, 3]                     # each case repeated per seed (particles.seed)
//     [vary]
//     "particles.mass_ratio" = [0.0, 0.05, 0.10]
//
// Designs over ranges: `combine = "lhs"` (a Latin hypercube of `samples` points) or "morris"
// (`trajectories` Morris trajectories on `levels` levels) over the inputs of a [ranges] table,
// each a case key and its [low, high] (numbers, or strings with one unit: ["40 g", "80 g"]),
// drawn from `design_seed` (study/sweep_design.hpp). The design's points are the slowest
// factor; [vary] lists, if any, are crossed with every design point (grid), and the seeds
// repeat every combination, as always:
//
//     combine = "morris"
//     trajectories = 6
//     seeds = [1, 2, 3, 4]
//     [ranges]
//     "restitution.copper-copper" = [0.5, 0.9]
//     "container.mass" = ["40 g", "80 g"]
//     [vary]
//     base = ["../fig4_box.toml", "../fig4_cylinder.toml"]
//
// A [set] table gives values every case takes, as the command line's --set does (before the
// sweep's varied values): `[set] "time.duration" = "0.3 s"`.
//
// Precision-driven seeding: instead of a fixed number of seeds, `target_ci = "5 %"` with
// `min_seeds` and `max_seeds` asks for seeds until the 95 % confidence interval of each point's
// mean equivalent damping ratio is within 5 % of that mean, or max_seeds have run
// (study/sweep_plan.hpp). The seeds are taken in order from a fixed sequence, `seeds` when
// given (its first max_seeds), else 1, 2, ..., max_seeds; the sweep's cases are those of every
// seed of the sequence, of which the plan runs only the ones the target needs.
//
//     target_ci = "5 %"
//     min_seeds = 3
//     max_seeds = 20
//
// A varied value is applied to the base exactly as `--set key=value` is (config/load.hpp), so it
// is checked like one; an error names the sweep file, the line and the key. `base` itself may be
// varied (`[vary] base = ["../fig4_box.toml", "../fig4_cylinder.toml"]`) for cases whose keys
// differ, not only their values. Order: the first varied key slowest, the seeds fastest.
//
//     SweepConfig sweep = load_sweep("configs/sweeps/fig5_mass_ratio.toml");
//     std::vector<SweepCase> cases = expand_sweep(sweep);   // 7 x 3 cases, 0 ... 20

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/types.hpp"

namespace pdamp {

enum class SweepCombine { grid, zip, lhs, morris };

/// "grid", "zip", "lhs", "morris".
[[nodiscard]] std::string_view to_string(SweepCombine combine);

/// One value of a varied key.
struct SweepValue {
    std::string toml;  ///< as TOML text, the VALUE of a `--set key=VALUE` ("0.146", "\"box\"")
    std::string text;  ///< as shown in sweep.csv and --list (a string without its quotes)
};

/// A varied key and its values, in the order written.
struct SweepAxis {
    std::string key;  ///< a dotted case key, or "base"
    std::vector<SweepValue> values;
    SourceLocation location;  ///< of the key in the sweep file
};

/// One input of a design: a case key and its range. `unit` is empty for plain numbers, else
/// the unit both ends were written in ("g"), which every value of the design keeps.
struct SweepRange {
    std::string key;
    Real low = 0.0, high = 0.0;
    std::string unit;
    SourceLocation location;

    /// The value at `u` in [0, 1] of the range, as a SweepValue.
    [[nodiscard]] SweepValue value_at(Real u) const;
};

/// combine = "lhs" or "morris" over [ranges]: the design's points, each a value per range.
struct SweepDesign {
    std::vector<SweepRange> ranges;  ///< in the order of the file
    int samples = 0;                 ///< lhs
    int trajectories = 0;            ///< morris
    int levels = 4;                  ///< morris
    std::uint64_t seed = 1;          ///< design_seed
    /// One axis per range, each with a value per design point (the points zipped).
    std::vector<SweepAxis> axes;

    [[nodiscard]] int point_count() const;
};

/// target_ci, min_seeds, max_seeds: seeds are added to a point until the 95 % confidence
/// interval of its mean equivalent damping ratio has a half-width of at most
/// `relative_half_width` of the mean, or max_seeds have run.
struct PrecisionTarget {
    Real relative_half_width = 0.0;
    int min_seeds = 3;
    int max_seeds = 0;
    SourceLocation location;  ///< of target_ci
};

struct SweepConfig {
    std::filesystem::path file;
    std::string description;
    std::filesystem::path base;  ///< resolved against the sweep's folder; empty when varied
    SourceLocation base_location;
    std::vector<SweepAxis> axes;  ///< [vary], in the order of the file
    SweepCombine combine = SweepCombine::grid;
    std::optional<SweepDesign> design;  ///< with combine = "lhs" or "morris"
    /// [set]: "key=VALUE" every case takes, after the command line's and before the varied.
    std::vector<std::string> settings;
    std::vector<SourceLocation> settings_locations;
    std::vector<std::uint64_t> seeds;  ///< empty: the base's own seed
    SourceLocation seeds_location;
    /// With a target the seeds are its sequence, max_seeds of them.
    std::optional<PrecisionTarget> precision;
};

/// One case of the sweep.
struct SweepCase {
    int index = 0;
    std::vector<std::string> values;  ///< per sweep_columns(): the text of its value
    std::filesystem::path base;
    std::vector<std::string> overrides;  ///< "key=VALUE", the command line's then the sweep's
    CaseConfig config;
};

/// Reads and checks a sweep file: an unknown key, a value of the wrong type, an empty list,
/// zipped lists of unequal length or a repeated seed is an InputError naming file, line, key.
[[nodiscard]] SweepConfig load_sweep(const std::filesystem::path& file);

/// The same from the sweep file's text; `file` names it in messages and locates the case
/// files it names (relative to its folder).
[[nodiscard]] SweepConfig parse_sweep(std::string_view text, const std::filesystem::path& file);

/// The design's range keys, the varied keys in file order, then "particles.seed" when the
/// sweep repeats seeds.
[[nodiscard]] std::vector<std::string> sweep_columns(const SweepConfig& sweep);

/// The number of cases, without loading them.
[[nodiscard]] int sweep_case_count(const SweepConfig& sweep);

/// A parameter point is a combination of the varied values, whatever the seed: the cases of
/// point p are p * seeds_per_point(sweep) and the next seeds_per_point(sweep) - 1.
[[nodiscard]] int seeds_per_point(const SweepConfig& sweep);
[[nodiscard]] int sweep_point_count(const SweepConfig& sweep);
[[nodiscard]] int point_of_case(const SweepConfig& sweep, int case_index);

/// The range and varied keys without the seed: the columns that name a point.
[[nodiscard]] std::vector<std::string> point_columns(const SweepConfig& sweep);

/// Every case, loaded and checked: `overrides` (the command line's `--set`) apply to every case
/// before the sweep's own values and may not name a varied key. A value the case refuses is an
/// InputError at the varied key's line in the sweep file.
[[nodiscard]] std::vector<SweepCase> expand_sweep(const SweepConfig& sweep,
                                                  const std::vector<std::string>& overrides = {});

}  // namespace pdamp
