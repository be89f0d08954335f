#pragma once
// The settled bed as a checkpoint: the particles at rest in the fixed container after
// the fill and settle phases, and the bed's mean wrench on the container (the preload). Cases
// that differ only in what comes later (the plate, the mesh, the modes, the damping, the ball)
// share it.
//
// A run always starts its impact phase from a bed in this form, whether it was just settled or
// read back, so the two give the same results bit for bit. The bed keeps its whole contact
// state (dem/contact_snapshot.hpp): the tangential springs of its resting contacts, their last
// overlaps and sliding flags, so that the impact phase starts with the friction the bed took
// up while settling.
//
// File (little-endian): "PDAMPBD3", u64 content hash (FNV-1a 64 of the key text), u64 count,
// then 9 f64 per particle (position in the container frame, velocity, angular velocity), the
// 6 f64 of the mean wrench, settle time, at-rest flag; then the pair contacts and the wall
// contacts, each a u64 count and per contact two i32 (particles i < j, or particle and wall
// feature), the spring (3 f64, container axes), the last overlap (f64), the sliding flag (u64)
// and the rolling spring torque (3 f64, container axes); and a trailing FNV-1a 64 of every byte
// before it. Cached beside the bases (modal/offline_stage.hpp: basis_cache_dir()) as `bed-<16 hex
// digits>.bin`.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/types.hpp"
#include "pdamp/dem/contact_snapshot.hpp"
#include "pdamp/dem/rigid_motion.hpp"

namespace pdamp {

/// Part of the bed's cache key: bump it whenever the file layout or the physics of filling
/// and settling changes (the contact law, its friction or rolling terms), so that no cache
/// written by other physics is ever read back as this code's bed.
inline constexpr int settled_bed_format_version = 3;

struct SettledBed {
    std::vector<Vec3> position;  ///< centres in the container frame, m
    std::vector<Vec3> velocity;  ///< m/s
    std::vector<Vec3> angular_velocity;
    Wrench mean_wrench;  ///< on the container, moment about its origin, container at rest
    Real settle_time_s = 0.0;
    bool at_rest = false;
    /// The contacts touching at the end, springs in the container's axes.
    ContactSnapshot contacts;
};

/// Every input the settled bed depends on, one "name=value" line each (exact reals): the
/// container, the particles and their count, the materials and pairs in contact, gravity, the
/// settling step and limits.
[[nodiscard]] std::string settled_bed_key(const CaseConfig& config, int particle_count,
                                          Real settle_dt);

[[nodiscard]] std::filesystem::path settled_bed_cache_path(std::uint64_t hash);

/// The step the bed settles with. Nothing in the fixed container moves faster than a fall
/// through the cavity, so the step resolves contacts at that speed (with a margin) rather than
/// the ball's; never finer than the impact phase's step `impact_dt`.
[[nodiscard]] Real settling_time_step(const CaseConfig& config, Real impact_dt);

/// The content hash of the case's checkpoint, fnv1a64 of settled_bed_key at the settling step:
/// a sweep groups its cases by it so no two workers settle the same bed at once.
[[nodiscard]] std::uint64_t settled_bed_hash(const CaseConfig& config, int particle_count,
                                             Real impact_dt);

/// Atomic. RunError on an I/O failure.
void write_settled_bed(const std::filesystem::path& path, std::uint64_t hash,
                       const SettledBed& bed);

/// The bed, or nullopt when the file is missing, of another hash, truncated or corrupt.
[[nodiscard]] std::optional<SettledBed> read_settled_bed(const std::filesystem::path& path,
                                                         std::uint64_t hash);

}  // namespace pdamp
