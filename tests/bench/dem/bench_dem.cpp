// Speed of the DEM step on settled beds: particle-steps per second for 150, 2 000 and
// 20 000 steel spheres of 4 mm resting under gravity in an aluminium box, dt = 1e-6 s, one
// thread; and on a shaken sparse layer (BM_ShakenLayer, below). Each bed is filled (two
// close-packed layers, a cavity 8.5 mm high as in the study, the floor square sized for the count)
// and settled once, outside the timing; each run then steps a copy of the resting bed a fixed
// number of steps (the same steps for every run and every build compared).
//
//     bench_dem --benchmark_counters_tabular=true --benchmark_repetitions=3
//
// Counters: particle_steps/s (the target figure), contacts/particle (particle-particle
// contacts counted at both ends, plus wall contacts, per particle), wall_contacts/particle,
// coordination (particle-particle contacts per particle, the walls' left out),
// pairs/particle (listed neighbour pairs), near/particle (entries of the contact list drawn
// from them, dem/pair_contacts.hpp), sliding/contact (the share of touching listed pairs on
// the Coulomb limit), kinetic_ratio (the bed is at rest), rebuilds (neighbour-list builds
// during the timed steps), near_rebuilds (contact-list builds), all after the run's steps.

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <utility>

#include <benchmark/benchmark.h>

#include "pdamp/config/load.hpp"
#include "pdamp/dem/fill.hpp"
#include "pdamp/dem/settle.hpp"
#include "pdamp/dem/world.hpp"

