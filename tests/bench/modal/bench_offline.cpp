// The offline stage (`pdamp modes`) with its breakdown: assembly, ordering + factorisation,
// eigen-iterations (of which the CHOLMOD solves), the k1 solve, the impact's modes and residual
// and the output files, on configs/plate_bare.toml as shipped (its mesh and basis), on the same
// without the impact's modes and residual (15 eigenmodes and Ritz vectors: what they cost), and
// on meshes of about 67k and 270k free DOFs with 20 modes.
//
//     build/release/tests/bench/modal/bench_modal
//     build/release/tests/bench/modal/bench_modal --benchmark_filter=Mesh/34
//
// Each case runs once (the stage takes seconds); counters are seconds unless named otherwise.

#include <filesystem>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "pdamp/config/load.hpp"
#include "pdamp/io/modes_output.hpp"
#include "pdamp/modal/offline_stage.hpp"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

void run(benchmark::State& state, const std::vector<std::string>& overrides) {
    const CaseConfig config =
        load_case(fs::path(PDAMP_SOURCE_DIR) / "configs" / "plate_bare.toml", overrides);
    const fs::path out = fs::temp_directory_path() / "pdamp_bench_modal";
    OfflineResult offline;
    ModesFiles files;
    for (auto _ : state) {
        offline = compute_modes(config);
        files = write_modes_outputs(out, offline, config);
    }
    fs::remove_all(out);
    const OfflineTimings& t = offline.timings;
    state.counters["dofs"] = static_cast<double>(offline.basis.dofs);
    state.counters["modes"] = static_cast<double>(offline.basis.mode_count());
    state.counters["nnz_L"] = static_cast<double>(offline.eigen.cholesky.nnz_factor);
    state.counters["f1_hz"] = offline.basis.frequencies_hz(0);
    state.counters["op_applications"] = offline.eigen.operator_applications;
    state.counters["mesh_s"] = t.mesh_s;
    state.counters["assembly_s"] = t.assembly_s;
    state.counters["factorise_s"] = t.factorise_s;
    state.counters["iterate_s"] = t.iterate_s;
    state.counters["of_which_solves_s"] = offline.eigen.operator_s;
    state.counters["static_s"] = t.static_s;
    state.counters["impact_modes_s"] = t.impact_modes_s;
    state.counters["impact_residual_s"] = t.impact_residual_s;
    state.counters["output_s"] = files.write_s;
    state.counters["total_s"] = t.total_s + files.write_s;
}

void BM_PlateBare(benchmark::State& state) {
    run(state, {});
}

void BM_PlateBareWithoutImpactBand(benchmark::State& state) {
    run(state,
        {"modes.enrichment=\"ritz\"", "modes.impact_modes=0", "modes.impact_residual=false"});
}

// Args: boxes along x and y (nz = 2), modes. 34: 67.3k free DOFs; 68: 273k.
void BM_Mesh(benchmark::State& state) {
    const std::string n = std::to_string(state.range(0));
    run(state, {"mesh.nx=" + n, "mesh.ny=" + n, "mesh.nz=2",
                "modes.count=" + std::to_string(state.range(1))});
}

BENCHMARK(BM_PlateBare)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_PlateBareWithoutImpactBand)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_Mesh)
    ->Args({34, 20})
    ->Args({68, 20})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
}  // namespace pdamp

BENCHMARK_MAIN();
