#pragma once
// The effective-field table of a case's damper (plate/effective_field.hpp), measured by the
// virtual shaker (`pdamp shake`, sim/shake_run.hpp) over the frequencies and accelerations the
// surrogate needs, and cached by content hash beside the bases and beds
// (`effective-field-<16 hex digits>.txt` in modal/offline_stage.hpp's basis_cache_dir()).
//
// The table's frequencies are shake.frequency when the case gives them, else the two ends of
// the range the plate's first mode sweeps as the bed goes from riding to thrown: f1 / sqrt(1 +
// lambda) (the whole bed on the container) and f1 (none of it), f1 the basis's (the empty
// container's). Its accelerations are shake.acceleration, its seeds, cycles and discarded
// cycles those of [shake]; M' and M'' are the seeds' means.
//
// The hash covers everything the shaker's answer depends on: the settled bed's key (container,
// particles and their count, materials, pairs, gravity, the settling step) for the first seed,
// the seeds, the schedule, the direction, the frequencies and the accelerations.
//
// File: text, one "name=value" line each, reals in hexadecimal floating point (exact):
// format, hash, bed_mass_kg, frequencies_hz, gammas, real_over_mp, imag_over_mp (comma
// separated, frequency-major), build_time_s, and last a checksum (FNV-1a of every byte before
// it), so that a damaged file is measured again, never read.
//
//     const EffectiveFieldSource field = load_or_build_effective_field(config, basis, {.jobs = 2});

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/modal/modal_basis.hpp"
#include "pdamp/plate/effective_field.hpp"
#include "pdamp/sim/shake_run.hpp"

namespace pdamp {

inline constexpr int effective_field_format_version = 1;

struct EffectiveFieldSource {
    EffectiveFieldTable table;
    std::filesystem::path path;  ///< the cache file
    bool from_cache = false;
    Real build_time_s = 0.0;  ///< what the shaker took to build it (then, if read back)
};

/// The case with its [shake] frequencies set to what the surrogate's table spans (see above),
/// for a basis of first mode f1 and the case's particle count.
[[nodiscard]] CaseConfig effective_field_case(const CaseConfig& config, const ModalBasis& basis);

/// The content hash of the table `shaken` (from effective_field_case) gives, with its
/// particle count.
[[nodiscard]] std::uint64_t effective_field_hash(const CaseConfig& shaken, int particle_count);

/// Atomic. RunError on an I/O failure.
void write_effective_field(const std::filesystem::path& path, std::uint64_t hash,
                           const EffectiveFieldTable& table, Real build_time_s);

/// The table and its build time, or nullopt when the file is missing, of another hash or
/// malformed.
[[nodiscard]] std::optional<std::pair<EffectiveFieldTable, Real>> read_effective_field(
    const std::filesystem::path& path, std::uint64_t hash);

/// The table of the shaker's run: M' and M'' over M_p, the seeds' means per point. RunError
/// when a point failed (the surrogate would have a hole in its field).
[[nodiscard]] EffectiveFieldTable effective_field_of(const ShakeRunResult& result);

/// The case's table from the cache, else measured now by the shaker (on options.jobs threads)
/// and cached. RunError when the shaker fails.
[[nodiscard]] EffectiveFieldSource load_or_build_effective_field(
    const CaseConfig& config, const ModalBasis& basis, const ShakeRunOptions& options = {});

}  // namespace pdamp
