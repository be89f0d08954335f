#include "pdamp/sim/shake_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "pdamp/core/constants.hpp"
#include "pdamp/core/error.hpp"
#include "pdamp/core/timing.hpp"
#include "pdamp/dem/container.hpp"
#include "pdamp/dem/world.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/sim/bed_phase.hpp"
#include "pdamp/sim/time_step_choice.hpp"

namespace pdamp {
namespace {

using Clock = std::chrono::steady_clock;

Vec3 unit_vector(ShakeDirection direction) {
    switch (direction) {
        case ShakeDirection::x:
            return Vec3::UnitX();
        case ShakeDirection::y:
            return Vec3::UnitY();
        case ShakeDirection::z:
            break;
    }
    return Vec3::UnitZ();
}

/// Runs task(i) for i in [0, count) on `jobs` threads, each index once; `task` catches its own
/// errors. Which thread runs which index does not matter: every task writes only its slot.
void run_tasks(int count, int jobs, const std::function<void(int)>& task) {
    std::atomic<int> next{0};
    const auto worker = [&] {
        for (int i = next++; i < count; i = next++) {
            task(i);
        }
    };
    const int threads = std::clamp(jobs, 1, std::max(1, count));
    std::vector<std::thread> pool;
    for (int k = 1; k < threads; ++k) {
        pool.emplace_back(worker);
    }
    worker();
    for (std::thread& thread : pool) {
        thread.join();
    }
}

/// The shaker's DEM step for `drive`: contacts resolved at a fall through the cavity onto a
/// wall moving at the drive's largest speed, both ways: 2 sqrt(2 g h) + 2 A w, at least 0.5 m/s
/// (what the settling step resolves, sim/settled_bed.hpp).
Real shaker_time_step(const CaseConfig& config, const ShakeDrive& drive) {
    CaseConfig shaken = config;
    shaken.impactor.enabled = false;
    shaken.time.dt = 0.0;
    const Real fall_speed = std::sqrt(2.0 * standard_gravity * config.container->inner_height);
    shaken.time.max_contact_speed =
        std::max(0.5, 2.0 * fall_speed + 2.0 * drive.amplitude_m() * drive.omega());
    return choose_time_step(shaken).dt_s;
}

CaseConfig with_seed(const CaseConfig& config, std::uint64_t seed) {
    CaseConfig seeded = config;
    seeded.particles.seed = seed;
    return seeded;
}

class ShakeRun {
  public:
    ShakeRun(const CaseConfig& config, const ShakeRunOptions& options)
        : m_config(config)
        , m_options(options)
        , m_container(ContainerGeometry::from_config(*config.container)) {}

    void set_up();
    void settle_beds();
    void shake_points();
    ShakeRunResult summarise();

  private:
    void report(const std::string& phase, int done, int total) const {
        if (m_options.progress) {
            std::lock_guard<std::mutex> lock(m_progress_mutex);
            m_options.progress({phase, total > 0 ? static_cast<Real>(done) / total : 1.0});
        }
    }
    [[nodiscard]] bool stopping() const {
        return m_options.stop_requested != nullptr && m_options.stop_requested->load();
    }
    void shake_point(ShakeRow& row, const SettledBed& bed) const;

