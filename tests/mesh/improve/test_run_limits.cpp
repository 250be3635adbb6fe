// Resource limits (mesh/core/run_limits.h): the stop check says stop for the
// right reason, and swapping and smoothing stopped at any safe point leave a
// valid mesh with the usual guarantees (no inverted tet, volume and
// boundary kept, for the optimizing smoothers a minimum no lower).
#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>
#include <string>

#include "mesh/generate/random_mesh.h"
#include "mesh/core/run_limits.h"
#include "mesh/smooth/smooth.h"
#include "mesh/swap/swap.h"
#include "mesh/core/tet_mesh.h"
#include "quality/criterion.h"

#include "mesh_invariants.h"

using namespace tetopt;

namespace {

TetMesh Rand1(int points, std::uint64_t seed) {
  RandomMeshOptions o;
  o.kind = RandomMeshKind::kRand1;
  o.num_points = points;
  o.seed = seed;
  return GenerateRandomMesh(o);
}

// A stop check that says "interrupted" from its k-th call on.
RunLimits InterruptAfter(int k, int* calls) {
  RunLimits limits;
  limits.interrupted = [k, calls] { return ++*calls >= k; };
  return limits;
}

double CriterionMinimum(const TetMesh& m, quality::Criterion c) {
  double lowest = std::numeric_limits<double>::infinity();
  for (Index t = 0; t < m.NumTetSlots(); ++t) {
    if (!m.IsLive(t)) continue;
    const auto p = m.TetPoints(t);
    lowest = std::min(lowest, quality::TetCriterionQuality(c, p[0], p[1], p[2], p[3]));
  }
  return lowest;
}

void CheckValid(const TetMesh& before, const TetMesh& after) { test::CheckMeshInvariants(before, after, 1e-11); }

}  // namespace

TEST_CASE("stop reasons have stable names") {
  for (const StopReason r :
       {StopReason::kNone, StopReason::kTimeLimit, StopReason::kMemoryLimit, StopReason::kInterrupted}) {
    StopReason back = StopReason::kNone;
    CHECK(FromString(ToString(r), &back));
    CHECK(back == r);
  }
  StopReason unchanged = StopReason::kTimeLimit;
  CHECK_FALSE(FromString("later", &unchanged));
  CHECK(unchanged == StopReason::kTimeLimit);
  SwapTermination s = SwapTermination::kConverged;
  CHECK(FromString(ToString(SwapTermination::kStopped), &s));
  CHECK(s == SwapTermination::kStopped);
  SmoothTermination m = SmoothTermination::kPassesDone;
  CHECK(FromString(ToString(SmoothTermination::kStopped), &m));
  CHECK(m == SmoothTermination::kStopped);
}

TEST_CASE("the stop check stops for the right reason and stays stopped") {
  SECTION("no limits: never stops") {
    StopCheck stop;
    for (int i = 0; i < 1000; ++i) REQUIRE_FALSE(stop.ShouldStop());
    CHECK(stop.reason() == StopReason::kNone);
  }
  SECTION("a time limit of 0 stops at the first check") {
    RunLimits limits;
    limits.time_limit_seconds = 0.0;
    StopCheck stop(limits);
    CHECK(stop.ShouldStop());
    CHECK(stop.reason() == StopReason::kTimeLimit);
    CHECK(stop.ShouldStop());
  }
  SECTION("a memory limit below the resident size stops at the first check") {
    const std::int64_t rss = ResidentSetBytes();
    REQUIRE(rss > 0);
    RunLimits limits;
    limits.max_memory_mb = 0.5 * static_cast<double>(rss) / 1048576.0;
    StopCheck stop(limits);
    CHECK(stop.ShouldStop());
    CHECK(stop.reason() == StopReason::kMemoryLimit);
    CHECK(stop.peak_resident_bytes() > 0);
  }
  SECTION("a memory limit far above it does not") {
    RunLimits limits;
    limits.max_memory_mb = 1e6;
    StopCheck stop(limits);
    for (int i = 0; i < 100; ++i) REQUIRE_FALSE(stop.ShouldStop());
  }
  SECTION("the interrupt callback is polled at every check") {
    int calls = 0;
    StopCheck stop(InterruptAfter(37, &calls));
    int checks = 0;
    while (!stop.ShouldStop()) ++checks;
    CHECK(checks == 36);
    CHECK(stop.reason() == StopReason::kInterrupted);
    CHECK(stop.ShouldStop());
    CHECK(calls == 37);  // not polled again once stopped
  }
}

TEST_CASE("swapping stopped at any safe point leaves a valid mesh") {
  const TetMesh input = Rand1(300, 5);
  TetMesh full = input;
  const SwapSummary done = SwapFaces(full);
  REQUIRE(done.termination == SwapTermination::kConverged);
  std::int64_t full_swaps = 0;
  for (const auto& st : done.stages) full_swaps += st.TotalSwaps();
  REQUIRE(full_swaps > 50);
  for (const int k : {1, 2, 10, 100, 1000}) {
    INFO("stopped at check " << k);
    TetMesh m = input;
    int calls = 0;
    StopCheck stop(InterruptAfter(k, &calls));
    SwapOptions o;
    o.stop = &stop;
    const SwapSummary s = SwapFaces(m, o);
    CHECK(s.termination == SwapTermination::kStopped);
    CHECK(stop.reason() == StopReason::kInterrupted);
    // A stopped stage ends the run: the later stages do not run.
    CHECK(s.stages.size() <= o.criteria.size());
    CHECK(s.stages.back().termination == SwapTermination::kStopped);
    std::int64_t swaps = 0, tried = 0;
    for (const auto& st : s.stages) {
      swaps += st.TotalSwaps();
      tried += st.faces_tried;
    }
    CHECK(tried == k - 1);  // one check before each tried face
    CHECK(swaps <= tried);
    CheckValid(input, m);
  }
}

TEST_CASE("smoothing stopped at any safe point leaves a valid, no worse mesh") {
  TetMesh input = Rand1(300, 7);
  SwapFaces(input);
  for (const SmoothMethod method : {SmoothMethod::kSmartLaplacian, SmoothMethod::kOptimize}) {
    for (const int k : {1, 2, 50, 400}) {
      INFO("method " << static_cast<int>(method) << ", stopped at check " << k);
      TetMesh m = input;
      SmoothOptions o;
      o.spec = {method, quality::Criterion::kMaxMinSine};
      o.passes = 6;
      int calls = 0;
      StopCheck stop(InterruptAfter(k, &calls));
      o.stop = &stop;
      const SmoothSummary s = SmoothMesh(m, o);
      CHECK(s.termination == SmoothTermination::kStopped);
      std::int64_t visited = 0;
      for (const SmoothPassStats& p : s.passes) visited += p.calls;
      CHECK(visited == k - 1);  // one check before each vertex move
      CHECK(s.passes.size() ==
            static_cast<std::size_t>((k - 1 + s.interior_vertices - 1) / s.interior_vertices));
      CheckValid(input, m);
      CHECK(CriterionMinimum(m, o.spec.criterion) >= CriterionMinimum(input, o.spec.criterion));
    }
  }
}