namespace pdamp {
namespace {

constexpr Real radius = 0.002;
constexpr Real height = 0.0085;

std::unique_ptr<DemWorld> settled_bed(Index count, RollingModel rolling) {
    // The smallest square floor (1 mm steps) whose two layers hold the count at 90 %.
    Real side = 0.01;
    while (static_cast<Real>(fill_capacity(ContainerGeometry::box(side, side, height), radius)) *
               0.9 <
           static_cast<Real>(count)) {
        side += 0.001;
    }
    const ContainerGeometry box = ContainerGeometry::box(side, side, height);
    MaterialTable materials = load_materials(PDAMP_SOURCE_DIR "/configs/materials.toml");
    materials.set_rolling_model(rolling);
    // Settle quickly in a world with strong damping and mu_k = mu_s (the bed jams instead of
    // bouncing and rolling for a long time; its resting overlaps depend on the stiffness alone),
    // then place the particles at rest in a world of the library's materials and let the
    // tangential springs load for 2 ms.
    MaterialTable damped = materials;
    for (const char* other : {"steel", "aluminium"}) {
        damped.set_restitution("steel", other, 0.2);
        damped.set_friction_kinetic("steel", other, materials.pair("steel", other).friction_static);
    }
    DemWorld settling(damped, box, "aluminium");
    settling.fill(count, radius, "steel", 1);
    (void)settle(settling, {.dt = 2e-6, .max_time = 0.05, .kinetic_fraction = 1e-7});
    auto world = std::make_unique<DemWorld>(materials, box, "aluminium");
    for (const Vec3& x : settling.particles().position) {
        world->add_particle(x, radius, "steel");
    }
    for (int s = 0; s < 2000; ++s) {
        world->step(1e-6);
    }
    return world;
}

// The share of the touching listed pairs that slide (the law's Coulomb branch).
Real sliding_fraction(const DemWorld& world) {
    const ContactHistories& h = world.contact_list().history();
    Index touching = 0;
    Index sliding = 0;
    for (std::size_t k = 0; k < h.overlap.size(); ++k) {
        touching += h.active(k) ? 1 : 0;
        sliding += h.active(k) && h.sliding[k] != 0.0 ? 1 : 0;
    }
    return touching > 0 ? static_cast<Real>(sliding) / static_cast<Real>(touching) : 0.0;
}

const DemWorld& bed(Index count, RollingModel rolling) {
    static std::map<std::pair<Index, RollingModel>, std::unique_ptr<DemWorld>> beds;
    auto& slot = beds[{count, rolling}];
    if (!slot) {
        slot = settled_bed(count, rolling);
    }
    return *slot;
}

void BM_SettledBed(benchmark::State& state) {
    const Index count = state.range(0);
    const auto rolling = static_cast<RollingModel>(state.range(1));
    // Each run steps its own copy of the settled bed a fixed number of steps (below): the bed
    // still creeps (kinetic_ratio about 1e-6) and its state, the contacts that slide and the
    // lists' rebuilds, changes over a few 1e5 steps, so every run and every build measured
    // takes the same steps from the same state.
    DemWorld world = bed(count, rolling);
    const Index builds_before = world.neighbours().builds();
    const Index near_builds_before = world.contact_list().builds();
    Index steps = 0;
    for (auto _ : state) {
        world.step(1e-6);
        ++steps;
    }
    const auto n = static_cast<Real>(count);
    state.counters["particle_steps/s"] =
        benchmark::Counter(n * static_cast<Real>(steps), benchmark::Counter::kIsRate);
    state.counters["contacts/particle"] = (2.0 * static_cast<Real>(world.pair_contacts()) +
                                           static_cast<Real>(world.wall_contacts_now())) /
                                          n;
    state.counters["wall_contacts/particle"] = static_cast<Real>(world.wall_contacts_now()) / n;
    state.counters["coordination"] = 2.0 * static_cast<Real>(world.pair_contacts()) / n;
    state.counters["pairs/particle"] = static_cast<Real>(world.neighbours().pairs().size()) / n;
    state.counters["near/particle"] = static_cast<Real>(world.contact_list().size()) / n;
    state.counters["sliding/contact"] = sliding_fraction(world);
    state.counters["kinetic_ratio"] = kinetic_ratio(world);
    state.counters["rebuilds"] = static_cast<Real>(world.neighbours().builds() - builds_before);
    state.counters["near_rebuilds"] =
        static_cast<Real>(world.contact_list().builds() - near_builds_before);
}

// A fixed number of steps for each size, about half a second on this machine.
// The second argument is the rolling model (config/materials.hpp: 0 none, 1 cdt, 2 epsd2) with
// the library's mu_r: what rolling resistance adds to a step of a resting bed.
constexpr auto none = static_cast<std::int64_t>(RollingModel::none);
BENCHMARK(BM_SettledBed)->Args({150, none})->Iterations(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SettledBed)->Args({2000, none})->Iterations(8000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SettledBed)
    ->Args({2000, static_cast<std::int64_t>(RollingModel::cdt)})
    ->Args({2000, static_cast<std::int64_t>(RollingModel::epsd2)})
    ->Iterations(8000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SettledBed)->Args({20000, none})->Iterations(800)->Unit(benchmark::kMicrosecond);

// The study's own case (configs/default.toml): a sparse layer of 4 mm spheres in the 60 x 60 x
// 8.5 mm box, the container shaken vertically as the struck plate shakes it (77 Hz, 0.05 mm:
// 1.2 g, so that the spheres hop and many wall candidates are apart at a step), dt = 1e-6 s.
// The settled beds above have nearly every candidate touching; this one guards the passes'
// cost when few do. The second argument is the rolling model, as for the beds: what rolling
// resistance adds to a step of the study's case.
void BM_ShakenLayer(benchmark::State& state) {
    const Index count = state.range(0);
    const ContainerGeometry box = ContainerGeometry::box(0.06, 0.06, height);
    MaterialTable materials = load_materials(PDAMP_SOURCE_DIR "/configs/materials.toml");
    materials.set_rolling_model(static_cast<RollingModel>(state.range(1)));
    DemWorld world(materials, box, "aluminium");
    world.fill(count, radius, "steel", 1);
    (void)settle(world, {.dt = 2e-6, .max_time = 0.05, .kinetic_fraction = 1e-7});
    const Real omega = 2.0 * 3.141592653589793 * 77.0;
    const Real amplitude = 5e-5;
    const Real dt = 1e-6;
    Real t = 0.0;
    const auto shake = [&]() {
        t += dt;
        RigidMotion m;
        m.position = Vec3(0.0, 0.0, amplitude * std::sin(omega * t));
        m.velocity = Vec3(0.0, 0.0, amplitude * omega * std::cos(omega * t));
        world.set_container_motion(m);
        world.step(dt);
    };
    for (int s = 0; s < 20000; ++s) {  // a few cycles, so that the layer is bouncing
        shake();
    }
    Index steps = 0;
    for (auto _ : state) {
        shake();
        ++steps;
    }
    state.counters["particle_steps/s"] = benchmark::Counter(
        static_cast<Real>(count) * static_cast<Real>(steps), benchmark::Counter::kIsRate);
    state.counters["wall_contacts/particle"] =
        static_cast<Real>(world.wall_contacts_now()) / static_cast<Real>(count);
    state.counters["sliding/contact"] = sliding_fraction(world);
}

BENCHMARK(BM_ShakenLayer)
    ->Args({150, none})
    ->Args({150, static_cast<std::int64_t>(RollingModel::cdt)})
    ->Args({150, static_cast<std::int64_t>(RollingModel::epsd2)})
    ->Iterations(500000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace pdamp

BENCHMARK_MAIN();
