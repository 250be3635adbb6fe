// Face swapping speed on the paper's random meshes (Google Benchmark).
// The timed region is the SwapFaces call alone (copying the input mesh is
// not timed); the CPU column is the robust figure on a shared machine. The paper's Table 10 gives
// 5.19 s for rand2, in-sphere then minmax, on a 110 MHz SPARC 5.
//   bench_swap --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "mesh/generate/random_mesh.h"
#include "mesh/swap/swap.h"

namespace {

using tetopt::SwapCriterion;

void BM_Swap(benchmark::State& state, tetopt::RandomMeshKind kind, std::vector<SwapCriterion> criteria) {
  tetopt::RandomMeshOptions ro;
  ro.kind = kind;
  const tetopt::TetMesh input = tetopt::GenerateRandomMesh(ro);
  tetopt::SwapOptions o;
  o.criteria = std::move(criteria);
  std::int64_t swaps = 0, tried = 0;
  for (auto _ : state) {
    state.PauseTiming();
    tetopt::TetMesh mesh = input;
    state.ResumeTiming();
    const tetopt::SwapSummary s = tetopt::SwapFaces(mesh, o);
    swaps = tried = 0;
    for (const tetopt::SwapStageSummary& st : s.stages) {
      swaps += st.TotalSwaps();
      tried += st.faces_tried;
    }
    benchmark::DoNotOptimize(mesh.NumTets());
  }
  state.counters["tets_in"] = input.NumTets();
  state.counters["swaps"] = static_cast<double>(swaps);
  state.counters["faces_tried"] = static_cast<double>(tried);
  state.counters["swaps_per_s"] =
      benchmark::Counter(static_cast<double>(swaps), benchmark::Counter::kIsIterationInvariantRate);
}

void Register(const char* name, tetopt::RandomMeshKind kind, std::vector<SwapCriterion> criteria) {
  benchmark::RegisterBenchmark(name, BM_Swap, kind, std::move(criteria))
      ->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  const auto rand1 = tetopt::RandomMeshKind::kRand1, rand2 = tetopt::RandomMeshKind::kRand2;
  Register("rand2/insphere,minmax", rand2, {SwapCriterion::kInSphere, SwapCriterion::kMinMax});
  Register("rand2/insphere", rand2, {SwapCriterion::kInSphere});
  Register("rand2/minmax", rand2, {SwapCriterion::kMinMax});
  Register("rand1/insphere,minmax", rand1, {SwapCriterion::kInSphere, SwapCriterion::kMinMax});
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
