// The full plate's set-up and FEM step on the default mesh (configs/fig8b.toml: 68k free
// DOFs), with the container's mass kept apart (Woodbury) or in the factor, and by ordering:
// the factor's size, its factorisation, and the per-step cost of the one solve and the K du,
// M du products, which set the full run's wall time (a FEM step every time.full_dt).
//
//     build/release/tests/bench/plate/bench_full_plate
//     build/release/tests/bench/plate/bench_full_plate --benchmark_filter=Woodbury/1
//
// Each case builds the plate once and times 100 FEM steps of a ball-like load.

#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "pdamp/config/load.hpp"
#include "pdamp/core/timing.hpp"
#include "pdamp/modal/offline_stage.hpp"
#include "pdamp/plate/full_plate.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

void run(benchmark::State& state, bool woodbury, CholeskyOrdering ordering) {
    const CaseConfig config = load_case(fs::path(PDAMP_SOURCE_DIR) / "configs" / "fig8b.toml");
    const PlateSystem system = assemble_plate_system(config);
    CouplingGeometry geometry;
    geometry.container_patch_point = system.io.container->reference_point;
    geometry.container_origin = Vec3(0.0, 0.0, -0.0025 - 0.002 - 0.00425);
    geometry.impact_rest_point = Vec3(0.0, 0.0, 0.0025);
    const Real dt = 2.5e-6;
    const int steps = 100;
    FullPlateStats stats;
    Real step_s = 0.0;
    for (auto _ : state) {
        FullPlate plate(system, {10.0, 1e-6}, geometry,
                        {.dt = dt, .substeps = 1, .woodbury = woodbury, .ordering = ordering});
        const auto start = std::chrono::steady_clock::now();
        PlateLoads loads;
        for (int s = 0; s < steps; ++s) {
            loads.impact_force = Vec3(0.0, 0.0, -100.0 * (s < 50 ? s : 100 - s));
            plate.advance(loads, dt);
        }
        step_s = seconds_since(start) / steps;
        stats = plate.stats();
    }
    state.counters["dofs"] = static_cast<double>(stats.dofs);
    state.counters["nnz_L"] = static_cast<double>(stats.nnz_factor);
    state.counters["factorise_s"] = stats.factorise_s;
    state.counters["setup_s"] = stats.setup_s;
    state.counters["step_ms"] = 1e3 * step_s;
    state.counters["solve_ms"] = 1e3 * stats.solve_s / static_cast<double>(stats.fem_steps);
    state.counters["products_ms"] =
        1e3 * stats.matrix_vector_s / static_cast<double>(stats.fem_steps);
}

void BM_Woodbury(benchmark::State& state) {
    run(state, state.range(0) != 0, CholeskyOrdering::metis);
}

void BM_Ordering(benchmark::State& state) {
    const auto ordering = static_cast<CholeskyOrdering>(state.range(0));
    run(state, true, ordering);
}

// 1: the container's mass kept apart (the default); 0: in the factor.
BENCHMARK(BM_Woodbury)->Arg(1)->Arg(0)->Iterations(1)->Unit(benchmark::kSecond);
// CholeskyOrdering: 1 amd, 2 metis, 3 CHOLMOD's nested dissection.
BENCHMARK(BM_Ordering)->Arg(1)->Arg(3)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace pdamp

BENCHMARK_MAIN();