    const CaseConfig& m_config;
    const ShakeRunOptions& m_options;
    const ContainerGeometry m_container;
    const Clock::time_point m_start = Clock::now();
    mutable std::mutex m_progress_mutex;
    ShakeRunResult m_result;
    Real m_impact_dt = 0.0;
    std::vector<SettledBed> m_beds;
};

/// The particle count, f1 when no frequency is given, and `run`'s DEM step: the basis only
/// when lambda or f1 needs it.
void ShakeRun::set_up() {
    const auto start = Clock::now();
    m_result.direction = m_config.shake.direction;
    m_result.jobs = std::max(1, m_options.jobs);
    const bool needs_basis =
        !m_config.particles.count.has_value() || m_config.shake.frequency_hz.empty();
    Real m1_kg = 0.0;
    if (needs_basis) {
        report("basis", 0, 1);
        const CachedBasis cached = load_or_compute_basis(m_config);
        m1_kg = cached.basis.m1_kg;
        m_result.m1_kg = m1_kg;
        m_result.f1_hz = cached.basis.frequencies_hz(0);
    }
    m_result.phase_times_s["basis"] = seconds_since(start);
    const ParticleLoad load = particle_load(m_config.particles, m_config.materials, m1_kg);
    m_result.particle_count = load.count;
    m_result.particle_mass_kg = load.particle_mass_kg;
    m_result.mass_ratio = m_config.particles.count ? 0.0 : load.mass_ratio;
    m_result.frequencies_hz = m_config.shake.frequency_hz.empty()
                                  ? std::vector<Real>{*m_result.f1_hz}
                                  : m_config.shake.frequency_hz;
    m_result.accelerations = m_config.shake.acceleration;
    // The bed's checkpoint is keyed by the impact phase's step: `run`'s, so both share it.
    m_impact_dt = choose_time_step(m_config).dt_s;
}

void ShakeRun::settle_beds() {
    const auto start = Clock::now();
    const std::vector<std::uint64_t>& seeds = m_config.shake.seeds;
    const int count = static_cast<int>(seeds.size());
    m_beds.resize(seeds.size());
    m_result.beds.resize(seeds.size());
    std::atomic<int> done{0};
    report("settle", 0, count);
    // A bed that cannot be settled (an InputError of its own) stops the run before any point.
    std::vector<std::string> errors(seeds.size());
    run_tasks(count, m_options.jobs, [&](int i) {
        const auto k = static_cast<std::size_t>(i);
        try {
            const CaseConfig seeded = with_seed(m_config, seeds[k]);
            BedOrigin origin = settled_bed_for(seeded, m_container, m_result.particle_count,
                                               m_impact_dt, m_options.reuse_settled_bed);
            m_result.beds[k] = {seeds[k], origin.from_cache, origin.bed.settle_time_s,
                                origin.bed.at_rest};
            m_beds[k] = std::move(origin.bed);
        } catch (const std::exception& error) {
            errors[k] = error.what();
        }
        report("settle", ++done, count);
    });
    for (std::size_t k = 0; k < errors.size(); ++k) {
        if (!errors[k].empty()) {
            throw RunError("the bed of seed " + std::to_string(seeds[k]) + ": " + errors[k]);
        }
    }
    m_result.phase_times_s["settle"] = seconds_since(start);
}

void ShakeRun::shake_point(ShakeRow& row, const SettledBed& bed) const {
    const auto start = Clock::now();
    try {
        DemWorld world(m_config.materials, m_container, m_config.container->wall_material);
        const RigidMotion rest;  // the container frame at the world origin, at rest
        world.set_container_motion(rest);
        add_bed(world, bed, rest, with_seed(m_config, row.seed).particles);
        const ShakeDrive drive{unit_vector(m_config.shake.direction), row.frequency_hz, row.gamma};
        row.measurement = shake(world, drive,
                                {.cycles = m_config.shake.cycles,
                                 .discard_cycles = m_config.shake.discard_cycles,
                                 .max_dt_s = shaker_time_step(m_config, drive)},
                                m_options.stop_requested);
        row.status = RunStatus::completed;
    } catch (const std::exception& error) {
        row.status = stopping() ? RunStatus::interrupted : RunStatus::failed;
        row.error = error.what();
    }
    row.wall_time_s = seconds_since(start);
}

void ShakeRun::shake_points() {
    const auto start = Clock::now();
    const std::vector<std::uint64_t>& seeds = m_config.shake.seeds;
    for (const Real f : m_result.frequencies_hz) {
        for (const Real gamma : m_result.accelerations) {
            for (const std::uint64_t seed : seeds) {
                ShakeRow& row = m_result.rows.emplace_back();
                row.frequency_hz = f;
                row.gamma = gamma;
                row.seed = seed;
            }
        }
    }
    const int count = static_cast<int>(m_result.rows.size());
    std::atomic<int> done{0};
    report("shake", 0, count);
    run_tasks(count, m_options.jobs, [&](int i) {
        ShakeRow& row = m_result.rows[static_cast<std::size_t>(i)];
        if (stopping()) {
            row.status = RunStatus::interrupted;
            row.error = "not started: a stop was requested";
            return;
        }
        shake_point(row, m_beds[static_cast<std::size_t>(i) % seeds.size()]);
        report("shake", ++done, count);
    });
    m_result.phase_times_s["shake"] = seconds_since(start);
}

ShakeRunResult ShakeRun::summarise() {
    for (const ShakeRow& row : m_result.rows) {
        if (row.status == RunStatus::failed && m_result.status != RunStatus::failed) {
            m_result.status = RunStatus::failed;
            m_result.error = row.error;
        } else if (row.status == RunStatus::interrupted &&
                   m_result.status == RunStatus::completed) {
            m_result.status = RunStatus::interrupted;
            m_result.error = row.error;
        }
    }
    m_result.wall_time_s = seconds_since(m_start);
    return std::move(m_result);
}

}  // namespace

std::string_view to_string(ShakeDirection direction) {
    switch (direction) {
        case ShakeDirection::x:
            return "x";
        case ShakeDirection::y:
            return "y";
        case ShakeDirection::z:
            break;
    }
    return "z";
}

Real bed_mass_kg(const ShakeRunResult& result) {
    return result.particle_count * result.particle_mass_kg;
}

ShakeRunResult run_shake(const CaseConfig& config, const ShakeRunOptions& options) {
    if (!config.container || config.particles.empty()) {
        throw InputError(config.location_of(config.container ? "particles" : "container"),
                         config.container ? "particles" : "container",
                         std::string("pdamp shake needs a container with particles; the case "
                                     "has ") +
                             (config.container ? "no particles" : "no container"));
    }
    ShakeRun run(config, options);
    run.set_up();
    run.settle_beds();
    run.shake_points();
    return run.summarise();
}

}  // namespace pdamp
