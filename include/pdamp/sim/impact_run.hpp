#pragma once
// One simulated case, through the four phases of docs/design.md ("Simulation phases"):
//
//   1. fill     N particles (from lambda and m1, or given) placed without overlap, seeded
//   2. settle   they fall under gravity in the container held fixed, until at rest
//   3. preload  the bed's mean wall wrench applied statically to the plate; container and bed
//               moved with it, so the plate starts in equilibrium
//   4. impact   the ball starts just above the plate with the speed of its free fall, and the
//               plate, the container and the bed ring freely, coupled every DEM step
//
// The coupling is staggered (plate/plate_model.hpp, "Timing"): the plate advances over a step
// with the DEM's loads of the step's start held, then the DEM advances with the walls where the
// plate put them. Outputs are relative to the preloaded equilibrium, from t = 0 at the start
// of the impact phase.
//
//     RunResult result = run_impact(config, {});
//     if (result.status != RunStatus::completed) { /* result.error says why; the series is kept */
//     }

#include <atomic>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pdamp/config/case_config.hpp"
#include "pdamp/core/types.hpp"
#include "pdamp/dem/rigid_motion.hpp"
#include "pdamp/plate/coupled_modes.hpp"
#include "pdamp/plate/plate_model.hpp"
#include "pdamp/sim/impact_contacts.hpp"

namespace pdamp {

class DemWorld;

/// The histories written to timeseries.csv, one entry an output interval.
struct RunSeries {
    std::vector<Real> t_s;
    std::vector<Real> w_center_m;          ///< centre displacement, up positive, from the preload
    std::vector<Real> v_center_m_s;        ///< centre velocity
    std::vector<Real> impactor_height_m;   ///< lowest point of the ball above the undeformed top
    std::vector<Real> impactor_speed_m_s;  ///< vertical velocity of the ball, up positive
    std::vector<Real> container_w_m;  ///< vertical displacement of the container from the preload
    std::vector<Real> particle_kinetic_j;
    /// The ball's normal contact force on the plate, >= 0 (0 out of contact), N.
    std::vector<Real> impact_force_n;
    std::vector<std::vector<Real>> modal_coordinates;  ///< per output, the first modes' q
};

enum class RunStatus { completed, interrupted, failed };

struct RunEnergy {
    Real input_j = 0.0;      ///< the ball's kinetic energy at the start of the impact phase
    Real kinetic_j = 0.0;    ///< of every body (particles, ball, plate) at the end
    Real potential_j = 0.0;  ///< gravitational, change since the start of the impact phase
    Real strain_j = 0.0;     ///< plate strain and contact elastic energy, change since the start
    Real dissipated_contact_j = 0.0;   ///< normal and tangential dashpots
    Real dissipated_friction_j = 0.0;  ///< Coulomb sliding
    Real dissipated_rayleigh_j = 0.0;  ///< the plate's damping (Rayleigh's or modal)
    /// What the ball put into the plate's modes above the reduced basis, through the impact
    /// residual (plate_model.hpp, PlateEnergy::truncated_band); 0 for the full model.
    Real truncated_band_j = 0.0;
    /// |energy now + dissipated - energy at the start| / input
    Real balance_relative_error = 0.0;
    /// The same signed: positive where energy was created
    Real created_relative = 0.0;
};

/// How the surrogate model's effective field was made and used (plate/surrogate_plate.hpp).
struct SurrogateInfo {
    std::string table_path;  ///< the cached table (sim/effective_field_cache.hpp)
    bool table_from_cache = false;
    Real table_build_s = 0.0;  ///< the shaker's time to build it
    std::vector<Real> frequencies_hz, gammas;
    Real largest_gamma = 0.0;       ///< the describing function's
    Real share_beyond_table = 0.0;  ///< of the steps, with Gamma above the table's largest
    /// The container's dominant frequency as the describing function measured it (unclamped),
    /// and the share of its half periods outside the table's frequencies (held at an edge).
    Real lowest_frequency_hz = 0.0, highest_frequency_hz = 0.0;
    Real share_frequency_clamped = 0.0;
    Real bed_dissipated_j = 0.0;  ///< the field's work taken from the plate, less its kinetic
};

struct RunResult {
    std::string model;
    int particle_count = 0;
    Real particle_mass_kg = 0.0;
    Real mass_ratio = 0.0;  ///< as realised by the integer count
    Real m1_kg = 0.0;
    Real f1_hz = 0.0;
    int mode_count = 0;
    /// The basis vectors the modal plate leaves out, too fast for the coupling at dt
    /// (plate/coupled_modes.hpp), Hz; and their share of the impact patch's static compliance.
    std::vector<Real> modes_left_out_hz;
    Real left_out_compliance_share = 0.0;
    Real rayleigh_alpha = 0.0;
    Real rayleigh_beta = 0.0;
    std::string damping_model;       ///< "rayleigh" or "modal"
    Real modal_damping_ratio = 0.0;  ///< damping.zeta_all, for "modal"
    Real dt_s = 0.0;
    /// DEM steps per plate step, whatever the model (1: the plate steps with the DEM).
    int plate_substeps = 1;
    /// What the full model's FEM solver cost and how it stepped; nullopt for the others.
    std::optional<PlateSolverStats> full_plate;
    Index steps = 0;  ///< impact-phase steps taken
    Real impact_speed_m_s = 0.0;
    /// The ball's vertical speed when it first left the plate (up positive); nullopt if it
    /// never did within the run.
    std::optional<Real> rebound_speed_m_s;
    /// When each contact of the ball with the plate began, from t = 0 (the first is the
    /// impact; later ones are the ball falling back after its rebound).
    std::vector<Real> impact_times_s;
    /// Every contact of the ball with the plate (impact_contacts.hpp).
    std::vector<ImpactContact> impact_contacts;
    Real settle_time_s = 0.0;
    bool settled = true;
    bool basis_from_cache = false;  ///< the basis was read from the cache, not computed
    bool bed_from_cache = false;    ///< the settled bed was read from its checkpoint
    Wrench preload;                 ///< the bed's mean wrench on the container

