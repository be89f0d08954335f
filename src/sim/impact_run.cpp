#include "pdamp/sim/impact_run.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/timing.hpp"
#include "pdamp/dem/container.hpp"
#include "pdamp/dem/world.hpp"
#include "pdamp/modal/modal_basis.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/plate/coupled_modes.hpp"
#include "pdamp/plate/make_plate.hpp"
#include "pdamp/plate/surrogate_plate.hpp"
#include "pdamp/sim/bed_phase.hpp"
#include "pdamp/sim/case_checks.hpp"
#include "pdamp/sim/case_estimates.hpp"
#include "pdamp/sim/effective_field_cache.hpp"
#include "pdamp/sim/impact_contacts.hpp"
#include "pdamp/sim/impact_tracker.hpp"
#include "pdamp/sim/time_share.hpp"
#include "pdamp/sim/time_step_choice.hpp"

namespace pdamp {
namespace {

using Clock = std::chrono::steady_clock;

/// The particles' kinetic energy (without the impactor), J.
Real particle_kinetic_energy(const Particles& p) {
    Real energy = 0.0;
    for (Index k = 0; k < p.size(); ++k) {
        energy += 0.5 * p.mass[k] * p.velocity[k].squaredNorm() +
                  0.5 * p.inertia[k] * p.angular_velocity[k].squaredNorm();
    }
    return energy;
}

/// Throws RunError naming the first particle, ball or plate quantity that is not finite or
/// has left the container.
void check_state(const DemWorld& world, const PlateModel& plate, Index step, Real time) {
    const auto where = [&] {
        return "step " + std::to_string(step) + " (t = " + std::to_string(time) + " s): ";
    };
    const Particles& p = world.particles();
    const RigidMotion& container = world.container_motion();
    for (Index k = 0; k < p.size(); ++k) {
        if (!p.position[k].allFinite() || !p.velocity[k].allFinite() ||
            !p.angular_velocity[k].allFinite()) {
            throw RunError(where() + "particle " + std::to_string(k) + " has a non-finite state");
        }
        // A sphere more than a radius outside the cavity has passed through a wall.
        if (!world.container().contains(container.to_body(p.position[k]), 0.0, -p.radius[k])) {
            throw RunError(where() + "particle " + std::to_string(k) +
                           " left the container (the time step is too large for the contacts)");
        }
    }
    if (const auto& ball = world.impactor();
        ball && (!ball->position.allFinite() || !ball->velocity.allFinite())) {
        throw RunError(where() + "the impactor has a non-finite state");
    }
    const PlateSensors sensors = plate.sensors();
    if (!std::isfinite(sensors.center_displacement) || !std::isfinite(sensors.center_velocity)) {
        throw RunError(where() + "the plate's centre displacement is not finite");
    }
    const std::span<const Real> q = plate.reduced_coordinates();
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (!std::isfinite(q[i])) {
            throw RunError(where() + "mode " + std::to_string(i + 1) +
                           " has a non-finite coordinate");
        }
    }
}

/// The loads the plate holds over a step. Those of the step's start lag the motion by half a
/// step, a first-order error in the work exchanged; extrapolating to the middle of the step,
/// 1.5 L_n - 0.5 L_{n-1}, makes the coupling second order.
PlateLoads midpoint_extrapolation(const PlateLoads& current, const PlateLoads& previous) {
    PlateLoads held;
    held.container.force = 1.5 * current.container.force - 0.5 * previous.container.force;
    held.container.moment = 1.5 * current.container.moment - 0.5 * previous.container.moment;
    // A contact only pushes: as the ball lands or leaves (one of the two forces zero) the
    // extrapolation would overshoot or pull, so the force of the step's start is held.
    const bool ball_on_both =
        current.impact_force.squaredNorm() > 0.0 && previous.impact_force.squaredNorm() > 0.0;
    held.impact_force = ball_on_both
                            ? Vec3(1.5 * current.impact_force - 0.5 * previous.impact_force)
                            : current.impact_force;
    return held;
}

/// What an empty interval between two clock reads measures (the median of 255), s: the
/// overhead in every timed plate step, subtracted from the plate's time.
Real empty_clock_interval_s() {
    std::array<Real, 255> intervals{};
    for (Real& interval : intervals) {
        const auto start = Clock::now();
        interval = seconds_since(start);
    }
    std::nth_element(intervals.begin(), intervals.begin() + 127, intervals.end());
    return intervals[127];
}

/// The plate's share of the coupling loop's time, sampled over windows of 64 consecutive steps
/// in every 1024 (all phases of a sub-cycled plate step): a clock read costs about as much as
/// a fifth of a plate step, so timing every step would change what it measures
/// (sim/time_share.hpp).
class PlateTimeSampler {
  public:
    PlateTimeSampler() : m_share(empty_clock_interval_s()) {}

