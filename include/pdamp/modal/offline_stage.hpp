#pragma once
// The offline stage (docs/design.md, "Two stages"): mesh the plate, assemble K and M on the free
// DOFs, add the container's rigid mass (T^T M_c T), extract the lowest modes by shift-invert
// ARPACK on one CHOLMOD factorisation, and derive what the online stage and the study need:
//
//   k1 as the study measured it (a vertical load on the container over the top-face centre's
//        displacement) and the two other readings, m1, and the particle count for lambda
//        (equivalent_mass.hpp)
//   modal mass at the centre = 1 / phi_c^2 (mass-normalised mode, phi_c at the sensor)
//   enrichment (modes.enrichment): vectors appended after the modes.count eigenmodes, from
//        the static responses K^-1 T^T to unit loads on the coupling patches (on the
//        factorisation k1's solves use; basis_enrichment.hpp)
//
//     OfflineResult offline = compute_modes(load_case("configs/plate_bare.toml"));
//     offline.basis.frequencies_hz(0);  // f1
//
// The basis cache (load_or_compute_basis): `$PDAMP_CACHE_DIR` when set, else
// `results/.cache` under the working folder; one file a content hash,
// `basis-<16 hex digits>.bin` (format: modal_basis.hpp). A file whose hash, version or
// checksum does not match is recomputed and replaced, never trusted.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "pdamp/config/case_config.hpp"
#include "pdamp/fem/dof_map.hpp"
#include "pdamp/fem/rigid_tie.hpp"
#include "pdamp/fem/tet10_element.hpp"
#include "pdamp/mesh/tet10_mesh.hpp"
#include "pdamp/modal/basis_enrichment.hpp"
#include "pdamp/modal/eigensolver.hpp"
#include "pdamp/modal/equivalent_mass.hpp"
#include "pdamp/modal/impact_modes.hpp"
#include "pdamp/modal/impact_residual.hpp"
#include "pdamp/modal/modal_basis.hpp"
#include "pdamp/modal/plate_interface.hpp"

