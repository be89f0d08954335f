#include "pdamp/sim/impact_run.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/timing.hpp"
#include "pdamp/dem/container.hpp"
#include "pdamp/dem/settle.hpp"
#include "pdamp/dem/world.hpp"
#include "pdamp/modal/modal_basis.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/plate/full_plate.hpp"
#include "pdamp/plate/modal_plate.hpp"
#include "pdamp/plate/rigid_plate.hpp"
#include "pdamp/sim/case_estimates.hpp"
#include "pdamp/sim/settled_bed.hpp"
#include "pdamp/sim/time_share.hpp"
#include "pdamp/sim/time_step_choice.hpp"

namespace pdamp {
namespace {

using Clock = std::chrono::steady_clock;

/// Where the coupling points sit on the undeformed plate. The container hangs under the plate
/// centre, its lid bonded to the bottom face: the cavity centre lies a wall and half the
/// cavity below the face's centre. The basis gives the container patch's motion at the
/// patch's weighted centroid (the face centre on a symmetric mesh).
ModalPlateGeometry plate_geometry(const CaseConfig& config, const ModalBasis& basis) {
    const Real half_thickness = config.plate.thickness / 2.0;
    ModalPlateGeometry geometry;
    geometry.container_patch_point =
        basis.container.size() > 0 ? basis.container_reference : Vec3(0.0, 0.0, -half_thickness);
    geometry.container_origin = Vec3(0.0, 0.0, -half_thickness);
    if (config.container) {
        geometry.container_origin.z() -=
            config.container->wall_thickness + config.container->inner_height / 2.0;
    }
    geometry.impact_rest_point = Vec3(config.impactor.x, config.impactor.y, half_thickness);
    return geometry;
}

RayleighDamping rayleigh_damping(const CaseConfig& config, const ModalBasis& basis) {
    if (!config.damping.zeta) {
        return {config.damping.alpha, config.damping.beta};
    }
    const auto [i, j] = config.damping.zeta_modes;
    if (std::max(i, j) > basis.mode_count()) {
        throw InputError(config.location_of("damping.zeta_modes"), "damping.zeta_modes",
                         "mode " + std::to_string(std::max(i, j)) + " is beyond the " +
                             std::to_string(basis.mode_count()) + " modes of the basis");
    }
    const auto& zeta = *config.damping.zeta;
    return RayleighDamping::from_ratios(std::sqrt(basis.eigenvalues(i - 1)), zeta[0],
                                        std::sqrt(basis.eigenvalues(j - 1)), zeta[1]);
}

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
    if (const auto* modal = dynamic_cast<const ModalPlate*>(&plate)) {
        for (Index i = 0; i < modal->mode_count(); ++i) {
            if (!std::isfinite(modal->modal_coordinates()(i))) {
                throw RunError(where() + "mode " + std::to_string(i + 1) +
                               " has a non-finite coordinate");
            }
        }
    }
}

/// Fills the container at rest and settles the bed; the preload is the bed's wrench averaged
/// over a millisecond at rest, so the contact chatter of a resting bed does not set the plate
/// ringing.
SettledBed settle_bed(const CaseConfig& config, const ContainerGeometry& container, int count,
                      Real dt) {
    DemWorld world(config.materials, container, config.container->wall_material);
    world.fill(count, config.particles.diameter / 2.0, config.particles.material,
               config.particles.seed);
    const SettleResult settled =
        settle(world, {.dt = dt, .max_time = std::max(config.time.settle_time, dt)});
    RigidPlate fixed;
    const auto averaging_steps = static_cast<Index>(std::ceil(1e-3 / dt));
    for (Index s = 0; s < averaging_steps; ++s) {
        fixed.advance({world.container_wrench(), Vec3::Zero()}, dt);
        world.step(dt);
    }
    SettledBed bed;
    const Particles& p = world.particles();
    bed.position = p.position;
    bed.velocity = p.velocity;
    bed.angular_velocity = p.angular_velocity;
    bed.mean_wrench = fixed.mean_container_wrench();
    bed.settle_time_s = settled.time;
    bed.at_rest = settled.at_rest;
    return bed;
}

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
/// overhead in every timed plate step, subtracted from the plate's time (about 40 ns on a
/// virtual machine, against a plate step of about 100 ns).
Real empty_clock_interval_s() {
    std::array<Real, 255> intervals{};
    for (Real& interval : intervals) {
        const auto start = Clock::now();
        interval = seconds_since(start);
    }
    std::nth_element(intervals.begin(), intervals.begin() + 127, intervals.end());
    return intervals[127];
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

/// DEM steps a plate step of about plate_dt (0: one); at least one.
int substeps_of(Real plate_dt, Real dt) {
    return std::max(1, static_cast<int>(std::llround(plate_dt / dt)));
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
    const auto run_start = Clock::now();
    const auto report = [&](const std::string& phase, Real fraction) {
        if (options.progress) {
            options.progress({phase, fraction});
        }
    };
    RunResult result;
    const PlateModelKind kind = options.model.value_or(config.plate.model);
    result.model = kind == PlateModelKind::modal  ? "modal"
                   : kind == PlateModelKind::full ? "full"
                                                  : "rigid";

    // The basis gives m1, and so the particle count, for every model.
    auto phase_start = Clock::now();
    report("basis", 0.0);
    const CachedBasis cached = load_or_compute_basis(config);
    const ModalBasis& basis = cached.basis;
    result.phase_times_s["basis"] = seconds_since(phase_start);
    result.m1_kg = basis.m1_kg;
    result.f1_hz = basis.frequencies_hz(0);
    result.mode_count = static_cast<int>(basis.mode_count());
    const ParticleLoad load = particle_load(config.particles, config.materials, basis.m1_kg);
    result.particle_count = load.count;
    result.particle_mass_kg = load.particle_mass_kg;
    result.mass_ratio = load.mass_ratio;
    const RayleighDamping damping = rayleigh_damping(config, basis);
    result.rayleigh_alpha = damping.alpha;
    result.rayleigh_beta = damping.beta;
    const TimeStepChoice step_choice = choose_time_step(config);
    const Real dt = step_choice.dt_s;
    result.dt_s = dt;

    // The DEM of the impact phase. Without a container (the bare plate) it holds only the ball;
    // its walls are then a placeholder that nothing touches.
    phase_start = Clock::now();
    const ModalPlateGeometry geometry = plate_geometry(config, basis);
    const ContainerGeometry container = config.container
                                            ? ContainerGeometry::from_config(*config.container)
                                            : ContainerGeometry::box(1.0, 1.0, 1.0);
    DemWorld world(config.materials, container,
                   config.container ? config.container->wall_material : config.plate.material);
    RigidMotion rest;
    rest.position = geometry.container_origin;
    world.set_container_motion(rest);
    Wrench preload;
    if (load.count > 0) {
        // 1-3. Fill, settle, and the bed's mean wrench: from the checkpoint when one matches.
        const Real settle_dt = settling_time_step(config, dt);
        const std::uint64_t bed_hash = settled_bed_hash(config, load.count, dt);
        const std::filesystem::path bed_path = settled_bed_cache_path(bed_hash);
        std::optional<SettledBed> bed;
        if (options.reuse_settled_bed) {
            bed = read_settled_bed(bed_path, bed_hash);
        }
        result.bed_from_cache = bed.has_value();
        if (!bed) {
            report("settle", 0.0);
            bed = settle_bed(config, container, load.count, settle_dt);
            try {
                write_settled_bed(bed_path, bed_hash, *bed);
            } catch (const RunError&) {
                // A cache that cannot be written costs the next run a settling, nothing more.
            }
        }
        const Real radius = config.particles.diameter / 2.0;
        for (std::size_t k = 0; k < bed->position.size(); ++k) {
            const Index i = world.add_particle(rest.to_world(bed->position[k]), radius,
                                               config.particles.material);
            world.particles().velocity[i] = bed->velocity[k];
            world.particles().angular_velocity[i] = bed->angular_velocity[k];
        }
        preload = bed->mean_wrench;
        result.settle_time_s = bed->settle_time_s;
        result.settled = bed->at_rest;
    }
    // Fill and settle run together (or not at all, from the checkpoint): one time for both.
    result.phase_times_s["settle"] = seconds_since(phase_start);
    result.preload = preload;

    phase_start = Clock::now();
    std::unique_ptr<PlateModel> plate;
    Real impact_horizon_s = 0.0;  ///< how far ahead the plate wants to know of an impact
    if (kind == PlateModelKind::modal) {
        result.plate_substeps = substeps_of(config.time.modal_dt, dt);
        // The Hermite interpolant within a plate step follows a vector to (w H)^4 / 384 of its
        // share; past w H = 1 (a sixth of its period) it no longer does.
        const Real omega_max = std::sqrt(basis.eigenvalues.maxCoeff());
        const Real plate_dt = result.plate_substeps * dt;
        if (result.plate_substeps > 1 && omega_max * plate_dt > 1.0) {
            throw InputError(config.location_of("time.modal_dt"), "time.modal_dt",
                             "a plate step of " + std::to_string(plate_dt * 1e6) +
                                 " us is over a sixth of the basis's shortest period; "
                                 "expected at most " +
                                 std::to_string(1e6 / omega_max) + " us (or 0)");
        }
        // The DEM sees the container on one pose ramp a plate step, and on the interpolant
        // every DEM step while the ball is on the plate or about to strike it (look-ahead: two
        // plate steps) (modal_plate.hpp, "Pose ramps").
        auto modal = std::make_unique<ModalPlate>(basis, damping, geometry, result.plate_substeps,
                                                  result.plate_substeps);
        if (modal->pose_interval() > 1) {
            impact_horizon_s = 2.0 * plate_dt;
        }
        modal->set_static_state({preload, Vec3::Zero()});
        plate = std::move(modal);
    } else if (kind == PlateModelKind::full) {
        // The full mesh the basis was computed on; the FEM step a whole number of DEM steps.
        report("plate setup", 0.0);
        const auto setup_start = Clock::now();
        // A FEM step of one DEM step holds the load of the step's start over it, with no
        // in-step response to the current load: an explicit coupling, which the stiff local
        // response of the impact patch under the ball makes unstable. From two on, each
        // sub-step's predicted end responds to its own load.
        const auto fem_substeps = [&](Real fem_dt, const char* key) {
            const int n = substeps_of(fem_dt, dt);
            if (n < 2) {
                throw InputError(config.location_of(std::string("time.") + key),
                                 std::string("time.") + key,
                                 "a FEM step of one DEM step is unstable at the impact patch; "
                                 "expected at least two DEM steps: from " +
                                     std::to_string(1.5 * dt * 1e6) +
                                     " us on (it is rounded to whole DEM steps of " +
                                     std::to_string(dt * 1e6) + " us)");
            }
            return n;
        };
        // With impact steps, the usual step is a whole number of them (full_plate.hpp).
        int substeps = fem_substeps(config.time.full_dt, "full_dt");
        int impact_substeps = 0;
        if (config.time.full_impact_dt > 0.0) {
            impact_substeps = fem_substeps(config.time.full_impact_dt, "full_impact_dt");
            substeps = substeps_of(static_cast<Real>(substeps), impact_substeps) * impact_substeps;
        }
        result.plate_substeps = substeps;
        auto full = std::make_unique<FullPlate>(
            assemble_plate_system(config), damping, geometry,
            FullPlateOptions{.dt = dt, .substeps = substeps, .impact_substeps = impact_substeps});
        full->set_static_state({preload, Vec3::Zero()});
        result.phase_times_s["plate_setup"] = seconds_since(setup_start);
        result.fem_dt_s = full->fem_dt();
        result.impact_fem_dt_s = full->impact_fem_dt();
        // The look-ahead: two of its usual steps, so that the step during which the ball
        // lands is already the impact's.
        impact_horizon_s = 2.0 * full->fem_dt();
        result.fem_substeps = substeps;
        plate = std::move(full);
    } else {
        plate = std::make_unique<RigidPlate>(rest, geometry.impact_rest_point);
    }
    // Container and bed move with the preloaded plate, rigidly.
    const RigidMotion preloaded = plate->kinematics().container;
    Particles& particles = world.particles();
    for (Index k = 0; k < particles.size(); ++k) {
        particles.position[k] = preloaded.to_world(rest.to_body(particles.position[k]));
        particles.velocity[k] = preloaded.rotation * particles.velocity[k];
    }
    world.set_container_motion(preloaded);
    const Real w_reference = plate->sensors().center_displacement;
    const Real container_reference = preloaded.position.z();

    // 4. The ball starts a small gap above the plate with the speed it has there after its
    // fall, so it strikes at sqrt(2 g H).
    const ImpactPatch surface = plate->kinematics().impact;
    world.set_plate_surface(surface.point(), surface.velocity);
    Real ball_mass = 0.0;
    if (config.impactor.enabled) {
        const Real radius = config.impactor.diameter / 2.0;
        const Real gap = std::min(1e-5, 0.5 * config.impactor.drop_height);
        const Real speed = std::sqrt(2.0 * standard_gravity * (config.impactor.drop_height - gap));
        world.set_impactor(radius, config.impactor.material, config.plate.material,
                           surface.point() + Vec3(0.0, 0.0, radius + gap), Vec3(0.0, 0.0, -speed));
        ball_mass = world.impactor()->mass;
        result.impact_speed_m_s = impact_speed(config.impactor);
        result.energy.input_j = 0.5 * ball_mass * speed * speed;
    }
    world.evaluate_forces();
    world.reset_energy();
    const EnergyLedger dem_start = world.energy();
    const PlateEnergy plate_start = plate->energy();
    result.phase_times_s["preload"] = seconds_since(phase_start);

    // The impact phase.
    phase_start = Clock::now();
    const auto* modal = dynamic_cast<const ModalPlate*>(plate.get());
    const int modal_columns =
        modal ? static_cast<int>(std::min<Index>(options.modal_columns, modal->mode_count())) : 0;
    const auto record = [&] {
        RunSeries& series = result.series;
        const PlateSensors sensors = plate->sensors();
        series.t_s.push_back(static_cast<Real>(result.steps) * dt);
        series.w_center_m.push_back(sensors.center_displacement - w_reference);
        series.v_center_m_s.push_back(sensors.center_velocity);
        const auto& ball = world.impactor();
        series.impactor_height_m.push_back(
            ball ? ball->position.z() - ball->radius - config.plate.thickness / 2.0 : 0.0);
        series.impactor_speed_m_s.push_back(ball ? ball->velocity.z() : 0.0);
        series.container_w_m.push_back(world.container_motion().position.z() - container_reference);
        series.particle_kinetic_j.push_back(particle_kinetic_energy(world.particles()));
        if (modal_columns > 0) {
            const VecX& q = modal->modal_coordinates();
            series.modal_coordinates.emplace_back(q.data(), q.data() + modal_columns);
        }
    };

    auto total_steps = static_cast<Index>(std::ceil(config.time.duration / dt - 1e-9));
    if (result.plate_substeps > 1) {
        // A sub-cycled plate's state and energy are its step's at whole plate steps: the run
        // ends on one (at most a plate step past the duration).
        total_steps = (total_steps + result.plate_substeps - 1) / result.plate_substeps *
                      result.plate_substeps;
    }
    const Index output_every =
        std::max<Index>(1, static_cast<Index>(std::llround(config.time.output_interval / dt)));
    const Index progress_every = std::max<Index>(1, total_steps / 100);
    record();
    const Index frame_every =
        options.frame && options.frame_interval_s > 0.0
            ? std::max<Index>(1, static_cast<Index>(std::llround(options.frame_interval_s / dt)))
            : 0;
    try {
        if (frame_every > 0) {
            options.frame(0.0, world, *plate);
        }
    } catch (const RunError& error) {
        result.status = RunStatus::failed;
        result.error = error.what();
    }
    bool in_contact = false;
    Real last_separation = 0.0;
    const Real min_flight = 0.25 / result.f1_hz;
    SampledTimeShare plate_share(empty_clock_interval_s());
    Real window_plate_s = 0.0;
    Clock::time_point window_start;
    PlateLoads previous_loads{world.container_wrench(), world.plate_force()};
    try {
        for (Index s = 1; s <= total_steps && result.status == RunStatus::completed; ++s) {
            // The plate holds the DEM's loads over its step. Those of the step's start lag the
            // motion by half a step, a first-order error in the work exchanged; extrapolating to
            // the middle of the step, 1.5 L_n - 0.5 L_{n-1}, makes the coupling second order.
            const PlateLoads current{world.container_wrench(), world.plate_force()};
            const PlateLoads held = midpoint_extrapolation(current, previous_loads);
            previous_loads = current;
            // The plate's share of the time is sampled, over windows of 64 consecutive steps in
            // every 1024 (all phases of a sub-cycled plate step): a clock read costs some
            // 20 ns, the plate's step 100 ns, so timing every step would double what it
            // measures (sim/time_share.hpp).
            const Index window_step = s % 1024;
            const bool timed = window_step < 64;
            if (window_step == 0) {
                window_start = Clock::now();
                window_plate_s = 0.0;
            }
            if (impact_horizon_s > 0.0) {
                plate->set_impact_imminent(impact_imminent(world, *plate, impact_horizon_s));
            }
            const auto plate_start_time = timed ? Clock::now() : Clock::time_point{};
            plate->advance(held, dt);
            const PlateKinematics& kinematics = plate->kinematics();
            if (timed) {
                window_plate_s += seconds_since(plate_start_time);
            }
            world.set_container_motion(kinematics.container);
            world.set_plate_surface(kinematics.impact.point(), kinematics.impact.velocity);
            world.step(dt);
            result.steps = s;
            if (window_step == 63) {
                plate_share.add_window(window_plate_s, seconds_since(window_start), 64);
            }

            // Contacts are grouped into impacts: the ball chatters on the plate within one
            // impact, and strikes anew only after a flight of a quarter period of mode 1.
            const bool touching = world.plate_force().squaredNorm() > 0.0;
            const Real now = static_cast<Real>(s) * dt;
            if (touching && !in_contact &&
                (result.impact_times_s.empty() || now - last_separation >= min_flight)) {
                result.impact_times_s.push_back(now);
            }
            if (in_contact && !touching) {
                last_separation = now;
                if (result.impact_times_s.size() == 1) {
                    result.rebound_speed_m_s = world.impactor()->velocity.z();
                }
            }
            in_contact = touching;
            if (s % output_every == 0) {
                check_state(world, *plate, s, static_cast<Real>(s) * dt);
                record();
            }
            if (frame_every > 0 && s % frame_every == 0) {
                options.frame(static_cast<Real>(s) * dt, world, *plate);
            }
            if (s % progress_every == 0) {
                report("impact", static_cast<Real>(s) / static_cast<Real>(total_steps));
            }
            if (options.stop_requested && options.stop_requested->load()) {
                result.status = RunStatus::interrupted;
                result.error = "interrupted at step " + std::to_string(s) +
                               " (t = " + std::to_string(static_cast<Real>(s) * dt) + " s)";
                break;
            }
        }
    } catch (const RunError& error) {
        result.status = RunStatus::failed;
        result.error = error.what();
    }
    const Real impact_seconds = seconds_since(phase_start);
    result.phase_times_s["impact"] = impact_seconds;
    result.plate_time_s = plate_share.share() * impact_seconds;
    if (const auto* full = dynamic_cast<const FullPlate*>(plate.get())) {
        const FullPlateStats& stats = full->stats();
        result.full_plate = RunFullPlateStats{
            stats.dofs,        stats.nnz_factor, stats.fem_steps,      stats.impact_fem_steps,
            stats.factorise_s, stats.solve_s,    stats.matrix_vector_s};
    }
    if (impact_seconds > 0.0 && load.count > 0) {
        result.particle_steps_per_s =
            static_cast<Real>(load.count) * static_cast<Real>(result.steps) / impact_seconds;
    }

    // The energy ledger of the whole system since the start of the impact phase.
    const EnergyLedger dem = world.energy();
    const PlateEnergy plate_energy = plate->energy();
    RunEnergy& energy = result.energy;
    energy.kinetic_j = dem.kinetic() + plate_energy.kinetic;
    energy.potential_j = dem.potential - dem_start.potential;
    energy.strain_j =
        (plate_energy.strain - plate_start.strain) + (dem.elastic - dem_start.elastic);
    energy.dissipated_contact_j =
        dem.normal_damping + dem.tangential_damping - dem.tangential_stiffening + dem.separation;
    energy.dissipated_friction_j = dem.friction;
    energy.dissipated_rayleigh_j =
        plate_energy.dissipated_rayleigh - plate_start.dissipated_rayleigh;
    const Real start = dem_start.mechanical() + plate_start.kinetic + plate_start.strain;
    const Real now = dem.mechanical() + plate_energy.kinetic + plate_energy.strain +
                     dem.dissipated() + energy.dissipated_rayleigh_j;
    // Relative to the ball's energy; without a ball, to all the energy that changed hands.
    const Real exchanged = energy.kinetic_j + std::abs(energy.potential_j) +
                           std::abs(energy.strain_j) + energy.dissipated_contact_j +
                           energy.dissipated_friction_j + energy.dissipated_rayleigh_j;
    const Real scale = energy.input_j > 0.0 ? energy.input_j : exchanged;
    energy.balance_relative_error = scale > 0.0 ? std::abs(now - start) / scale : 0.0;

    result.wall_time_s = seconds_since(run_start);
    return result;
}

}  // namespace pdamp
