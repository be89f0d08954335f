#pragma once
// A simulation case as typed values, read from a TOML file by load_case() (config/load.hpp).
// All values are SI. The keys are those of docs/interface.md ("Config keys"); configs/*.toml are
// the documented examples.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pdamp/config/materials.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/types.hpp"

namespace pdamp {

/// surrogate: the modal plate with the damper's effective field instead of its particles
/// (plate/surrogate_plate.hpp).
enum class PlateModelKind { modal, full, rigid, surrogate };
enum class MeshSource { structured, gmsh };
enum class ContainerShape { box, cylinder };
/// What the reduced basis holds beyond its eigenmodes (modal/basis_enrichment.hpp).
enum class ModeEnrichment { none, residual_flexibility, ritz };

/// The rectangular plate, clamped on its four side faces. Coordinates: x, y in-plane from the
/// plate centre, z through the thickness, the top face (struck by the impactor) at z = +h/2.
struct PlateConfig {
    Real length = 0.0;     ///< along x, m
    Real width = 0.0;      ///< along y, m
    Real thickness = 0.0;  ///< m
    std::string material;
    PlateModelKind model = PlateModelKind::modal;
};

struct MeshConfig {
    MeshSource source = MeshSource::structured;
    std::filesystem::path file;  ///< gmsh: MSH 4.1 file (relative paths: to the case file)
    int nx = 0, ny = 0, nz = 0;  ///< structured: boxes along x, y, z, each split into TET10
    /// structured: in-plane refinement towards the clamped edges and towards the centre, each
    /// in [0, 1) (mesh/structured_plate.hpp); 0 and 0 give a uniform mesh.
    Real edge_grading = 0.0;
    Real centre_grading = 0.0;
    /// structured: grid lines on the container's footprint outline and cavity walls (always
    /// with container.attachment = "meshed"), so that attachments compare on one plate mesh.
    bool conform_to_container = false;
};

struct ModesConfig {
    int count = 0;              ///< eigenmodes kept in the reduced basis
    std::optional<Real> shift;  ///< ARPACK shift sigma, rad^2/s^2; absent: automatic
    /// Vectors appended to the eigenmodes: none; the static residual flexibility of the
    /// coupling patches (one block K^-1 T^T); or `ritz_blocks` load-dependent Ritz blocks.
    ModeEnrichment enrichment = ModeEnrichment::ritz;
    int ritz_blocks = 7;  ///< Krylov blocks of "ritz" (read whatever the enrichment)
    /// The truncated band's residual response at the impact patch, fitted to the full model's
    /// (modal/impact_residual.hpp), over a window of impact_residual_window seconds from a
    /// force's onset: longer than a contact.
    bool impact_residual = true;
    /// Lanczos vectors from the impact patch's normal load whose converged Ritz pairs join the
    /// eigenmodes (modal/impact_modes.hpp); 0: none.
    int impact_modes = 40;
    Real impact_residual_window = 300e-6;
};

/// The plate's damping law (plate/plate_damping.hpp): Rayleigh's or one modal ratio.
enum class DampingModel { rayleigh, modal };

/// Rayleigh damping C = alpha M + beta K, given directly or as target modal damping ratios
/// zeta at two modes (1-based mode numbers), from which alpha and beta follow once the
/// frequencies are known: zeta_i = alpha / (2 w_i) + beta w_i / 2. Or (model = modal) one
/// ratio zeta_all for every vector of the reduced basis.
struct DampingConfig {
    DampingModel model = DampingModel::rayleigh;
    Real alpha = 0.0;  ///< 1/s
    Real beta = 0.0;   ///< s
    std::optional<std::array<Real, 2>> zeta;
    std::array<int, 2> zeta_modes{1, 2};
    Real zeta_all = 0.0;  ///< model = modal: the ratio of every basis vector
};

/// How the container is bonded to the plate over its footprint (modal/plate_interface.hpp):
/// `distributed` (RBE3-style) leaves the footprint as flexible as the bare plate and moves the
/// container with its nodes' weighted least-squares rigid motion; `rigid` (RBE2) makes the
/// footprint's nodes move as one rigid body with the container (fem/rigid_tie.hpp); `meshed`
/// meshes the box itself (lid, walls, floor) in TET10 with the plate, bonded by shared nodes
/// (mesh/structured_plate.hpp), the physical reference the other two are judged against.
enum class ContainerAttachment { distributed, rigid, meshed };

[[nodiscard]] constexpr const char* to_string(ContainerAttachment attachment) {
    switch (attachment) {
        case ContainerAttachment::distributed:
            return "distributed";
        case ContainerAttachment::rigid:
            return "rigid";
        case ContainerAttachment::meshed:
            return "meshed";
    }
    return "unknown";
}

/// The rigid container under the plate centre; its inner cavity holds the particles, and its
/// outer footprint (inner size plus two walls) is the patch it is bonded to the plate over.
struct ContainerConfig {
    ContainerShape shape = ContainerShape::box;
    ContainerAttachment attachment = ContainerAttachment::distributed;
    Real inner_length = 0.0;    ///< box, along x, m
    Real inner_width = 0.0;     ///< box, along y, m
    Real inner_diameter = 0.0;  ///< cylinder, m
    Real inner_height = 0.0;    ///< the study's h, m
    Real wall_thickness = 0.0;  ///< m
    std::string wall_material;
    Real mass = 0.0;  ///< the empty container, kg
};

/// The damper's particles: their number follows from the mass ratio lambda = N m_p / m1 once
/// the modal stage knows m1, or is given as `count`.
struct ParticlesConfig {
    std::string material;
    Real diameter = 0.0;  ///< m
    std::optional<Real> mass_ratio;
    std::optional<int> count;
    std::uint64_t seed = 1;