namespace pdamp {

/// Version of the algorithms a basis depends on (mesh split, elements, patches, solver,
/// enrichment); part of the content hash, raised when they change so old cache files are
/// recomputed. 3: the enrichment (modes.enrichment, modes.ritz_blocks) and its drop tolerance;
/// 4: the impact residual (modes.impact_residual).
inline constexpr int basis_algorithm_version = 4;

/// The mesh's grading comes from the config (mesh.edge_grading, mesh.centre_grading; the
/// convergence study behind the default mesh is in configs/plate_bare.toml).
struct OfflineOptions {
    bool full_modes_in_basis = false;  ///< store Phi on all free DOFs in the basis file
    /// Count and shift are taken from the config. METIS ordering: on a plate nested
    /// dissection fills less than AMD (67k DOFs: nnz(L) 23.8M against 27.9M, 1.6e10 flops
    /// against 2.4e10), and naming it skips CHOLMOD's automatic AMD trial.
    EigenOptions eigen = [] {
        EigenOptions e;
        e.ordering = CholeskyOrdering::metis;
        return e;
    }();
    /// Called with a line of progress ("assembling K and M (…)"); may be empty.
    std::function<void(const std::string&)> progress;
};

/// The case's plate mesh: the structured one, or its Gmsh file read and checked (InputError
/// naming mesh.file for a mesh that is not the configured plate where pdamp places it).
[[nodiscard]] Tet10Mesh case_mesh(const CaseConfig& config);

/// Wall-clock seconds of each step.
struct OfflineTimings {
    Real mesh_s = 0.0;
    Real assembly_s = 0.0;         ///< K, M, interface operators, container mass
    Real factorise_s = 0.0;        ///< ordering + numeric factorisation of K - sigma M
    Real iterate_s = 0.0;          ///< ARPACK iterations, Ritz vectors, checks
    Real static_s = 0.0;           ///< the static solves: k1 and the enrichment's K^-1 T^T
    Real enrichment_s = 0.0;       ///< the enrichment's orthogonalisation and Rayleigh-Ritz
    Real impact_modes_s = 0.0;     ///< the impact's Lanczos sequence and its Rayleigh-Ritz
    Real impact_residual_s = 0.0;  ///< the full model's impact response and its fit
    Real total_s = 0.0;
};

struct OfflineResult {
    Tet10Mesh mesh;
    DofMap dofs;
    std::optional<RigidTie> tie;  ///< PlateSystem::tie: the modes live on its DOFs
    ElasticMaterial material;
    EigenResult eigen;         ///< modes on the system's DOFs (PlateSystem)
    ImpactModes impact_modes;  ///< the impact's converged Ritz pairs (impact_modes.hpp)
    Enrichment enrichment;     ///< the vectors appended to them (basis_enrichment.hpp)
    ModalBasis basis;
    ParticleLoad particles;
    OfflineTimings timings;
    std::string blas;  ///< the BLAS CHOLMOD ran on (loaded_blas())
};

/// A case's plate assembled, what both the modal basis and the full plate model are built
/// from (one assembly, so the full model is the system the basis reduces): K, the plate's own
/// M, the container's rigid mass M_c in the patch coordinates (t, theta) at the patch
/// reference point (zero without a container), and the coupling operators. The whole mass is
/// M + T^T M_c T (mass_with_container).
///
/// The system's DOFs are the mesh's free DOFs (`dofs`), except with the rigid attachment:
/// then the footprint's nodes are eliminated for the container's six DOFs (`tie`,
/// fem/rigid_tie.hpp), K and M are P^T K P and P^T M P, the impact patch and sensor read
/// through P, and the container's operator T picks the six DOFs of q.
struct PlateSystem {
    Tet10Mesh mesh;
    DofMap dofs;
    ElasticMaterial material;
    SpMat stiffness;  ///< full storage, compressed
    SpMat mass;       ///< the plate alone, full storage, compressed, K's pattern
    Mat6 container_mass = Mat6::Zero();
    PlateInterface io;
    std::optional<RigidTie> tie;  ///< the rigid attachment, when the case asks for it
    Real mesh_s = 0.0;            ///< wall seconds of the mesh and DOF map
    Real assembly_s = 0.0;        ///< of K, M, the interface operators and M_c
};

/// Meshes the case's plate and assembles it. InputError for a bad mesh or patch.
[[nodiscard]] PlateSystem assemble_plate_system(const CaseConfig& config);

/// Vectors on a system's DOFs on the mesh's free DOFs: P x with a rigid tie, x without.
[[nodiscard]] MatX free_dof_vectors(const std::optional<RigidTie>& tie,
                                    const Eigen::Ref<const MatX>& x);

/// M + T^T M_c T: the plate's mass with the container carried by its patch (the plate's own M
/// without a container).
[[nodiscard]] SpMat mass_with_container(const PlateSystem& system);

/// The text the basis content hash is taken of: every input the basis depends on, one
/// "name=value" line each, reals in hexadecimal floating point (exact). InputError when a
/// Gmsh file cannot be read.
[[nodiscard]] std::string basis_hash_key(const CaseConfig& config, const OfflineOptions& options);

/// Runs the offline stage. InputError for a bad mesh or patch, RunError when a solve fails.
[[nodiscard]] OfflineResult compute_modes(const CaseConfig& config,
                                          const OfflineOptions& options = {});

/// The cache folder (see above) and a basis's file in it.
[[nodiscard]] std::filesystem::path basis_cache_dir();

/// InputError naming PDAMP_CACHE_DIR (or the default folder) unless the cache folder exists or
/// can be made, and takes a file: checked when a command starts, not after its first basis.
void check_cache_dir();
[[nodiscard]] std::filesystem::path basis_cache_path(std::uint64_t content_hash);

struct CachedBasis {
    ModalBasis basis;
    std::filesystem::path path;  ///< the cache file
    bool from_cache = false;     ///< false: computed now (and written to the cache)
    std::string reason;          ///< why the cache was not used, when it was not
};

/// The case's basis from the cache when a valid file with its hash is there, else computed by
/// compute_modes and written to the cache.
[[nodiscard]] CachedBasis load_or_compute_basis(const CaseConfig& config,
                                                const OfflineOptions& options = {});

}  // namespace pdamp
