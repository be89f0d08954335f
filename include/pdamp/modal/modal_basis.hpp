#pragma once
// The modal basis the online stage needs, and its file (the "basis file" of docs/design.md):
// frequencies, modal masses, the equivalent-mass quantities and the modes restricted to the
// coupling points (T Phi for the container patch, the impact patch and the sensor), optionally
// on all free DOFs.
//
//     write_basis_file(path, basis);
//     BasisReadResult read = read_basis_file(path, expected_hash);
//     if (read.status != BasisStatus::ok) { /* recompute: read.reason says why */ }
//
// File format, version 1 (little-endian; all sizes 64-bit unsigned):
//     "PDAMPMB1"                 8-byte magic
//     u32 version (= 1), u32 0
//     u64 content hash           FNV-1a 64 of the hash key below
//     u64 length, bytes          the hash key: the text the hash is taken of, one
//                                "name=value" line for every input the basis depends on
//                                (plate, material, mesh, container, modes, coupling points),
//                                so a reader can see what a file was made from
//     u64 block count, then per block:
//         u64 name length, name; u64 rows, u64 cols; rows x cols f64, column-major
//     u64 FNV-1a 64 of every byte before it (detects truncation and corruption)
// Blocks: "eigenvalues", "frequencies_hz", "modal_mass_center_kg" (n x 1), "scalars" (1 x 8:
// k1, m1, plate mass, container mass, shift, nodes, system DOFs, elements), "k1_readings"
// (1 x 2: the footprint-mean and centre-point readings beside k1), "container" (6 x n,
// absent without a container), "container_reference" (3 x 1, with "container"), "impact"
// (3 x n), "sensor" (3 x n), "full" (free DOFs x n, optional), "enrichment_count" (1 x 1,
// absent when 0: the last columns that are enrichment vectors, not eigenmodes),
// "impact_mode_count" (1 x 1, absent when 0: the columns before the enrichment's that are the
// impact's modes), "impact_residual" (r x 3: the band's frequencies, rad/s, and its impact and
// sensor weights) with "impact_residual_window" (1 x 3: window and step, s, and the fit's error;
// both absent without one: modal/impact_residual.hpp). Unknown blocks are skipped, so later
// versions may add blocks.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "pdamp/core/hash.hpp"
#include "pdamp/core/types.hpp"
#include "pdamp/modal/impact_residual.hpp"

namespace pdamp {

inline constexpr std::uint32_t basis_file_version = 1;

struct ModalBasis {
    std::uint64_t content_hash = 0;
    std::string hash_key;  ///< what the hash is of (see basis_hash_key)

    VecX eigenvalues;           ///< w^2, ascending, rad^2/s^2 (Ritz values past the eigenmodes)
    VecX frequencies_hz;        ///< w / (2 pi)
    VecX modal_mass_center_kg;  ///< per mode: 1 / phi_c^2, phi mass-normalised, c the sensor

    /// k1 and the two other readings beside it (modal/equivalent_mass.hpp), N/m.
    Real k1_n_per_m = 0.0;
    Real k1_footprint_mean_n_per_m = 0.0;
    Real k1_centre_point_n_per_m = 0.0;
    Real m1_kg = 0.0;  ///< k1 / (2 pi f1)^2
    Real plate_mass_kg = 0.0;
    Real container_mass_kg = 0.0;
    Real shift = 0.0;  ///< the eigensolver's sigma
    Index nodes = 0, dofs = 0, elements = 0;

    MatX container;  ///< 6 x modes: (t, theta) of the container patch per unit modal coordinate
    /// The point the container block's (t, theta) refer to: the patch's weighted centroid on
    /// the bottom face, m (block "container_reference", 3 x 1; absent without a container).
    Vec3 container_reference = Vec3::Zero();
    MatX impact;  ///< 3 x modes: mean displacement of the impact patch
    MatX sensor;  ///< 3 x modes: displacement at the sensor point
    MatX full;    ///< free DOFs x modes, or empty

    /// The last enrichment_count columns are vectors appended to the eigenmodes
    /// (modal/basis_enrichment.hpp): Ritz vectors, with their Ritz values in eigenvalues,
    /// M-orthonormal and K-orthogonal to the rest like the modes, so the online stage treats
    /// every column alike.
    Index enrichment_count = 0;

    /// Of the columns before the enrichment, the last impact_mode_count are the impact's modes
    /// (modal/impact_modes.hpp): converged Ritz pairs, exact modes like the eigenmodes.
    Index impact_mode_count = 0;

    /// The truncated band's residual response at the impact patch (empty: none).
    ImpactResidual impact_residual;

    /// Basis vectors: eigenmodes and enrichment vectors.
    [[nodiscard]] Index mode_count() const { return eigenvalues.size(); }
    [[nodiscard]] Index eigenmode_count() const { return mode_count() - enrichment_count; }
};

/// A real in hexadecimal floating point ("%a"): exact, for the "name=value" lines of a hash key.
[[nodiscard]] std::string hex_real(Real value);

/// Writes the file atomically (pdamp::write_file_atomically). RunError on an I/O failure.
void write_basis_file(const std::filesystem::path& path, const ModalBasis& basis);

/// Why a basis file was not used; anything but ok means "recompute".
enum class BasisStatus { ok, missing, not_a_basis_file, other_version, stale, corrupt };

struct BasisReadResult {
    BasisStatus status = BasisStatus::missing;
    std::string reason;  ///< for a message: what was found instead
    std::optional<ModalBasis> basis;
};

/// Reads a basis file and checks its magic, version, checksum and (when given) that its
/// content hash is `expected_hash`. Never throws for a bad file: the status says what is wrong.
[[nodiscard]] BasisReadResult read_basis_file(const std::filesystem::path& path,
                                              std::optional<std::uint64_t> expected_hash = {});

/// The same from the file's bytes; `path` names it in messages.
[[nodiscard]] BasisReadResult parse_basis_file(std::string_view bytes,
                                               const std::filesystem::path& path,
                                               std::optional<std::uint64_t> expected_hash);

}  // namespace pdamp
