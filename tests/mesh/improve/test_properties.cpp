// Randomized property test: generated meshes of many seeds go through every
// swap option and every smoother, and after each run the guarantees are
// checked with exact predicates and independent measurements:
//   - no inverted tet (exact Orient3d), consistent adjacency;
//   - the same vertex count and the same total volume (within rounding);
//   - boundary vertices unchanged (bit for bit) and boundary faces
//     unchanged, or for 2-2 boundary swaps the same boundary area per tag;
//   - the volume of each region unchanged (region boundaries are kept);
//   - for the optimizing smoothers, the minimum of the criterion over all
//     tets never below the input's.
// CI runs a few seeds; scripts/test_properties_long.sh runs many
// (TETOPT_PROPERTY_SEEDS, TETOPT_PROPERTY_POINTS).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "mesh/core/predicates.h"
#include "mesh/generate/random_mesh.h"
#include "mesh/smooth/smooth.h"
#include "mesh/swap/swap.h"
#include "mesh/core/tet_mesh.h"
#include "quality/criterion.h"

#include "mesh_invariants.h"

using namespace tetopt;
using Eigen::Vector3d;

namespace {

int EnvInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}

// A seed count that is not a positive number would make every test below
// check nothing, so it fails the test instead.
int NumSeeds() {
  const char* v = std::getenv("TETOPT_PROPERTY_SEEDS");
  if (!v) return 3;
  char* end = nullptr;
  const long seeds = std::strtol(v, &end, 10);
  INFO("TETOPT_PROPERTY_SEEDS=" << v);
  REQUIRE(end != v);
  REQUIRE(*end == '\0');
  REQUIRE(seeds >= 1);
  REQUIRE(seeds <= 100000);
  return static_cast<int>(seeds);
}

// True if some vertex of `after` differs from `before` (same vertex count).
bool AnyVertexMoved(const TetMesh& before, const TetMesh& after) {
  for (Index v = 0; v < before.NumVertices(); ++v)
    if (before.Point(v) != after.Point(v)) return true;
  return false;
}

// A generated mesh: the seed picks the kind (rand1, rand2 or uniform) and
// the size; with `regions`, tets whose centroid has x > 0.5 get region 2,
// so the mesh has an interior region boundary.
TetMesh Generated(int seed, bool regions) {
  RandomMeshOptions o;
  const RandomMeshKind kinds[] = {RandomMeshKind::kRand1, RandomMeshKind::kRand2, RandomMeshKind::kUniform};
  o.kind = kinds[seed % 3];
  const int points = EnvInt("TETOPT_PROPERTY_POINTS", 120);
  o.num_points = points / 2 + (seed * 7919) % (points / 2 + 1);
  o.seed = static_cast<std::uint64_t>(seed) + 1;
  TetMesh m = GenerateRandomMesh(o);
  if (!regions) return m;
  MeshData d = m.ToData();
  for (std::size_t t = 0; t < d.tets.size(); ++t) {
    double x = 0;
    for (Index v : d.tets[t]) x += d.points[v][0];
    d.regions[t] = x > 2.0 ? 2 : 1;
  }
  return TetMesh::Build(d);
}

// The smallest criterion value over all tets, in criterion units.
double CriterionMinimum(const TetMesh& m, quality::Criterion c) {
  double lowest = std::numeric_limits<double>::infinity();
  double f[quality::kMaxFunctionsPerTet];
  for (Index t = 0; t < m.NumTetSlots(); ++t) {
    if (!m.IsLive(t)) continue;
    const auto p = m.TetPoints(t);
    quality::TetCriterionValues(c, p[0], p[1], p[2], p[3], f);
    lowest = std::min(lowest, *std::min_element(f, f + quality::NumFunctionsPerTet(c)));
  }
  return lowest;
}

