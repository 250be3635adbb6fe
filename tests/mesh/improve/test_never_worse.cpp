// Never worse, end to end (issue 16): every mesh of the test corpus through
// each of the four swap orders followed by each smoother, and through runs
// stopped inside each stage. The mesh returned never has a smaller minimum
// or a larger maximum dihedral angle than the input, every tet it created
// is positive in plain doubles, and the summary says truthfully which
// stage's mesh it is and which stages made the worst angles worse.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "mesh/improve/improve.h"
#include "mesh/io/mesh_io.h"
#include "mesh/generate/random_mesh.h"
#include "mesh/core/run_limits.h"
#include "test_budget.h"

#include "mesh_invariants.h"
#include "test_corpus.h"

using namespace tetopt;

namespace {

using test::CorpusMesh;
using test::Generated;

// The base corpus and a uniform mesh.
std::vector<CorpusMesh> Corpus() {
  std::vector<CorpusMesh> corpus = test::BaseCorpus();
  corpus.push_back({"uniform 300", Generated(RandomMeshKind::kUniform, 300, 9)});
  return corpus;
}

const std::vector<std::vector<SwapCriterion>> kSwapOrders = {
    {SwapCriterion::kInSphere},
    {SwapCriterion::kMinMax},
    {SwapCriterion::kInSphere, SwapCriterion::kMinMax},
    {SwapCriterion::kMinMax, SwapCriterion::kInSphere}};

std::vector<SmoothSpec> Smoothers() {
  using quality::Criterion;
  std::vector<SmoothSpec> s = {{SmoothMethod::kLaplacian, Criterion::kMaxMinAngle},
                               {SmoothMethod::kSmartLaplacian, Criterion::kMaxMinAngle},
                               {SmoothMethod::kSmartLaplacian, Criterion::kMinMaxAngle},
                               {SmoothMethod::kCeres, Criterion::kMaxMinSine}};
  for (const Criterion c : {Criterion::kMaxMinAngle, Criterion::kMinMaxAngle, Criterion::kMaxMinCosine,
                            Criterion::kMinMaxCosine, Criterion::kMaxMinSine, Criterion::kMaxMinAspect})
    s.push_back({SmoothMethod::kOptimize, c});
  return s;
}

// What the summary of a never-worse run must say, checked against the mesh.
void CheckNeverWorse(const TetMesh& input, const TetMesh& output, const ImproveSummary& s) {
  test::CheckMeshInvariants(input, output, std::max(1e-12, s.volume_budget / input.Volume() + 1e-14));
  CHECK(test::CountCreatedNotPositiveInDoubles(input, output) == 0);
  const QualityReport before = ComputeQualityReport(input), after = ComputeQualityReport(output);
  CHECK(after.min_dihedral >= before.min_dihedral);
  CHECK(after.max_dihedral <= before.max_dihedral);
  CHECK(WorstEndAngle(after) >= WorstEndAngle(before));
  // The summary's figures are the mesh's.
  CHECK(s.after.min_dihedral == after.min_dihedral);
  CHECK(s.after.max_dihedral == after.max_dihedral);
  // A fallback is never silent: it names a stage whose mesh was not worse,
  // and the result it replaced was worse.
  if (s.fell_back) CHECK_FALSE(NoWorseThan(s.result, s.before));
  // Every stage that made the worst angles worse is listed, and no other.
  std::size_t expected = 0;
  QualityReport previous = s.before;
  for (const ImproveCycle& c : s.cycles) {
    for (const ImproveSwapStage& st : c.swap_stages) {
      expected += !NoWorseThan(st.quality, previous);
      previous = st.quality;
    }
    if (c.smoothed) {
      expected += !NoWorseThan(c.smooth.after, previous);
      previous = c.smooth.after;
    }
  }
  CHECK(s.regressions.size() == expected);
  for (const ImproveRegression& r : s.regressions)
    CHECK((r.min_after < r.min_before || r.max_after > r.max_before));
}

}  // namespace

TEST_CASE("every swap order and smoother, on every corpus mesh, is never worse than its input", "[never-worse]") {
  const std::vector<SmoothSpec> smoothers = Smoothers();
  int runs = 0, improved = 0, fell_back = 0;
  for (const CorpusMesh& c : Corpus()) {
    const QualityReport input = ComputeQualityReport(c.mesh);
    for (std::size_t order = 0; order < kSwapOrders.size(); ++order) {
      for (std::size_t k = 0; k < smoothers.size(); k += test::kBudgetStride) {
        CAPTURE(c.name, order, ToString(smoothers[k]));
        TetMesh m = c.mesh;
        ImproveOptions o;
        o.swap = kSwapOrders[order];
        o.smooth_options.spec = smoothers[k];
        o.smooth_options.passes = 3;
        const ImproveSummary s = ImproveMesh(m, o);
        CheckNeverWorse(c.mesh, m, s);
        ++runs;
        improved += WorstEndAngle(s.after) > WorstEndAngle(input);
        fell_back += s.fell_back;
      }
    }
  }
  // Work was done: most runs raise the worst angle, and the guard is the
  // exception, not the rule.
  CAPTURE(runs, improved, fell_back);
  CHECK(improved > runs / 2);
  CHECK(fell_back < runs / 4);
}

TEST_CASE("a run stopped inside each stage returns a mesh no worse than its input", "[never-worse]") {
  const TetMesh input = Generated(RandomMeshKind::kRand2, 1500, 4);
  ImproveOptions o;  // the paper's pipeline
  o.smooth_options.passes = 2;
  // Where the safe points are: one per face tried, then one per vertex move.
  TetMesh full_mesh = input;
  const ImproveSummary full = ImproveMesh(full_mesh, o);
  REQUIRE(full.cycles.size() == 1);
  const auto& stages = full.cycles[0].swap_stages;
  const std::int64_t insphere = stages[0].summary.faces_tried, minmax = stages[1].summary.faces_tried;
  const std::int64_t moves = full.cycles[0].smooth.counters.Calls();
  struct Point {
    const char* stage;
    std::int64_t polls;
  };
  for (const Point p : {Point{"swap insphere", insphere / 2}, Point{"swap minmax", insphere + minmax / 2},
                        Point{"smooth", insphere + minmax + moves / 2}}) {
    CAPTURE(p.stage, p.polls);
    std::int64_t polls = 0;
    RunLimits limits;
    limits.interrupted = [&polls, &p] { return ++polls > p.polls; };
    StopCheck stop(limits);
    ImproveOptions stopped = o;
    stopped.stop = &stop;
    TetMesh m = input;
    const ImproveSummary s = ImproveMesh(m, stopped);
    CHECK(s.termination == ImproveTermination::kStopped);
    CheckNeverWorse(input, m, s);
    // The stop came inside the stage it was aimed at: the first stage that
    // ended as stopped (the later ones stop at their first safe point).
    const ImproveCycle& c = s.cycles.at(0);
    std::string first_stopped = "none";
    for (const ImproveSwapStage& st : c.swap_stages)
      if (first_stopped == "none" && st.summary.termination == SwapTermination::kStopped)
        first_stopped = std::string("swap ") + ToString(st.summary.criterion);
    if (first_stopped == "none" && c.smoothed && c.smooth.termination == SmoothTermination::kStopped)
      first_stopped = "smooth";
    CHECK(first_stopped == p.stage);
  }
}
