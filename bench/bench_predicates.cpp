// Cost per call of the exact predicates on random, nearly coplanar, exactly
// cospherical and nearly cospherical inputs, and the fraction of calls that
// each stage decides (counters filter / differences / expansion / rational,
// as fractions of the inputs).
//
//   build/bench/bench_predicates
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "mesh/core/predicate_stage.h"
#include "mesh/core/predicates.h"

namespace {

using Vec = Eigen::Vector3d;
constexpr int kNumInputs = 4096;  // cycled through, so branches are not learned

Vec Uniform(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Vec(u(rng), u(rng), u(rng));
}

// Uniform random points in [-1, 1]^3.
std::vector<std::array<Vec, 5>> RandomSets() {
  std::mt19937_64 rng(11);
  std::vector<std::array<Vec, 5>> sets(kNumInputs);
  for (auto& s : sets) {
    for (Vec& v : s) v = Uniform(rng);
  }
  return sets;
}

// Points 3 and 4 on the plane of points 0, 1, 2 up to rounding (a + s (b - a)
// + t (c - a) in double, so mostly off the plane by an ulp or so). Five
// coplanar points are also a degenerate InSphere input (flat lifted rows).
std::vector<std::array<Vec, 5>> NearlyCoplanarSets() {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> w(-1.0, 2.0);
  std::vector<std::array<Vec, 5>> sets(kNumInputs);
  for (auto& s : sets) {
    s[0] = Uniform(rng);
    s[1] = Uniform(rng);
    s[2] = Uniform(rng);
    s[3] = s[0] + w(rng) * (s[1] - s[0]) + w(rng) * (s[2] - s[0]);
    s[4] = s[0] + w(rng) * (s[1] - s[0]) + w(rng) * (s[2] - s[0]);
  }
  return sets;
}

// Random points on the unit sphere, normalized in double: off the sphere by
// rounding only.
std::vector<std::array<Vec, 5>> NearlyCosphericalSets() {
  std::mt19937_64 rng(14);
  std::vector<std::array<Vec, 5>> sets(kNumInputs);
  for (auto& s : sets) {
    for (Vec& v : s) v = Uniform(rng).normalized();
  }
  return sets;
}

// Five distinct corners of one cell of a 2^-6 grid: exactly cospherical, so
// InSphere is always 0 and never decided by the filter (the case of meshes
// built on structured grids).
std::vector<std::array<Vec, 5>> CosphericalGridSets() {
  std::mt19937_64 rng(13);
  std::uniform_int_distribution<int> cell(-500, 500);
  std::vector<std::array<Vec, 5>> sets(kNumInputs);
  for (auto& s : sets) {
    const Vec origin(cell(rng), cell(rng), cell(rng));
    std::array<int, 8> corners = {0, 1, 2, 3, 4, 5, 6, 7};
    std::shuffle(corners.begin(), corners.end(), rng);
    for (int i = 0; i < 5; ++i) {
      const int c = corners[i];
      s[i] = (origin + Vec(c & 1, (c >> 1) & 1, (c >> 2) & 1)) * 0x1p-6;
    }
  }
  return sets;
}

// Points on the face z = 0 of the unit box, half of them on its edges y = 0
// or y = 1 (rand2's vertices were projected onto the box's faces and edges):
// exactly coplanar, so Orient3d is 0 and never decided by the filter.
std::vector<std::array<Vec, 5>> BoxFaceSets() {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<Vec, 5>> sets(kNumInputs);
  for (auto& s : sets) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      s[i] = Vec(u(rng), i % 2 == 0 ? u(rng) : static_cast<double>(rng() % 2), 0.0);
    }
  }
  return sets;
}

enum InputKind {
  kRandom,
  kNearlyCoplanar,
  kCosphericalGrid,
  kNearlyCospherical,
  kBoxFace,
  kNumKinds
};

const std::vector<std::array<Vec, 5>>& Sets(int kind) {
  static const std::array<std::vector<std::array<Vec, 5>>, kNumKinds> sets = {
      RandomSets(), NearlyCoplanarSets(), CosphericalGridSets(), NearlyCosphericalSets(),
      BoxFaceSets()};
  return sets[kind];
}

// Fraction of the inputs decided by each stage (computed outside the timing).
template <class Staged>
void ReportStages(benchmark::State& state, const std::vector<std::array<Vec, 5>>& sets,
                  Staged staged) {
  std::array<double, tetopt::kAllPredicateStages.size()> count{};
  for (const auto& s : sets) count[static_cast<int>(staged(s).stage)] += 1.0;
  for (const tetopt::PredicateStage stage : tetopt::kAllPredicateStages) {
    state.counters[tetopt::ToString(stage)] = count[static_cast<int>(stage)] / sets.size();
  }
}

void BM_Orient3d(benchmark::State& state) {
  const auto& sets = Sets(static_cast<int>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& s = sets[i];
    benchmark::DoNotOptimize(tetopt::Orient3d(s[0], s[1], s[2], s[3]));
    i = (i + 1) % sets.size();
  }
  ReportStages(state, sets, [](const std::array<Vec, 5>& s) {
    return tetopt::Orient3dStaged(s[0], s[1], s[2], s[3]);
  });
}

void BM_InSphere(benchmark::State& state) {
  const auto& sets = Sets(static_cast<int>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& s = sets[i];
    benchmark::DoNotOptimize(tetopt::InSphere(s[0], s[1], s[2], s[3], s[4]));
    i = (i + 1) % sets.size();
  }
  ReportStages(state, sets, [](const std::array<Vec, 5>& s) {
    return tetopt::InSphereStaged(s[0], s[1], s[2], s[3], s[4]);
  });
}

void InputKinds(benchmark::internal::Benchmark* b) {
  // 0 random, 1 nearly coplanar, 2 exactly cospherical grid, 3 nearly cospherical,
  // 4 coplanar on a box face
  b->ArgName("input");
  for (int kind = 0; kind < kNumKinds; ++kind) b->Arg(kind);
}

}  // namespace

BENCHMARK(BM_Orient3d)->Apply(InputKinds);
BENCHMARK(BM_InSphere)->Apply(InputKinds);

BENCHMARK_MAIN();
