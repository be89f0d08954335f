// A whole surrogate case (plate.model = "surrogate", sim/impact_run.hpp): fig8b over its 0.5 s,
// the basis and the effective-field table read from the cache (the first, untimed, call
// builds whichever is missing: $PDAMP_CACHE_DIR, or results/.cache). The counters split a
// case into reading the basis, reading the table and the impact phase.
//
//     PDAMP_CACHE_DIR=... build/ci/tests/bench/sim/bench_surrogate [--benchmark_repetitions=5]

#include <filesystem>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "pdamp/config/load.hpp"
#include "pdamp/sim/impact_run.hpp"

namespace pdamp {
namespace {

/// The case as validation/surrogate_study.py validates it: the default [shake] schedule with
/// Gamma up to 20 (fig8b's impact reaches 17). The untimed first call builds that table if it
/// is missing (some minutes of the shaker on one thread).
CaseConfig surrogate_case(const std::string& name) {
    return load_case(std::filesystem::path(PDAMP_SOURCE_DIR) / "configs" / (name + ".toml"),
                     {"plate.model=surrogate",
                      "shake.acceleration=[0.5, 1.0, 1.5, 2.0, 3.0, 5.0, 8.0, 12.0, 20.0]"});
}

void BM_SurrogateCase(benchmark::State& state) {
    const CaseConfig config = surrogate_case("fig8b");
    RunResult warm = run_impact(config);  // builds the table once if it is missing
    if (warm.status != RunStatus::completed) {
        state.SkipWithError(warm.error.c_str());
        return;
    }
    Real basis_s = 0.0, table_s = 0.0, impact_s = 0.0;
    for (auto _ : state) {
        RunResult run = run_impact(config);
        benchmark::DoNotOptimize(run.series.w_center_m.data());
        basis_s += run.phase_times_s["basis"];
        table_s += run.phase_times_s["shake"];
        impact_s += run.phase_times_s["impact"];
    }
    const auto n = static_cast<Real>(state.iterations());
    state.counters["basis_ms"] = 1e3 * basis_s / n;
    state.counters["table_ms"] = 1e3 * table_s / n;
    state.counters["impact_ms"] = 1e3 * impact_s / n;
    state.counters["steps"] = static_cast<Real>(warm.steps);
    state.counters["table_build_s"] = warm.surrogate->table_build_s;
}
BENCHMARK(BM_SurrogateCase)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace pdamp

BENCHMARK_MAIN();