// The guarantees every run keeps. `boundary_fixed`: the boundary faces
// must be the same (smoothing, or swapping with a frozen boundary).
void CheckRun(const TetMesh& before, const TetMesh& after, bool boundary_fixed) {
  test::CheckMeshInvariants(before, after, 1e-11);
  if (boundary_fixed) {
    CHECK(test::BoundaryFaces(after) == test::BoundaryFaces(before));
  } else {
    test::CheckBoundaryAreas(before, after, 1e-11);
  }
  const auto regions_before = test::RegionVolumes(before), regions_after = test::RegionVolumes(after);
  REQUIRE(regions_after.size() == regions_before.size());
  for (const auto& [region, volume] : regions_before) {
    INFO("region " << region);
    CHECK(regions_after.at(region) == Approx(volume).epsilon(1e-11));
  }
}

std::vector<SmoothSpec> EverySmoother() {
  std::vector<SmoothSpec> specs = {{SmoothMethod::kLaplacian, quality::Criterion::kMaxMinAngle}};
  for (SmoothMethod method : {SmoothMethod::kSmartLaplacian, SmoothMethod::kOptimize, SmoothMethod::kCeres})
    for (quality::Criterion c : quality::kAllCriteria) specs.push_back({method, c});
  return specs;
}

void CheckSwaps(bool regions) {
  const std::vector<std::vector<SwapCriterion>> sequences = {
      {SwapCriterion::kInSphere},
      {SwapCriterion::kMinMax},
      {SwapCriterion::kInSphere, SwapCriterion::kMinMax},
      {SwapCriterion::kMinMax, SwapCriterion::kInSphere}};
  for (int seed = 0; seed < NumSeeds(); ++seed) {
    const TetMesh input = Generated(seed, regions);
    for (const auto& criteria : sequences) {
      for (bool freeze : {false, true}) {
        INFO("seed " << seed << ", " << criteria.size() << " stages from " << ToString(criteria[0])
                     << ", freeze " << freeze);
        TetMesh m = input;
        SwapOptions o;
        o.criteria = criteria;
        o.freeze_boundary = freeze;
        const SwapSummary summary = SwapFaces(m, o);
        CHECK(summary.termination == SwapTermination::kConverged);
        CheckRun(input, m, freeze);
        // Every sequence swaps something on these random meshes, and the
        // swaps show in the tets.
        REQUIRE(summary.stages.size() == criteria.size());
        std::int64_t swaps = 0;
        for (const SwapStageSummary& stage : summary.stages) swaps += stage.TotalSwaps();
        CHECK(swaps > 0);
        CHECK(m.ToData().tets != input.ToData().tets);
      }
    }
  }
}

void CheckSmoothers(bool regions) {
  for (int seed = 0; seed < NumSeeds(); ++seed) {
    const TetMesh input = Generated(seed, regions);
    for (const SmoothSpec& spec : EverySmoother()) {
      for (SmoothOrder order : {SmoothOrder::kMeshOrder, SmoothOrder::kWorstFirst}) {
        INFO("seed " << seed << ", " << ToString(spec) << ", order " << static_cast<int>(order));
        TetMesh m = input;
        SmoothOptions o;
        o.spec = spec;
        o.order = order;
        o.passes = 2;
        const SmoothSummary summary = SmoothMesh(m, o);
        CheckRun(input, m, true);
        CHECK(summary.counters.Accepted() > 0);
        CHECK(AnyVertexMoved(input, m));
        if (spec.RequiresImprovement())
          CHECK(CriterionMinimum(m, spec.criterion) >= CriterionMinimum(input, spec.criterion));
      }
    }
  }
}

}  // namespace

TEST_CASE("every swap option keeps the guarantees on generated meshes", "[properties]") { CheckSwaps(false); }

TEST_CASE("every swap option keeps region boundaries on generated meshes", "[properties]") { CheckSwaps(true); }

TEST_CASE("every smoother keeps the guarantees on generated meshes", "[properties]") { CheckSmoothers(false); }

TEST_CASE("every smoother keeps region boundaries on generated meshes", "[properties]") {
  CheckSmoothers(true);
}