    /// No particles: neither a count nor a mass ratio above zero.
    [[nodiscard]] bool empty() const {
        return count ? *count == 0 : (!mass_ratio || *mass_ratio == 0.0);
    }
};

/// The falling ball; it starts just above the plate with the speed of a free fall from
/// drop_height. x, y: the impact point, from the plate centre.
struct ImpactorConfig {
    bool enabled = true;
    std::string material;
    Real diameter = 0.0;     ///< m
    Real drop_height = 0.0;  ///< m
    Real x = 0.0, y = 0.0;   ///< m
};

struct TimeConfig {
    Real duration = 0.0;         ///< of the impact phase, s
    Real dt = 0.0;               ///< DEM step, s; 0: automatic from the Hertz contact time
    Real output_interval = 0.0;  ///< s
    Real settle_time = 0.0;      ///< longest settling phase, s
    /// Largest relative contact speed the automatic step must resolve, m/s; 0: the impact
    /// speed sqrt(2 g H) (or 1 m/s without an impactor).
    Real max_contact_speed = 0.0;
    /// The full plate model's FEM step, s, rounded to a whole number (at least one) of DEM
    /// steps: the plate is sub-cycled (plate/full_plate.hpp). Unused by the other models.
    Real full_dt = 0.0;
    /// Its FEM step while the impactor is on the plate or about to strike, rounded likewise
    /// (full_dt is then rounded to a whole number of these); 0: full_dt throughout
    /// (plate/full_plate.hpp, "The impact").
    Real full_impact_dt = 5e-6;
    /// The modal plate's step, s, rounded likewise; 0: the DEM step (no sub-cycling;
    /// plate/modal_plate.hpp, "Sub-cycling").
    Real modal_dt = 2e-6;
};

/// The axis the virtual shaker drives the container along (world axes = container axes).
enum class ShakeDirection { x, y, z };

/// The virtual shaker of `pdamp shake` (sim/shaker.hpp): the container and its settled bed
/// alone, driven at z(t) = A sin(w t) along `direction` for every frequency x acceleration
/// (Gamma = A w^2 / g) and every seed, each held for discard_cycles + cycles cycles.
struct ShakeConfig {
    ShakeDirection direction = ShakeDirection::z;
    std::vector<Real> frequency_hz;    ///< Hz; empty: f1, the first mode with the empty container
    std::vector<Real> acceleration;    ///< Gamma, dimensionless
    int cycles = 30;                   ///< cycles measured at each point
    int discard_cycles = 20;           ///< cycles before them, discarded as transient
    std::vector<std::uint64_t> seeds;  ///< particles.seed of each bed (settled as in `run`)
};

struct OutputConfig {
    Real vtk_interval = 0.0;  ///< s; 0: no VTK output
};

struct CaseConfig {
    std::filesystem::path source_file;  ///< the case file, as given
    std::string description;

    PlateConfig plate;
    MeshConfig mesh;
    ModesConfig modes;
    DampingConfig damping;
    std::optional<ContainerConfig> container;  ///< absent: the bare plate
    ParticlesConfig particles;
    ImpactorConfig impactor;
    TimeConfig time;
    OutputConfig output;
    ShakeConfig shake;
    MaterialTable materials;

    /// The resolved config as TOML text (every key, defaults filled in, SI values): what
    /// `pdamp check` prints and every results folder keeps.
    std::string resolved_toml;

    /// Where a dotted key was set (file, line, column, or "--set"), for errors found after
    /// loading (a time step over the stable limit, say); the case file when it was a default.
    [[nodiscard]] SourceLocation location_of(const std::string& dotted_key) const;

    std::map<std::string, SourceLocation> key_locations;
};

}  // namespace pdamp