    /// Times `advance` when step `s` falls in a window.
    template <class Advance>
    void time_step(Index s, Advance&& advance) {
        const Index window_step = s % period;
        if (window_step == 0) {
            m_window_start = Clock::now();
            m_window_plate_s = 0.0;
        }
        if (window_step < window) {
            const auto start = Clock::now();
            advance();
            m_window_plate_s += seconds_since(start);
        } else {
            advance();
        }
    }

    /// After the DEM's part of step `s`: closes a window that ends with it.
    void end_step(Index s) {
        if (s % period == window - 1) {
            m_share.add_window(m_window_plate_s, seconds_since(m_window_start), window);
        }
    }

    [[nodiscard]] Real share() const { return m_share.share(); }

  private:
    static constexpr Index period = 1024;
    static constexpr Index window = 64;
    SampledTimeShare m_share;
    Real m_window_plate_s = 0.0;
    Clock::time_point m_window_start;
};

/// The ball's normal contact force on the plate (>= 0), N: the plate's load from it points down.
Real impact_force_n(const DemWorld& world) {
    return std::max(0.0, -world.plate_force().z());
}

/// Whether the impactor is on the plate, or reaches it within `horizon_s` at the speeds now.
bool impact_imminent(const DemWorld& world, const PlateModel& plate, Real horizon_s) {
    const std::optional<Impactor>& ball = world.impactor();
    if (!ball) {
        return false;
    }
    if (world.plate_force().squaredNorm() > 0.0) {
        return true;
    }
    const ImpactPatch& patch = plate.kinematics().impact;
    const Real gap = ball->position.z() - ball->radius - patch.point().z();
    const Real closing_speed = patch.velocity.z() - ball->velocity.z();
    return closing_speed > 0.0 && gap <= closing_speed * horizon_s;
}

/// Room for every output row up front: regrowing the series would copy them over and over,
/// which for the surrogate (no particles) is a good share of the whole case.
void reserve_rows(RunSeries& series, std::size_t rows) {
    for (std::vector<Real>* column :
         {&series.t_s, &series.w_center_m, &series.v_center_m_s, &series.impactor_height_m,
          &series.impactor_speed_m_s, &series.container_w_m, &series.particle_kinetic_j,
          &series.impact_force_n}) {
        column->reserve(rows);
    }
    series.modal_coordinates.reserve(rows);
}

/// Where the surrogate read its effective field beyond the table (M* held at the table's edge,
/// plate/effective_field.hpp): not an extrapolation, but not a measurement either.
void surrogate_warnings(const SurrogateInfo& field, std::vector<std::string>& warnings) {
    if (field.share_beyond_table > 0.0) {
        warnings.push_back(fmt::format(
            "surrogate: the container's Gamma reached {:.3g}, above the effective-field table's "
            "largest {:.3g}, for {:.3g} % of the steps; M* was held at that edge there (widen "
            "shake.acceleration)",
            field.largest_gamma, field.gammas.back(), 100.0 * field.share_beyond_table));
    }
    if (field.share_frequency_clamped > 0.0) {
        warnings.push_back(fmt::format(
            "surrogate: {:.3g} % of the container's half periods gave a frequency outside the "
            "table's {:.4g}-{:.4g} Hz (measured {:.4g}-{:.4g} Hz); M* was read at the nearer "
            "edge (widen shake.frequency)",
            100.0 * field.share_frequency_clamped, field.frequencies_hz.front(),
            field.frequencies_hz.back(), field.lowest_frequency_hz, field.highest_frequency_hz));
    }
}

/// One case through its phases (sim/impact_run.hpp): each member function is one phase, called
/// in order by run_impact, and what a phase leaves for the next is a member.
class ImpactRun {
  public:
    ImpactRun(const CaseConfig& config, const RunOptions& options)
        : m_config(config), m_options(options), m_run_start(Clock::now()) {}

    void set_up();
    void fill_and_settle();
    void make_plate_model();
    void preload();
    void integrate();
    RunResult summarise();

