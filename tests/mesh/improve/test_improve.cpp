// ImproveMesh: swap-then-smooth cycles. One cycle is the paper's pipeline,
// exactly; more cycles keep the guarantees of every stage and return the
// best mesh of all cycles.
#include <catch2/catch.hpp>

#include <limits>
#include <string>

#include "mesh/core/error.h"
#include "mesh/improve/improve.h"
#include "mesh/generate/random_mesh.h"
#include "mesh/core/run_limits.h"

#include "mesh_invariants.h"

using namespace tetopt;

namespace {

TetMesh Random(RandomMeshKind kind, std::int64_t points, std::uint64_t seed) {
  RandomMeshOptions o;
  o.kind = kind;
  o.num_points = points;
  o.seed = seed;
  return GenerateRandomMesh(o);
}

ImproveOptions PaperPipeline(int cycles) {
  ImproveOptions o;
  o.smooth_options.spec = {SmoothMethod::kOptimize, quality::Criterion::kMaxMinSine};
  o.cycles = cycles;
  return o;
}

bool SameMesh(const TetMesh& a, const TetMesh& b) {
  if (a.NumVertices() != b.NumVertices() || a.NumTets() != b.NumTets()) return false;
  for (Index v = 0; v < a.NumVertices(); ++v)
    if (!test::BitEqual(a.Point(v), b.Point(v))) return false;
  return a.ToData().tets == b.ToData().tets;
}

}  // namespace

TEST_CASE("improve termination names round-trip") {
  for (ImproveTermination t :
       {ImproveTermination::kCyclesDone, ImproveTermination::kConverged, ImproveTermination::kStopped}) {
    ImproveTermination back = ImproveTermination::kStopped;
    REQUIRE(FromString(ToString(t), &back));
    CHECK(back == t);
  }
  ImproveTermination unchanged = ImproveTermination::kConverged;
  CHECK_FALSE(FromString("done", &unchanged));
  CHECK(unchanged == ImproveTermination::kConverged);
}

TEST_CASE("one cycle is exactly the paper's pipeline: SwapFaces, then SmoothMesh") {
  const TetMesh input = Random(RandomMeshKind::kRand1, 600, 3);
  const QualityReport input_quality = ComputeQualityReport(input);
  // Under the never-worse rule, smoothing keeps to the input's angle band.
  const bool never_worse = GENERATE(false, true);
  CAPTURE(never_worse);
  TetMesh by_hand = input;
  ImproveOptions options = PaperPipeline(1);
  options.never_worse = never_worse;
  SwapOptions swap;
  for (const SwapCriterion c : options.swap) {
    swap.criteria = {c};
    SwapFaces(by_hand, swap);
  }
  SmoothOptions smooth = options.smooth_options;
  if (never_worse) smooth.angle_band = {true, input_quality.min_dihedral, input_quality.max_dihedral};
  SmoothMesh(by_hand, smooth);

  TetMesh improved = input;
  const ImproveSummary s = ImproveMesh(improved, options);
  REQUIRE_FALSE(s.fell_back);
  CHECK(s.written.cycle == 1);
  CHECK(s.written.stage == "smooth");
  CHECK(SameMesh(improved, by_hand));
  REQUIRE(s.cycles.size() == 1);
  CHECK(s.kept_cycle == 1);
  CHECK(s.termination == ImproveTermination::kCyclesDone);
  REQUIRE(s.cycles[0].swap_stages.size() == 2);
  CHECK(s.cycles[0].swap_stages[0].summary.criterion == SwapCriterion::kInSphere);
  CHECK(s.cycles[0].swap_stages[1].summary.criterion == SwapCriterion::kMinMax);
  CHECK(s.cycles[0].smoothed);
  CHECK(s.after.min_dihedral == ComputeQualityReport(improved).min_dihedral);
  CHECK(s.before.min_dihedral == ComputeQualityReport(input).min_dihedral);
}

TEST_CASE("more cycles keep every invariant and return the best cycle's mesh") {
  for (const RandomMeshKind kind : {RandomMeshKind::kRand1, RandomMeshKind::kRand2}) {
    INFO(ToString(kind));
    const TetMesh input = Random(kind, 500, 2);
    TetMesh mesh = input;
    const ImproveSummary s = ImproveMesh(mesh, PaperPipeline(3));
    test::CheckMeshInvariants(input, mesh);
    test::CheckBoundaryAreas(input, mesh);
    REQUIRE(s.cycles.size() == 3);
    CHECK(s.termination == ImproveTermination::kCyclesDone);
    REQUIRE(s.kept_cycle >= 1);
    REQUIRE(s.kept_cycle <= 3);
    // The returned mesh is the kept cycle's, and no cycle ranks above it.
    const QualityReport now = ComputeQualityReport(mesh);
    CHECK(now.min_dihedral == s.after.min_dihedral);
    CHECK(now.max_dihedral == s.after.max_dihedral);
    CHECK(s.cycles[s.kept_cycle - 1].after.min_dihedral == s.after.min_dihedral);
    for (const ImproveCycle& c : s.cycles) {
      INFO("cycle " << c.cycle);
      CHECK_FALSE(ImproveRankBetter(c.after, s.after));
    }
    // Never worse than the paper's single cycle.
    CHECK(WorstEndAngle(s.after) >= WorstEndAngle(s.cycles[0].after));
  }
}

TEST_CASE("a cycle that changes nothing ends the run as converged") {
  TetMesh mesh = Random(RandomMeshKind::kRand1, 300, 1);
  ImproveOptions o;
  o.swap = {SwapCriterion::kInSphere};
  o.smooth = false;
  o.cycles = 5;
  const ImproveSummary s = ImproveMesh(mesh, o);
  // In-sphere swapping reaches a locally Delaunay mesh; the next cycle finds nothing to swap.
  CHECK(s.termination == ImproveTermination::kConverged);
  REQUIRE(s.cycles.size() == 2);
  CHECK(s.cycles[1].swap_stages[0].summary.TotalSwaps() == 0);
}

TEST_CASE("a stop ends the run after the current cycle's stages") {
  const TetMesh input = Random(RandomMeshKind::kRand1, 400, 1);
  TetMesh mesh = input;
  int calls = 0;
  RunLimits limits;
  limits.interrupted = [&calls] { return ++calls >= 50; };
  StopCheck stop(limits);
  ImproveOptions o = PaperPipeline(3);
  o.stop = &stop;
  const ImproveSummary s = ImproveMesh(mesh, o);
  CHECK(s.termination == ImproveTermination::kStopped);
  REQUIRE(s.cycles.size() == 1);
  CHECK(s.cycles[0].swap_stages[0].summary.termination == SwapTermination::kStopped);
  CHECK(s.cycles[0].smooth.termination == SmoothTermination::kStopped);
  test::CheckMeshInvariants(input, mesh);
}

TEST_CASE("improve refuses fewer than one cycle") {
  TetMesh mesh = Random(RandomMeshKind::kRand1, 100, 1);
  ImproveOptions o;
  o.cycles = 0;
  CHECK_THROWS_AS(ImproveMesh(mesh, o), Error);
}
