// Time to generate paper-style random meshes of growing size (Google
// Benchmark; one iteration per size is enough at these run times, so use
// --benchmark_repetitions for medians).
#include <benchmark/benchmark.h>

#include "mesh/generate/random_mesh.h"

namespace {

// Large meshes use the uniform kind, which never skips crowded points.
void BM_GenerateUniform(benchmark::State& state) {
  tetopt::RandomMeshOptions o;
  o.kind = tetopt::RandomMeshKind::kUniform;
  o.num_points = state.range(0);
  tetopt::Index tets = 0;
  for (auto _ : state) {
    const tetopt::TetMesh m = tetopt::GenerateRandomMesh(o);
    tets = m.NumTets();
    benchmark::DoNotOptimize(tets);
  }
  state.counters["tets"] = tets;
  state.counters["points_per_s"] =
      benchmark::Counter(static_cast<double>(o.num_points), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_GenerateRand1(benchmark::State& state) {
  tetopt::RandomMeshOptions o;
  for (auto _ : state) benchmark::DoNotOptimize(tetopt::GenerateRandomMesh(o).NumTets());
}

void BM_GenerateRand2(benchmark::State& state) {
  tetopt::RandomMeshOptions o;
  o.kind = tetopt::RandomMeshKind::kRand2;
  for (auto _ : state) benchmark::DoNotOptimize(tetopt::GenerateRandomMesh(o).NumTets());
}

}  // namespace

BENCHMARK(BM_GenerateUniform)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_GenerateRand1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GenerateRand2)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
