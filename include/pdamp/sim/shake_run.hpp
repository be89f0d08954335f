#pragma once
// `pdamp shake`: the case's damper on the virtual shaker (sim/shaker.hpp) at every frequency x
// acceleration of [shake] and every seed, no plate and no ball.
//
//   1. set up    the particle count (from lambda and m1 when the case gives lambda, so the
//                basis is loaded or computed then, as in `run`), f1 when no frequency is
//                given, and the impact phase's DEM step of `run` (the bed's checkpoint key)
//   2. settle    one bed per seed, filled and settled exactly as `run` settles it (the same
//                checkpoint: a shake and a run of the same case and seed share their bed)
//   3. shake     every point and seed from its own copy of its seed's bed, the container at
//                rest at the origin, driven along shake.direction; the DEM step resolves
//                contacts at 2 sqrt(2 g h) + 2 A w (a fall through the cavity onto a wall
//                moving at the drive's speed)
//
// Points and seeds run on `jobs` worker threads, each in its own DEM world, and are kept in a
// fixed order (frequency slowest, then Gamma, then seed), so the results are bit-identical
// whatever the thread count. A point that fails (a particle through a wall, a blow-up) is a
// row with its error; the others run on.
//
//     ShakeRunResult result = run_shake(load_case("configs/fig8b.toml"), {.jobs = 2});

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/sim/impact_run.hpp"
#include "pdamp/sim/shaker.hpp"

namespace pdamp {

struct ShakeRunOptions {
    int jobs = 1;  ///< worker threads (< 1: one)
    /// Read each seed's settled bed from its checkpoint when one matches.
    bool reuse_settled_bed = true;
    /// Phases "basis", "settle" and "shake", the fraction of the phase's beds or points done.
    std::function<void(const RunProgress&)> progress;
    /// Set to stop: running points end after their current cycle (status interrupted), no new
    /// point starts.
    const std::atomic<bool>* stop_requested = nullptr;
};

/// One point and seed.
struct ShakeRow {
    Real frequency_hz = 0.0;
    Real gamma = 0.0;
    std::uint64_t seed = 0;
    std::optional<ShakeMeasurement> measurement;  ///< absent when it did not complete
    RunStatus status = RunStatus::completed;
    std::string error;
    Real wall_time_s = 0.0;
};

/// One seed's bed.
struct ShakeBed {
    std::uint64_t seed = 0;
    bool from_cache = false;
    Real settle_time_s = 0.0;
    bool at_rest = false;
};

struct ShakeRunResult {
    ShakeDirection direction = ShakeDirection::z;
    int particle_count = 0;
    Real particle_mass_kg = 0.0;  ///< one sphere
    Real mass_ratio = 0.0;        ///< lambda as realised (0 when the case gives a count only)
    std::optional<Real> m1_kg;    ///< when the basis was needed
    std::optional<Real> f1_hz;
    std::vector<Real> frequencies_hz;  ///< as run (f1 when [shake] gives none)
    std::vector<Real> accelerations;
    std::vector<ShakeBed> beds;  ///< per seed, in shake.seeds order
    std::vector<ShakeRow> rows;  ///< frequency slowest, then Gamma, then seed
    int jobs = 1;
    Real wall_time_s = 0.0;
    std::map<std::string, Real> phase_times_s;  ///< basis, settle, shake
    /// completed when every row did; failed when any failed; interrupted when a stop was asked.
    RunStatus status = RunStatus::completed;
    std::string error;  ///< the first failed row's error
};

/// The particles' total mass, M_p.
[[nodiscard]] Real bed_mass_kg(const ShakeRunResult& result);

/// InputError for a case without a container or particles (before any work); every failure
/// of a point is recorded in its row.
[[nodiscard]] ShakeRunResult run_shake(const CaseConfig& config,
                                       const ShakeRunOptions& options = {});

[[nodiscard]] std::string_view to_string(ShakeDirection direction);

}  // namespace pdamp
