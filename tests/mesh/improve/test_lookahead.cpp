// The lookahead pass (mesh/improve/lookahead.h) on meshes where the greedy
// schedule has stopped (the corpus, and rotated, translated and scaled
// copies written with 9 and 17 digits): every invariant of the reconnections holds, fixed
// vertices stay bit for bit, every created tet is positive in doubles, and
// the worst quality never falls; on the generated meshes it finds
// reconnections that pay only after smoothing.
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "mesh/improve/improve.h"
#include "mesh/improve/lookahead.h"
#include "mesh/reconnect/reconnection.h"
#include "mesh_invariants.h"
#include "placement.h"
#include "test_corpus.h"

using namespace tetopt;

namespace {

double MinQuality(const TetMesh& mesh, const quality::TetQuality& q) {
  double m = std::numeric_limits<double>::infinity();
  for (Index t = 0; t < mesh.NumTetSlots(); ++t)
    if (mesh.IsLive(t)) m = std::min(m, TetQualityOf(mesh, q, t));
  return m;
}

// The aggressive preset without its lookahead: where the greedy operations stop.
TetMesh Greedy(const TetMesh& input) {
  TetMesh m = input;
  ImproveOptions o = AggressiveOptions();
  o.smooth_options.threads = 1;
  o.schedule_options.lookahead_tets = 0;
  ImproveMesh(m, o);
  return m;
}

}  // namespace

TEST_CASE("the lookahead keeps every invariant and never lowers the worst quality", "[lookahead]") {
  std::vector<test::CorpusMesh> corpus = test::BaseCorpus();
  const TetMesh r1 = corpus[3].mesh;
  corpus.push_back({"rand1 300 rotated, 9 digits",
                    test::Placed(r1, test::TiltedRotation(), Eigen::Vector3d::Zero(), 1.0, 9)});
  corpus.push_back({"rand1 300 translated, 17 digits",
                    test::Placed(r1, Eigen::Matrix3d::Identity(), {1000, -2000, 500}, 1.0, 17)});
  corpus.push_back({"rand1 300 scaled by 1e-3, 9 digits",
                    test::Placed(r1, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 1e-3, 9)});
  corpus.push_back({"rand1 600 seed 1", test::Generated(RandomMeshKind::kRand1, 600, 1)});
  std::int64_t applied_on_generated = 0;
  for (const test::CorpusMesh& c : corpus) {
    INFO(c.name);
    const TetMesh start = Greedy(c.mesh);
    TetMesh m = start;
    SwapContext context(m);
    LookaheadOptions o;
    o.max_tets = 48;
    o.smooth = AggressiveOptions().smooth_options;
    o.smooth.threads = 1;
    std::vector<char> touched(m.NumVertices(), 0);
    o.touched_vertices = &touched;
    const LookaheadSummary s = LookaheadPass(m, context, o);
    m.Compact();
    // Every tet of a changed neighbourhood beats that neighbourhood's old
    // minimum, so no new tet is as bad as the old worst.
    const auto at_worst = [&](const TetMesh& mesh) {
      Index n = 0;
      for (Index t = 0; t < mesh.NumTetSlots(); ++t)
        n += mesh.IsLive(t) && TetQualityOf(mesh, o.rules.quality, t) <= s.worst_before;
      return n;
    };
    CHECK(at_worst(m) <= at_worst(start));
    const double tolerance = std::max(1e-12, context.volume_budget() / start.Volume() + 1e-14);
    test::CheckMeshInvariants(start, m, tolerance);
    CHECK(test::CountCreatedNotPositiveInDoubles(start, m) == 0);
    CHECK(s.worst_before == MinQuality(start, o.rules.quality));
    CHECK(s.worst_after == MinQuality(m, o.rules.quality));
    CHECK(s.worst_after >= s.worst_before);
    CHECK(s.tets_tried > 0);
    CHECK(s.applied <= s.tets_tried);
    // Only the vertices of applied plans' tets are flagged, and only those move.
    const std::int64_t flagged = std::count(touched.begin(), touched.end(), 1);
    CHECK((s.applied == 0) == (flagged == 0));
    for (Index v = 0; v < m.NumVertices(); ++v)
      if (!touched[v]) CHECK(test::BitEqual(m.Point(v), start.Point(v)));
    if (c.name.rfind("rand", 0) == 0) applied_on_generated += s.applied;
  }
  // Where the greedy schedule stopped, some reconnection pays after smoothing.
  CHECK(applied_on_generated > 0);
}