  private:
    [[nodiscard]] std::vector<std::string> validity_warnings() const;
    void report(const std::string& phase, Real fraction) const {
        if (m_options.progress) {
            m_options.progress({phase, fraction});
        }
    }
    void record();
    [[nodiscard]] RunEnergy energy_now() const;
    void check_energy(Index step, Real time);
    Index planned_steps() const;
    [[nodiscard]] bool surrogate() const { return m_kind == PlateModelKind::surrogate; }
    void make_surrogate_plate_model();
    void step(Index s, const PlateLoads& held);
    void long_contact_warnings(std::vector<std::string>& warnings) const;

    const CaseConfig& m_config;
    const RunOptions& m_options;
    const Clock::time_point m_run_start;
    RunResult m_result;

    // set_up
    PlateModelKind m_kind = PlateModelKind::modal;
    std::optional<CachedBasis> m_basis;
    ParticleLoad m_load;
    PlateDamping m_damping;
    Real m_dt = 0.0;
    Real m_longest_modal_dt = 0.0;  ///< the longest modal plate step the contacts allow
    CouplingGeometry m_geometry;
    RigidMotion m_rest;  ///< the container's pose on the undeformed plate

    // fill_and_settle
    std::unique_ptr<DemWorld> m_world;
    Wrench m_preload;