    RunSeries series;
    RunEnergy energy;
    std::optional<SurrogateInfo> surrogate;  ///< the surrogate model only

    Real wall_time_s = 0.0;
    std::map<std::string, Real> phase_times_s;  ///< basis, settle (with the fill), preload, impact
    /// Wall time inside the plate model (impact phase): the impact phase's time times the
    /// plate's median share of the sampled windows (64 steps in every 1024, time_share.hpp).
    Real plate_time_s = 0.0;
    Real particle_steps_per_s = 0.0;  ///< particles x steps / impact wall time

    RunStatus status = RunStatus::completed;
    std::string error;  ///< why the run stopped early
    /// The fewest steps per contact of the impact phase: the shortest Hertz time of the
    /// contacts that began in it, at their approach speeds, over dt (infinite: none began).
    Real fewest_steps_per_contact = std::numeric_limits<Real>::infinity();
    /// Where the run left the models' validity without being stopped (validity_warnings()),
    /// one sentence each naming the step, time and culprit; empty for a clean run.
    std::vector<std::string> warnings;
};

/// Below this many steps per contact (the shortest Hertz time of the contacts that happened,
/// at their approach speed, over dt) velocity Verlet no longer returns the law's restitution
/// and energy (contact_law.hpp, "Which velocity": 1.7 % off at 30 steps).
inline constexpr Real min_steps_per_contact = 20.0;
/// Above this relative error the energy ledger no longer closes to the integrator's order
/// (1e-4 or less at the automatic step).
inline constexpr Real max_energy_balance_error = 1e-3;
/// Energy created beyond this share of the input (or of the energy exchanged without a ball)
/// is no integration error but a blow-up: the run stops there, naming what holds the energy.
inline constexpr Real max_energy_created = 0.1;
/// Linear plate theory holds while the deflection is small against the thickness: at
/// w = 0.3 h a clamped plate's membrane stiffening adds 0.488 (w/h)^2 = 4 % to its bending
/// stiffness (Timoshenko & Woinowsky-Krieger 1959, section 96, the clamped circular plate).
inline constexpr Real max_deflection_over_thickness = 0.3;

struct RunProgress {
    std::string phase;
    Real fraction = 0.0;  ///< of the phase
};

struct RunOptions {
    /// Overrides plate.model.
    std::optional<PlateModelKind> model;
    /// Read the settled bed from its checkpoint when one matches (settled_bed.hpp).
    bool reuse_settled_bed = true;
    /// Worker threads of the shaker when the surrogate model builds its table.
    int shake_jobs = 1;
    /// The modal plate keeps the basis vectors whose coupling rate is at most this
    /// (plate/coupled_modes.hpp); infinity keeps them all, to study the coupling itself.
    Real coupling_rate_limit = max_coupling_rate;
    /// Modal coordinates kept in the series (the lowest modes).
    int modal_columns = 10;
    std::function<void(const RunProgress&)> progress;
    /// Called with the state at t = 0 and then every frame_interval_s of the impact phase
    /// (the VTK frames of io/run_vtk.hpp); frame_interval_s <= 0: never.
    std::function<void(Real time_s, const DemWorld&, const PlateModel&)> frame;
    Real frame_interval_s = 0.0;
    /// Set (by a signal handler, say) to stop the run after the current step, keeping its
    /// results.
    const std::atomic<bool>* stop_requested = nullptr;
};

/// Runs the case. InputError for a case that cannot be run (a model not built, particles that
/// do not fit); a failure midway (non-finite state, blow-up) ends the run with status failed
/// and the error naming the step, the time and the particle or mode, keeping what was recorded.
[[nodiscard]] RunResult run_impact(const CaseConfig& config, const RunOptions& options = {});

[[nodiscard]] std::string_view to_string(RunStatus status);

}  // namespace pdamp