// Whether the schedule ends higher with the lookahead than without depends
// on the path (a GCC build gains on this mesh, a clang build ties), so this
// checks that it runs and is counted, not by how much it wins.
TEST_CASE("the schedule runs the lookahead after its rounds and counts what it applies", "[lookahead]") {
  const TetMesh input = test::Generated(RandomMeshKind::kRand1, 600, 1);
  ImproveOptions o = AggressiveOptions();
  o.smooth_options.threads = 1;
  TetMesh with = input;
  const ImproveSummary s = ImproveMesh(with, o);
  const ScheduleSummary& sch = s.cycles.at(0).schedule;
  CHECK(sch.lookahead_passes > 0);
  CHECK(sch.lookahead_applied > 0);
  std::int64_t by_round = 0;
  for (const ScheduleRound& r : sch.rounds) by_round += r.lookahead_applied;
  CHECK(by_round == sch.lookahead_applied);
  CHECK(sch.worst_after == Approx(MinQuality(with, o.schedule_options.reconnect.rules.quality)));
}

// With boundary sliding, the lookahead slides the plans' boundary vertices
// within their planar facets and along their straight segments, as the
// focused smoothing does; corners and the other fixed vertices stay bit for
// bit, and the volume stays within the context's budget.
TEST_CASE("a sliding lookahead keeps boundary vertices on their facets and segments", "[lookahead][slide]") {
  std::vector<test::CorpusMesh> corpus;
  const TetMesh r1 = test::Generated(RandomMeshKind::kRand1, 600, 1);
  corpus.push_back({"rand1 600 seed 1", r1});
  corpus.push_back({"rand1 600 rotated, 17 digits",
                    test::Placed(r1, test::TiltedRotation(), Eigen::Vector3d::Zero(), 1.0, 17)});
  corpus.push_back({"rand2 400 seed 2", test::Generated(RandomMeshKind::kRand2, 400, 2)});
  std::int64_t slid = 0;
  for (const test::CorpusMesh& c : corpus) {
    INFO(c.name);
    const TetMesh start = Greedy(c.mesh);
    TetMesh m = start;
    SwapContext context(m);
    const SlideConstraints slide = SlideConstraints::Build(m, context.facets(), context.rules().tolerance);
    LookaheadOptions o;
    o.max_tets = 48;
    o.window = 0.2;
    o.smooth = AggressiveOptions().smooth_options;
    o.smooth.threads = 1;
    o.slide = &slide;
    std::vector<char> touched(m.NumVertices(), 0);
    o.touched_vertices = &touched;
    const LookaheadSummary s = LookaheadPass(m, context, o);
    m.Compact();
    CHECK(m.CheckConsistency().empty());
    CHECK(m.CountNonPositive() == 0);
    CHECK(test::CountCreatedNotPositiveInDoubles(start, m) == 0);
    REQUIRE(m.NumVertices() == start.NumVertices());
    CHECK(m.BoundaryVertexFlags() == start.BoundaryVertexFlags());
    CHECK(std::abs(context.volume_change()) <= context.volume_budget());
    CHECK(m.Volume() == Approx(start.Volume()).epsilon(std::max(1e-12, context.volume_budget() / start.Volume() + 1e-14)));
    CHECK(s.worst_after >= s.worst_before);
    CHECK(s.worst_after == MinQuality(m, o.rules.quality));
    for (Index v = 0; v < m.NumVertices(); ++v) {
      const Eigen::Vector3d moved = m.Point(v) - start.Point(v);
      if (!touched[v]) CHECK(test::BitEqual(m.Point(v), start.Point(v)));
      if (!context.IsFixed(v) || moved.isZero(0.0)) continue;
      // A boundary vertex moved: only a slidable one, within its plane or along its line.
      REQUIRE(slide.IsSlidable(v));
      ++slid;
      const double scale = std::max(1.0, start.Point(v).norm());
      if (slide.kind[v] == SlideKind::kFacet) CHECK(std::abs(moved.dot(slide.direction[v])) <= 1e-13 * scale);
      else CHECK(moved.cross(slide.direction[v]).norm() <= 1e-13 * scale);
    }
  }
  // Some plan's best smoothing slid a boundary vertex.
  CHECK(slid > 0);
}
