// Assembly cost of the plate model: K and M (one pass, shared pattern), the pattern alone, and
// the element kernels, on the default mesh (configs/plate_bare.toml: 24 x 24 x 2 boxes) and on
// meshes of about 67k and 270k free DOFs.
//
//     build/release/tests/bench/fem/bench_fem --benchmark_filter=KM

#include <benchmark/benchmark.h>

#include "pdamp/fem/assembly.hpp"
#include "pdamp/fem/interface_operators.hpp"
#include "pdamp/mesh/structured_plate.hpp"

namespace pdamp {
namespace {

const ElasticMaterial acrylic{3.2e9, 0.35, 1190.0};

// Args: boxes along x and y, boxes along z. 24 x 2: 33.1k free DOFs (the default);
// 43 x 1: 65.0k; 86 x 1: 263k.
PlateMeshSpec spec(const benchmark::State& state) {
    const auto n = static_cast<int>(state.range(0));
    return PlateMeshSpec{0.4, 0.4, 0.005, n, n, static_cast<int>(state.range(1)), 0.5, 0.0};
}

void BM_Mesh(benchmark::State& state) {
    for (auto _ : state) {
        benchmark::DoNotOptimize(make_plate_mesh(spec(state)));
    }
}

void BM_Pattern(benchmark::State& state) {
    const Tet10Mesh mesh = make_plate_mesh(spec(state));
    const DofMap dofs(mesh.node_count(), mesh.node_set("clamped"));
    for (auto _ : state) {
        benchmark::DoNotOptimize(sparsity_pattern(mesh, dofs));
    }
    state.counters["dofs"] = static_cast<double>(dofs.free_dof_count());
}

void BM_KM(benchmark::State& state) {
    const Tet10Mesh mesh = make_plate_mesh(spec(state));
    const DofMap dofs(mesh.node_count(), mesh.node_set("clamped"));
    for (auto _ : state) {
        benchmark::DoNotOptimize(assemble_stiffness_and_mass(mesh, acrylic, dofs));
    }
    state.counters["dofs"] = static_cast<double>(dofs.free_dof_count());
    state.counters["elements"] = static_cast<double>(mesh.element_count());
}

void BM_KM_Upper(benchmark::State& state) {
    const Tet10Mesh mesh = make_plate_mesh(spec(state));
    const DofMap dofs(mesh.node_count(), mesh.node_set("clamped"));
    for (auto _ : state) {
        benchmark::DoNotOptimize(
            assemble_stiffness_and_mass(mesh, acrylic, dofs, MatrixStorage::upper));
    }
    state.counters["dofs"] = static_cast<double>(dofs.free_dof_count());
}

void BM_ContainerPatch(benchmark::State& state) {
    const Tet10Mesh mesh = make_plate_mesh(spec(state));
    const DofMap dofs(mesh.node_count(), mesh.node_set("clamped"));
    for (auto _ : state) {
        benchmark::DoNotOptimize(
            make_rigid_patch(mesh, dofs, "bottom", PlanarRegion::rectangle({0, 0}, 0.07, 0.07)));
    }
}

void BM_ElementKernels(benchmark::State& state) {
    const Tet10Mesh mesh = make_plate_mesh(PlateMeshSpec{0.4, 0.4, 0.005, 4, 4, 1, 0.0, 0.0});
    const Tet10Coordinates x = mesh.element_coordinates(0);
    for (auto _ : state) {
        benchmark::DoNotOptimize(tet10_stiffness(x, acrylic));
        benchmark::DoNotOptimize(tet10_mass(x, acrylic.density));
    }
}

BENCHMARK(BM_Mesh)->Args({24, 2})->Args({86, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Pattern)->Args({24, 2})->Args({43, 1})->Args({86, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KM)->Args({24, 2})->Args({43, 1})->Args({86, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KM_Upper)->Args({24, 2})->Args({86, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContainerPatch)->Args({24, 2})->Args({86, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ElementKernels);

}  // namespace
}  // namespace pdamp

BENCHMARK_MAIN();
