#include "pdamp/sim/case_checks.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <unistd.h>

#include <fmt/format.h>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/dem/container.hpp"
#include "pdamp/dem/fill.hpp"
#include "pdamp/mesh/gmsh_reader.hpp"
#include "pdamp/modal/modal_basis.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/plate/make_plate.hpp"
#include "pdamp/sim/case_estimates.hpp"
#include "pdamp/sim/settled_bed.hpp"
#include "pdamp/sim/time_step_choice.hpp"

namespace pdamp {
namespace {

/// The most particles a case may hold (the reader's bound on particles.count).
constexpr Real max_particles = 1e7;
/// Before there is a basis, a count from lambda is refused only when this share of it does
/// not fit: the thin-plate m1 is within some 10 % of the FEM's for the study's plates.
constexpr Real estimate_margin = 0.8;

// Peak memory, from the peak resident sizes of `pdamp modes` on structured meshes of 33k to
// 212k DOFs (180 MB + 20 B per entry of CHOLMOD's factor, whose entries grew as about
// 40 n^1.2, n the DOFs; the formula is over the measurements by up to half) and of `pdamp run`
// with 9k and 74k particles (0.73 kB per particle, taken as 1.5 kB for a settled bed's contacts).
constexpr Real offline_fixed_bytes = 180e6;
constexpr Real bytes_per_factor_entry = 20.0;
constexpr Real dem_bytes_per_particle = 1.5e3;
constexpr Real series_bytes_per_row = 300.0;
constexpr Real fixed_bytes = 64e6;

Real offline_memory(Index dofs) {
    return offline_fixed_bytes +
           bytes_per_factor_entry * 40.0 * std::pow(static_cast<Real>(dofs), 1.2);
}

std::string count_text(Real count) {
    return count < 1e7 ? fmt::format("{:.0f}", count) : fmt::format("{:.3g}", count);
}

/// The thin-plate estimates of the case's plate: for a rectangle, those of the square of its
/// area (the square's fundamental is the lowest of the rectangles of one area).
ThinPlateEstimate plate_estimate(const CaseConfig& config) {
    PlateConfig square = config.plate;
    square.length = square.width = std::sqrt(config.plate.length * config.plate.width);
    return *thin_plate_estimate(square, config.materials.material(config.plate.material));
}

/// The case's basis when `pdamp modes` or a run has cached it.
std::optional<ModalBasis> cached_basis(const CaseConfig& config) {
    const std::uint64_t hash = fnv1a64(basis_hash_key(config, OfflineOptions{}));
    BasisReadResult read = read_basis_file(basis_cache_path(hash), hash);
    return std::move(read.basis);
}

void check_shift(const CaseConfig& config, Real lambda1_estimate) {
    if (!config.modes.shift) {
        return;
    }
    const Real shift = *config.modes.shift;
    const std::string estimate = fmt::format(
        "the first eigenvalue is about {:.4g} rad^2/s^2 (f1 ~ {:.1f} Hz, thin-plate estimate)",
        lambda1_estimate, std::sqrt(lambda1_estimate) / (2.0 * pi));
    if (shift > 0.5 * lambda1_estimate) {
        throw InputError(config.location_of("modes.shift"), "modes.shift",
                         fmt::format("{:.4g} rad^2/s^2 lies too close to or above the lowest "
                                     "modes, which shift-invert would miss: {}; expected a shift "
                                     "below {:.4g}, or none (automatic)",
                                     shift, estimate, 0.5 * lambda1_estimate));
    }
    if (shift < -10.0 * lambda1_estimate) {
        throw InputError(config.location_of("modes.shift"), "modes.shift",
                         fmt::format("{:.4g} rad^2/s^2 is so far below the modes that ARPACK "
                                     "barely separates them: {}; expected a shift above {:.4g}, "
                                     "or none (automatic)",
                                     shift, estimate, -10.0 * lambda1_estimate));
    }
}

/// The plate's free DOFs: of the structured mesh from its box counts (three per node off the
/// clamped side faces), of a Gmsh mesh by reading it (which checks it).
Index plate_dofs(const CaseConfig& config) {
    if (config.mesh.source == MeshSource::gmsh) {
        const Tet10Mesh mesh = case_mesh(config);
        return 3 * (mesh.node_count() - static_cast<Index>(mesh.node_set("clamped").size()));
    }
    const Real inner =
        (2.0 * config.mesh.nx - 1.0) * (2.0 * config.mesh.ny - 1.0) * (2.0 * config.mesh.nz + 1.0);
    return static_cast<Index>(3.0 * inner);
}

Real particle_mass(const CaseConfig& config) {
    const Real r = 0.5 * config.particles.diameter;
    return config.materials.material(config.particles.material).density * 4.0 / 3.0 * pi * r * r *
           r;
}

}  // namespace

std::string memory_text(Real bytes) {
    return bytes < 1e9 ? fmt::format("{:.0f} MB", bytes / 1e6)
                       : fmt::format("{:.3g} GB", bytes / 1e9);
}

Real machine_memory_bytes() {
    Real bytes =
        static_cast<Real>(::sysconf(_SC_PHYS_PAGES)) * static_cast<Real>(::sysconf(_SC_PAGE_SIZE));
    for (const char* limit :
         {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
        std::ifstream in(limit);
        Real value = 0.0;
        if (in >> value && value > 0.0) {
            bytes = std::min(bytes, value);
        }
    }
    return bytes;
}

void check_particle_fit(const CaseConfig& config, Real m1_kg, bool m1_exact) {
    if (config.particles.empty()) {
        return;
    }
    const ParticlesConfig& particles = config.particles;
    const bool from_lambda = !particles.count.has_value();
    const std::string key = from_lambda ? "particles.mass_ratio" : "particles.count";
    const Real m_p = particle_mass(config);
    const Real needed = from_lambda ? *particles.mass_ratio * m1_kg / m_p : *particles.count;
    const Real refused_above = from_lambda && !m1_exact ? estimate_margin * needed : needed;
    const std::string what =
        from_lambda
            ? fmt::format(
                  "lambda = {:.3g} % of m1 = {:.4g} kg ({}) needs {} spheres of "
                  "{:.4g} mm (particles.diameter)",
                  100.0 * *particles.mass_ratio, m1_kg,
                  m1_exact ? "from the basis" : "thin-plate estimate", count_text(needed),
                  1e3 * particles.diameter)
            : fmt::format("{} spheres of {:.4g} mm", count_text(needed), 1e3 * particles.diameter);
    if (refused_above > max_particles) {
        throw InputError(config.location_of(key), key,
                         what + fmt::format("; pdamp fills at most {:.0f}", max_particles));
    }
    const ContainerGeometry cavity = ContainerGeometry::from_config(*config.container);
    const Real radius = 0.5 * particles.diameter;
    // Kepler's bound: no packing of equal spheres fills more than 0.7405 of a volume. Beyond
    // twice max_particles of it, the lattice (which fills 0.70 of the cavity away from its
    // walls) holds more than max_particles, so it need not be built to know they fit.
    const Real densest = 0.7405 * cavity.volume() / (4.0 / 3.0 * pi * radius * radius * radius);
    if (densest > 2.0 * max_particles) {
        return;
    }
    const Index capacity = fill_capacity(cavity, radius);
    if (refused_above > static_cast<Real>(capacity)) {
        throw InputError(config.location_of(key), key,
                         what + fmt::format("; at most {} fit the container's cavity (the "
                                            "close-packed lattice the bed is filled on)",
                                            capacity));
    }
}

CaseEstimate estimate_case(const CaseConfig& config, PlateModelKind model) {
    CaseEstimate e;
    const ThinPlateEstimate thin = plate_estimate(config);
    const Real container_mass = config.container ? config.container->mass : 0.0;
    const std::optional<ModalBasis> basis = cached_basis(config);
    e.m1_from_basis = basis.has_value();
    e.f1_from_basis = basis.has_value();
    // A rigid mass at the centre adds itself to m1 and lowers f1 accordingly.
    const Real m1_thin = thin.m1_kg + container_mass;
    const Real lambda1_thin = thin.k1_n_per_m / m1_thin;
    e.m1_kg = basis ? basis->m1_kg : m1_thin;
    e.f1_hz = basis ? basis->frequencies_hz(0) : std::sqrt(lambda1_thin) / (2.0 * pi);

    if (model != PlateModelKind::rigid) {
        check_shift(config, lambda1_thin);
    }
    check_particle_fit(config, e.m1_kg, e.m1_from_basis);
    if (!config.particles.empty()) {
        const Real m_p = particle_mass(config);
        e.particle_count =
            config.particles.count
                ? *config.particles.count
                : static_cast<Index>(std::llround(*config.particles.mass_ratio * e.m1_kg / m_p));
        if (config.container) {
            e.particle_capacity = fill_capacity(ContainerGeometry::from_config(*config.container),
                                                0.5 * config.particles.diameter);
        }
    }

    e.dt_s = choose_time_step(config).dt_s;
    // The modal plate takes any time.modal_dt (plate/make_plate.hpp, modal_plate_substeps); the
    // full one refuses a FEM step of one DEM step.
    if (model == PlateModelKind::full) {
        (void)full_plate_substeps(config, e.dt_s);
    }

    e.dofs = plate_dofs(config);
    e.offline_memory_bytes = offline_memory(e.dofs);
    const Real impact = std::ceil(config.time.duration / e.dt_s);
    e.impact_steps = static_cast<Index>(std::min(impact, 9e18));
    if (e.particle_count > 0) {
        const Real settle_dt = settling_time_step(config, e.dt_s);
        const Real settle =
            std::ceil((std::max(config.time.settle_time, settle_dt) + 1e-3) / settle_dt);
        e.settle_steps = static_cast<Index>(std::min(settle, 9e18));
        e.particle_steps = static_cast<Real>(e.particle_count) * (settle + impact);
    }
    const Real rows = std::ceil(config.time.duration / config.time.output_interval) + 1.0;
    e.run_memory_bytes = fixed_bytes +
                         dem_bytes_per_particle * static_cast<Real>(e.particle_count) +
                         series_bytes_per_row * rows;
    // The run computes the basis first unless it is cached; the full model holds the mesh's
    // matrices and factor throughout.
    if (!basis || model == PlateModelKind::full) {
        e.run_memory_bytes = std::max(e.run_memory_bytes, e.offline_memory_bytes) +
                             (model == PlateModelKind::full ? e.run_memory_bytes : 0.0);
    }
    return e;
}

void check_budget(const CaseEstimate& estimate, const WorkBudget& budget,
                  const std::string& command, bool offline_only) {
    const Real memory = budget.memory_bytes > 0.0 ? budget.memory_bytes : machine_memory_bytes();
    const std::string force = "; --force runs it anyway";
    const Real needed = offline_only ? estimate.offline_memory_bytes : estimate.run_memory_bytes;
    if (needed > memory) {
        throw InputError(fmt::format(
            "{} would need about {} of memory ({} plate DOFs, {} particles), more than this "
            "machine's {}{}",
            command, memory_text(needed), estimate.dofs, estimate.particle_count,
            memory_text(memory), force));
    }
    if (offline_only) {
        return;
    }
    const Real steps =
        static_cast<Real>(estimate.settle_steps) + static_cast<Real>(estimate.impact_steps);
    if (steps > static_cast<Real>(budget.dem_steps)) {
        throw InputError(fmt::format(
            "{} would take {} DEM steps of {:.3g} s ({} settling, {} of the impact phase), "
            "beyond the budget of {}{}",
            command, count_text(steps), estimate.dt_s, count_text(estimate.settle_steps),
            count_text(static_cast<Real>(estimate.impact_steps)),
            count_text(static_cast<Real>(budget.dem_steps)), force));
    }
    if (estimate.particle_steps > budget.particle_steps) {
        throw InputError(fmt::format(
            "{} would take {} particle-steps ({} particles x {} DEM steps), beyond the budget "
            "of {}{}",
            command, count_text(estimate.particle_steps), estimate.particle_count,
            count_text(steps), count_text(budget.particle_steps), force));
    }
}

}  // namespace pdamp