    // make_plate_model, preload
    std::unique_ptr<PlateModel> m_plate;
    Real m_w_reference = 0.0;          ///< the centre's displacement at the preload
    Real m_container_reference = 0.0;  ///< the container's height at the preload
    EnergyLedger m_dem_start;
    PlateEnergy m_plate_start;
    // integrate: the first check at which the ledger no longer closed (0: none)
    Index m_unbalanced_step = 0;
    Real m_unbalanced_balance = 0.0;
};

/// The basis (which gives m1, and so the particle count, for every model), lambda, the damping
/// and the time step.
void ImpactRun::set_up() {
    m_kind = m_options.model.value_or(m_config.plate.model);
    m_result.model = m_kind == PlateModelKind::modal       ? "modal"
                     : m_kind == PlateModelKind::full      ? "full"
                     : m_kind == PlateModelKind::surrogate ? "surrogate"
                                                           : "rigid";
    const auto start = Clock::now();
    report("basis", 0.0);
    m_basis.emplace(load_or_compute_basis(m_config));
    const ModalBasis& basis = m_basis->basis;
    m_result.phase_times_s["basis"] = seconds_since(start);
    m_result.basis_from_cache = m_basis->from_cache;
    m_result.m1_kg = basis.m1_kg;
    m_result.f1_hz = basis.frequencies_hz(0);
    m_result.mode_count = static_cast<int>(basis.mode_count());
    // The count the basis's m1 asks for, checked against the cavity again now that m1 is exact.
    check_particle_fit(m_config, basis.m1_kg, true);
    m_load = particle_load(m_config.particles, m_config.materials, basis.m1_kg);
    m_result.particle_count = m_load.count;
    m_result.particle_mass_kg = m_load.particle_mass_kg;
    m_result.mass_ratio = m_load.mass_ratio;
    // The damping law; the full model takes only what it can exactly (plate_damping.hpp),
    // checked here, before any expensive work.
    m_damping = plate_damping(m_config, basis);
    if (m_kind == PlateModelKind::full) {
        (void)full_plate_damping(m_config, basis);
    }
    const bool rayleigh = m_damping.model == DampingModel::rayleigh;
    m_result.rayleigh_alpha = rayleigh ? m_damping.rayleigh.alpha : 0.0;
    m_result.rayleigh_beta = rayleigh ? m_damping.rayleigh.beta : 0.0;
    m_result.damping_model = rayleigh ? "rayleigh" : "modal";
    m_result.modal_damping_ratio = m_damping.zeta_all;
    // The surrogate keeps run's step, so that the ball's contact is resolved as in the coupled
    // run it stands for; it strides while the ball is away (integrate).
    const TimeStepChoice step = choose_time_step(m_config);
    m_dt = step.dt_s;
    m_longest_modal_dt = longest_modal_plate_dt(step.shortest_contact_time_s);
    m_result.dt_s = m_dt;
    m_geometry = coupling_geometry(m_config, basis);
    m_rest.position = m_geometry.container_origin;
}

/// Phases 1-2: the DEM of the impact phase with its settled bed, from the checkpoint when one
/// matches. Without a container (the bare plate) it holds only the ball; its walls are then a
/// placeholder that nothing touches.
void ImpactRun::fill_and_settle() {
    const auto start = Clock::now();
    const ContainerGeometry container = m_config.container
                                            ? ContainerGeometry::from_config(*m_config.container)
                                            : ContainerGeometry::box(1.0, 1.0, 1.0);
    m_world = std::make_unique<DemWorld>(
        m_config.materials, container,
        m_config.container ? m_config.container->wall_material : m_config.plate.material);
    m_world->set_container_motion(m_rest);
    if (surrogate()) {
        // No particles: their effective field on the container, the weight included.
        m_result.preload.force = Vec3(0.0, 0.0, -m_load.total_mass_kg * standard_gravity);
        m_result.phase_times_s["settle"] = 0.0;
        return;
    }
    if (m_load.count > 0) {
        const BedOrigin origin =
            settled_bed_for(m_config, container, m_load.count, m_dt, m_options.reuse_settled_bed,
                            [this] { report("settle", 0.0); });
        add_bed(*m_world, origin.bed, m_rest, m_config.particles);
        m_preload = origin.bed.mean_wrench;
        m_result.bed_from_cache = origin.from_cache;
        m_result.settle_time_s = origin.bed.settle_time_s;
        m_result.settled = origin.bed.at_rest;
    }
    // Fill and settle run together (or not at all, from the checkpoint): one time for both.
    m_result.phase_times_s["settle"] = seconds_since(start);
    m_result.preload = m_preload;
}

/// The effective field's table from the cache or the shaker (phase "shake"), and the modal
/// plate with it.
void ImpactRun::make_surrogate_plate_model() {
    if (!m_config.container || m_load.count == 0) {
        throw InputError(m_config.location_of("plate.model"), "plate.model",
                         "the surrogate model replaces a damper's particles by their effective "
                         "field; the case has no particles");
    }
    const auto start = Clock::now();
    report("shake", 0.0);
    ShakeRunOptions shake_options;
    shake_options.jobs = m_options.shake_jobs;
    shake_options.reuse_settled_bed = m_options.reuse_settled_bed;
    shake_options.stop_requested = m_options.stop_requested;
    const EffectiveFieldSource field =
        load_or_build_effective_field(m_config, m_basis->basis, shake_options);
    m_result.phase_times_s["shake"] = seconds_since(start);
    SurrogateInfo& info = m_result.surrogate.emplace();
    info.table_path = field.path.string();
    info.table_from_cache = field.from_cache;
    info.table_build_s = field.build_time_s;
    info.frequencies_hz = field.table.frequencies_hz;
    info.gammas = field.table.gammas;
    m_plate = make_surrogate_plate(m_basis->basis, m_damping, m_geometry, field.table);
}

void ImpactRun::make_plate_model() {
    if (surrogate()) {
        make_surrogate_plate_model();
        return;
    }
    const auto start = Clock::now();
    if (m_kind == PlateModelKind::full) {
        report("plate setup", 0.0);
    }
    m_plate = make_plate(m_kind, m_config, m_basis->basis, m_damping, m_geometry, m_dt, m_preload,
                         m_options.coupling_rate_limit, m_longest_modal_dt);
    if (m_kind == PlateModelKind::modal) {
        const ModalBasis& basis = m_basis->basis;
        const CoupledModes band =
            case_coupled_modes(m_config, basis, m_dt, m_options.coupling_rate_limit);
        for (const Index i : band.left_out) {
            m_result.modes_left_out_hz.push_back(basis.frequencies_hz(i));
        }
        m_result.left_out_compliance_share = band.static_compliance_share;
    }
    if (m_kind == PlateModelKind::full) {
        m_result.phase_times_s["plate_setup"] = seconds_since(start);
    }
    m_result.plate_substeps = m_plate->substeps();
}

/// Phase 3, and the start of phase 4: container and bed moved rigidly with the preloaded plate,
/// and the ball a small gap above the plate with the speed it has there after its fall, so it
/// strikes at sqrt(2 g H).
void ImpactRun::preload() {
    const auto start = Clock::now();
    DemWorld& world = *m_world;
    const RigidMotion preloaded = m_plate->kinematics().container;
    Particles& particles = world.particles();
    for (Index k = 0; k < particles.size(); ++k) {
        particles.position[k] = preloaded.to_world(m_rest.to_body(particles.position[k]));
        particles.velocity[k] = preloaded.rotation * particles.velocity[k];
    }
    world.set_container_motion(preloaded);
    m_w_reference = m_plate->sensors().center_displacement;
    m_container_reference = preloaded.position.z();

    const ImpactPatch surface = m_plate->kinematics().impact;
    world.set_plate_surface(surface.point(), surface.velocity);
    const ImpactorConfig& impactor = m_config.impactor;
    if (impactor.enabled) {
        const Real radius = impactor.diameter / 2.0;
        const Real gap = std::min(1e-5, 0.5 * impactor.drop_height);
        const Real speed = std::sqrt(2.0 * standard_gravity * (impactor.drop_height - gap));
        world.set_impactor(radius, impactor.material, m_config.plate.material,
                           surface.point() + Vec3(0.0, 0.0, radius + gap), Vec3(0.0, 0.0, -speed));
        m_result.impact_speed_m_s = impact_speed(impactor);
        m_result.energy.input_j = 0.5 * world.impactor()->mass * speed * speed;
    }
    world.evaluate_forces();
    world.reset_energy();
    m_dem_start = world.energy();
    m_plate_start = m_plate->energy();
    m_result.phase_times_s["preload"] = seconds_since(start);
}

void ImpactRun::record() {
    RunSeries& series = m_result.series;
    const DemWorld& world = *m_world;
    const PlateSensors sensors = m_plate->sensors();
    series.t_s.push_back(static_cast<Real>(m_result.steps) * m_dt);
    series.w_center_m.push_back(sensors.center_displacement - m_w_reference);
    series.v_center_m_s.push_back(sensors.center_velocity);
    const auto& ball = world.impactor();
    series.impactor_height_m.push_back(
        ball ? ball->position.z() - ball->radius - m_config.plate.thickness / 2.0 : 0.0);
    series.impactor_speed_m_s.push_back(ball ? ball->velocity.z() : 0.0);
    series.container_w_m.push_back(world.container_motion().position.z() - m_container_reference);
    const auto* field = dynamic_cast<const SurrogatePlate*>(m_plate.get());
    series.particle_kinetic_j.push_back(field ? field->bed_energy().kinetic
                                              : particle_kinetic_energy(world.particles()));
    series.impact_force_n.push_back(impact_force_n(world));
    const std::span<const Real> q = m_plate->reduced_coordinates();
    const auto columns =
        std::min(q.size(), static_cast<std::size_t>(std::max(0, m_options.modal_columns)));
    if (columns > 0) {
        series.modal_coordinates.emplace_back(q.begin(), q.begin() + columns);
    }
}

/// The impact phase's DEM steps: the duration, and for a sub-cycled plate up to the next whole
/// plate step, where its state and energy are its step's (at most a plate step past the
/// duration).
Index ImpactRun::planned_steps() const {
    const auto steps = static_cast<Index>(std::ceil(m_config.time.duration / m_dt - 1e-9));
    const Index substeps = m_result.plate_substeps;
    return substeps > 1 ? (steps + substeps - 1) / substeps * substeps : steps;
}

/// Phase 4: the staggered coupling loop (plate/plate_model.hpp, "Timing"), until the duration,
/// a failure (the series so far is kept) or a stop request.
void ImpactRun::integrate() {
    const auto start = Clock::now();
    DemWorld& world = *m_world;
    PlateModel& plate = *m_plate;
    const Index total_steps = planned_steps();
    const Index output_every =
        std::max<Index>(1, static_cast<Index>(std::llround(m_config.time.output_interval / m_dt)));
    const Index progress_every = std::max<Index>(1, total_steps / 100);
    const Index frame_every =
        m_options.frame && m_options.frame_interval_s > 0.0
            ? std::max<Index>(1,
                              static_cast<Index>(std::llround(m_options.frame_interval_s / m_dt)))
            : 0;
    const Real impact_horizon_s = plate.impact_look_ahead_steps() * m_dt;
    reserve_rows(m_result.series, static_cast<std::size_t>(total_steps / output_every + 2));
    record();
    try {
        if (frame_every > 0) {
            m_options.frame(0.0, world, plate);
        }
    } catch (const RunError& error) {
        m_result.status = RunStatus::failed;
        m_result.error = error.what();
    }
    ImpactTracker impacts(0.25 / m_result.f1_hz);
    ImpactContacts contacts;
    if (const auto& ball = world.impactor()) {
        // The state at t = 0: the ball's speed before a contact that begins in the first step.
        contacts.observe(0.0, m_dt, impact_force_n(world), ball->velocity.z());
    }
    PlateTimeSampler plate_time;
    PlateLoads previous_loads{world.container_wrench(), world.plate_force()};
    // The surrogate strides over whole output intervals while the ball is away (no particle
    // to resolve: the plate's step is exact and the ball's flight ballistic), and steps with
    // the DEM from two intervals before the ball strikes.
    const Real stride_horizon_s = 2.0 * static_cast<Real>(output_every) * m_dt;
    Index next_progress = progress_every;
    try {
        for (Index s = 0; s < total_steps && m_result.status == RunStatus::completed;) {
            Index stride = 1;
            if (surrogate() && !impact_imminent(world, plate, stride_horizon_s)) {
                stride = std::min(output_every - s % output_every, total_steps - s);
                if (frame_every > 0) {
                    stride = std::min(stride, frame_every - s % frame_every);
                }
            }
            const Real step_dt = static_cast<Real>(stride) * m_dt;
            const PlateLoads current{world.container_wrench(), world.plate_force()};
            const PlateLoads held = midpoint_extrapolation(current, previous_loads);
            previous_loads = current;
            if (impact_horizon_s > 0.0) {
                plate.set_impact_imminent(impact_imminent(world, plate, impact_horizon_s));
            }
            s += stride;
            if (surrogate()) {
                plate.advance(held, step_dt);  // its strides would skip the sampled windows
            } else {
                plate_time.time_step(s, [&] { plate.advance(held, step_dt); });
            }
            const PlateKinematics& kinematics = plate.kinematics();
            world.set_container_motion(kinematics.container);
            world.set_plate_surface(kinematics.impact.point(), kinematics.impact.velocity);
            world.step(step_dt);
            m_result.steps = s;
            if (!surrogate()) {
                plate_time.end_step(s);
            }

            const Real now = static_cast<Real>(s) * m_dt;
            impacts.observe(now, world.plate_force().squaredNorm() > 0.0,
                            world.impactor() ? world.impactor()->velocity.z() : 0.0);
            if (const auto& ball = world.impactor()) {
                contacts.observe(now, step_dt, impact_force_n(world), ball->velocity.z());
            }
            if (s % output_every == 0) {
                check_state(world, plate, s, now);
                check_energy(s, now);
                record();
            }
            if (frame_every > 0 && s % frame_every == 0) {
                m_options.frame(now, world, plate);
            }
            if (s >= next_progress) {
                report("impact", static_cast<Real>(s) / static_cast<Real>(total_steps));
                next_progress += progress_every;
            }
            if (m_options.stop_requested && m_options.stop_requested->load()) {
                m_result.status = RunStatus::interrupted;
                m_result.error = "interrupted at step " + std::to_string(s) +
                                 " (t = " + std::to_string(now) + " s)";
                break;
            }
        }
    } catch (const RunError& error) {
        m_result.status = RunStatus::failed;
        m_result.error = error.what();
    }
    m_result.impact_times_s = impacts.impact_times_s();
    m_result.rebound_speed_m_s = impacts.rebound_speed_m_s();
    m_result.impact_contacts = contacts.records();
    const Real impact_seconds = seconds_since(start);
    m_result.phase_times_s["impact"] = impact_seconds;
    // The surrogate's loop is its plate's, bar one ballistic ball.
    m_result.plate_time_s = surrogate() ? impact_seconds : plate_time.share() * impact_seconds;
    if (impact_seconds > 0.0 && m_load.count > 0 && !surrogate()) {
        m_result.particle_steps_per_s =
            static_cast<Real>(m_load.count) * static_cast<Real>(m_result.steps) / impact_seconds;
    }
}

/// The impact phase's departures from the models' validity that do not stop it: too few steps
/// per contact, an energy ledger that does not close, a plate deflection linear theory does not
/// hold at, a ball that sinks into the plate deeper than its thickness.
std::vector<std::string> ImpactRun::validity_warnings() const {
    std::vector<std::string> warnings;
    const ContactWatch& watch = m_world->contact_watch();
    const Real steps_per_contact = m_result.fewest_steps_per_contact;
    if (steps_per_contact < min_steps_per_contact) {
        warnings.push_back(fmt::format(
            "only {:.3g} steps per contact (fewer than {:g}): the {} contact that began at step "
            "{} (t = {:.6g} s) lasts about {:.3g} s at dt = {:.3g} s; its restitution and "
            "energy are not resolved (raise time.max_contact_speed or lower time.dt)",
            steps_per_contact, min_steps_per_contact, watch.shortest_contact_kind,
            watch.shortest_contact_step, watch.shortest_contact_at_s, watch.shortest_contact_time_s,
            m_dt));
    }
    const Real balance = m_result.energy.balance_relative_error;
    if (balance > max_energy_balance_error) {
        warnings.push_back(fmt::format(
            "the energy balance closes only to {:.3g} of the input (more than {:g}) at the end "
            "(step {}, t = {:.6g} s; first past {:g} at step {}, t = {:.6g} s, by {:.3g}): "
            "energy was created or lost unbooked, usually by too coarse a time step",
            balance, max_energy_balance_error, m_result.steps,
            static_cast<Real>(m_result.steps) * m_dt, max_energy_balance_error,
            m_unbalanced_step > 0 ? m_unbalanced_step : m_result.steps,
            static_cast<Real>(m_unbalanced_step > 0 ? m_unbalanced_step : m_result.steps) * m_dt,
            m_unbalanced_step > 0 ? m_unbalanced_balance : balance));
    }
    if (m_result.left_out_compliance_share > max_left_out_compliance_share) {
        std::string frequencies;
        for (const Real f : m_result.modes_left_out_hz) {
            frequencies += (frequencies.empty() ? "" : ", ") + fmt::format("{:.0f}", f);
        }
        warnings.push_back(fmt::format(
            "the modal plate leaves out {} basis vectors ({} Hz) that move against the ball's "
            "contact faster than the coupling follows at dt = {:.3g} s (plate/coupled_modes.hpp); "
            "they held {:.3g} of the impact patch's static compliance",
            m_result.modes_left_out_hz.size(), frequencies, m_dt,
            m_result.left_out_compliance_share));
    }
    const Real thickness = m_config.plate.thickness;
    const std::vector<Real>& w = m_result.series.w_center_m;
    const auto deepest = std::max_element(w.begin(), w.end(),
                                          [](Real a, Real b) { return std::abs(a) < std::abs(b); });
    if (deepest != w.end() && std::abs(*deepest) > max_deflection_over_thickness * thickness) {
        warnings.push_back(fmt::format(
            "the plate's centre deflects {:.4g} m at t = {:.6g} s, {:.3g} of its thickness "
            "{:.4g} m (more than {:g}): linear plate theory does not hold there",
            std::abs(*deepest), m_result.series.t_s[static_cast<std::size_t>(deepest - w.begin())],
            std::abs(*deepest) / thickness, thickness, max_deflection_over_thickness));
    }
    if (m_result.surrogate) {
        surrogate_warnings(*m_result.surrogate, warnings);
    }
    if (watch.deepest_plate_overlap_m > thickness) {
        warnings.push_back(fmt::format(
            "the ball sinks {:.4g} m into the plate, more than its thickness {:.4g} m: a "
            "Hertz contact on a half-space does not describe it",
            watch.deepest_plate_overlap_m, thickness));
    }
    long_contact_warnings(warnings);
    return warnings;
}

/// A contact longer than the modal plate's impact residual's window leaves what the residual
/// was fitted to (modal/impact_residual.hpp): the run warns of it.
void ImpactRun::long_contact_warnings(std::vector<std::string>& warnings) const {
    const ModalBasis& basis = m_basis->basis;
    if (m_kind != PlateModelKind::modal || basis.impact_residual.empty()) {
        return;
    }
    const Real window_s = basis.impact_residual.window_s;
    for (const ImpactContact& contact : m_result.impact_contacts) {
        if (contact.duration_s > window_s) {
            warnings.push_back(
                "the contact at t = " + std::to_string(contact.start_s) + " s lasted " +
                std::to_string(contact.duration_s * 1e6) +
                " us, longer than the impact residual's window of " +
                std::to_string(window_s * 1e6) +
                " us (modes.impact_residual_window): the plate under the ball is approximate "
                "past it");
        }
    }
}

/// The energy ledger of the whole system since the start of the impact phase.
RunEnergy ImpactRun::energy_now() const {
    const EnergyLedger dem = m_world->energy();
    const PlateEnergy plate_energy = m_plate->energy();
    RunEnergy energy;
    energy.input_j = m_result.energy.input_j;
    energy.kinetic_j = dem.kinetic() + plate_energy.kinetic;
    energy.potential_j = dem.potential - m_dem_start.potential;
    energy.strain_j =
        (plate_energy.strain - m_plate_start.strain) + (dem.elastic - m_dem_start.elastic);
    energy.dissipated_contact_j =
        dem.normal_damping + dem.tangential_damping - dem.tangential_stiffening + dem.separation;
    energy.dissipated_friction_j = dem.friction;
    energy.dissipated_rayleigh_j =
        plate_energy.dissipated_rayleigh - m_plate_start.dissipated_rayleigh;
    energy.truncated_band_j = plate_energy.truncated_band - m_plate_start.truncated_band;
    Real bed_now = 0.0;
    if (const auto* field = dynamic_cast<const SurrogatePlate*>(m_plate.get())) {
        // The effective bed's share, by its definition (plate/surrogate_plate.hpp).
        const EffectiveBedEnergy bed = field->bed_energy();
        energy.kinetic_j += bed.kinetic;
        energy.potential_j += bed.potential;
        energy.dissipated_contact_j += bed.dissipated;
        bed_now = bed.kinetic + bed.potential + bed.dissipated;
    }
    const Real start = m_dem_start.mechanical() + m_plate_start.kinetic + m_plate_start.strain;
    const Real now = dem.mechanical() + plate_energy.kinetic + plate_energy.strain +
                     dem.dissipated() + energy.dissipated_rayleigh_j + energy.truncated_band_j +
                     bed_now;
    // Relative to the ball's energy; without a ball, to all the energy that changed hands.
    const Real exchanged = energy.kinetic_j + std::abs(energy.potential_j) +
                           std::abs(energy.strain_j) + energy.dissipated_contact_j +
                           energy.dissipated_friction_j + energy.dissipated_rayleigh_j +
                           energy.truncated_band_j;
    const Real scale = energy.input_j > 0.0 ? energy.input_j : exchanged;
    energy.created_relative = scale > 0.0 ? (now - start) / scale : 0.0;
    energy.balance_relative_error = std::abs(energy.created_relative);
    return energy;
}

/// At an output step: notes the first step at which the ledger no longer closes, and stops
/// the run where energy is being created (a coupling or an integration gone unstable), naming
/// the step, the time and where the energy went.
void ImpactRun::check_energy(Index step, Real time) {
    const RunEnergy energy = energy_now();
    if (m_unbalanced_step == 0 && energy.balance_relative_error > max_energy_balance_error) {
        m_unbalanced_step = step;
        m_unbalanced_balance = energy.balance_relative_error;
    }
    if (!(energy.created_relative <= max_energy_created)) {
        const PlateEnergy plate = m_plate->energy();
        const Real plate_gain =
            plate.kinetic + plate.strain - m_plate_start.kinetic - m_plate_start.strain;
        const Real dem_gain = m_world->energy().mechanical() - m_dem_start.mechanical();
        const std::string holder = m_plate->energy_holder();
        throw RunError(fmt::format(
            "step {} (t = {:.6g} s): the energy balance is off by {:.3g} times the input "
            "(energy created, more than {:g}): the {} plate gained {:.4g} J{}, the ball and "
            "particles {:.4g} J; the coupling or the time step is unstable",
            step, time, energy.created_relative, max_energy_created, m_plate->name(), plate_gain,
            holder.empty() ? std::string() : " (" + holder + ")", dem_gain));
    }
}

/// The energy ledger of the whole system since the start of the impact phase, and what the
/// plate's solver cost.
RunResult ImpactRun::summarise() {
    m_result.full_plate = m_plate->solver_stats();
    m_result.energy = energy_now();
    if (const auto* field = dynamic_cast<const SurrogatePlate*>(m_plate.get())) {
        SurrogateInfo& info = *m_result.surrogate;
        info.largest_gamma = field->largest_gamma();
        info.share_beyond_table = field->share_beyond_table();
        const DescribingFunction& describing = field->describing_function();
        info.lowest_frequency_hz = describing.lowest_measured_hz();
        info.highest_frequency_hz = describing.highest_measured_hz();
        info.share_frequency_clamped = describing.half_periods() > 0
                                           ? static_cast<Real>(describing.clamped_half_periods()) /
                                                 static_cast<Real>(describing.half_periods())
                                           : 0.0;
        info.bed_dissipated_j = field->bed_energy().dissipated;
    }
    m_result.fewest_steps_per_contact = m_world->contact_watch().shortest_contact_time_s / m_dt;
    m_result.warnings = validity_warnings();
    m_result.wall_time_s = seconds_since(m_run_start);
    return std::move(m_result);
}

}  // namespace

std::string_view to_string(RunStatus status) {
    switch (status) {
        case RunStatus::completed:
            return "completed";
        case RunStatus::interrupted:
            return "interrupted";
        case RunStatus::failed:
            return "failed";
    }
    return "unknown";
}

RunResult run_impact(const CaseConfig& config, const RunOptions& options) {
    ImpactRun run(config, options);
    run.set_up();
    run.fill_and_settle();
    run.make_plate_model();
    run.preload();
    run.integrate();
    return run.summarise();
}

}  // namespace pdamp
