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

/// The case with a small table (two seeds, 10 + 5 cycles per point): the case's speed does not
/// depend on how well its table was measured, and the untimed first call builds it in about a
/// minute instead of five.
CaseConfig surrogate_case(const std::string& name) {
    return load_case(std::filesystem::path(PDAMP_SOURCE_DIR) / "configs" / (name + ".toml"),
                     {"plate.model=surrogate", "shake.cycles=10", "shake.discard_cycles=5",
                      "shake.seeds=[1, 2]"});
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
