// The worst-first reconnection pass and the quality-driven schedule on a
// corpus (tests/data meshes with regions and interfaces, the real house2
// mesh, generated rand1 / rand2, and rotated, translated and scaled copies
// written with 17 and 9 digits): no inverted tet, the volume kept, the
// vertices and boundary vertices unchanged, every created tet positive in
// doubles, and the worst quality never lower, pass by pass and round by round.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "mesh/generate/random_mesh.h"
#include "mesh/improve/improve.h"
#include "mesh/io/mesh_io.h"
#include "mesh/core/near_coplanar.h"
#include "mesh/reconnect/reconnect_pass.h"
#include "mesh/smooth/boundary_slide.h"
#include "mesh_invariants.h"
#include "test_corpus.h"
#include "reconnect_fixtures.h"

using namespace tetopt;
using Eigen::Vector3d;

namespace {

using test::CorpusMesh;
using test::Generated;

std::vector<CorpusMesh> Corpus() {
  std::vector<CorpusMesh> corpus = test::BaseCorpus();
  const TetMesh r1 = corpus[3].mesh;  // rand1 300
  const Eigen::Matrix3d tilt = test::TiltedRotation();
  corpus.push_back({"rand1 300 rotated, 17 digits", test::Placed(r1, tilt, Vector3d::Zero(), 1.0, 17)});
  corpus.push_back({"rand1 300 rotated, 9 digits", test::Placed(r1, tilt, Vector3d::Zero(), 1.0, 9)});
  corpus.push_back({"rand1 300 translated, 17 digits", test::Placed(r1, Eigen::Matrix3d::Identity(), {1000, -2000, 500}, 1.0, 17)});
  corpus.push_back({"rand1 300 scaled by 1e-3, 9 digits", test::Placed(r1, Eigen::Matrix3d::Identity(), Vector3d::Zero(), 1e-3, 9)});
  return corpus;
}

// The volume tolerance of a run whose boundary swaps had `budget` (absolute).
double VolumeTolerance(const TetMesh& input, double budget) {
  return std::max(1e-12, budget / input.Volume() + 1e-14);
}

}  // namespace

TEST_CASE("the reconnection pass keeps every invariant and never lowers the worst quality", "[reconnect]") {
  for (const CorpusMesh& c : Corpus()) {
    INFO(c.name);
    for (const bool freeze : {false, true}) {
      TetMesh m = c.mesh;
      SwapContext context(m);
      ReconnectOptions o;
      o.rules.freeze_boundary = freeze;
      o.threshold = std::numeric_limits<double>::infinity();  // every tet is queued
      const ReconnectSummary s = ReconnectPass(m, context, o);
      m.Compact();
      test::CheckMeshInvariants(c.mesh, m, VolumeTolerance(c.mesh, context.volume_budget()));
      CHECK(test::CountCreatedNotPositiveInDoubles(c.mesh, m) == 0);
      CHECK(s.worst_after >= s.worst_before);
      CHECK(s.worst_after == test::MinQuality(m, o.rules.quality));
      CHECK(s.termination == ReconnectTermination::kQueueEmpty);
      if (freeze) {
        CHECK(s.boundary_edge_removals == 0);
        CHECK(test::BoundaryFaces(m) == test::BoundaryFaces(c.mesh));
      }
      // The generated meshes are poor: the pass must find work there.
      if (c.name.rfind("rand", 0) == 0) CHECK(s.Applied() > 20);
    }
  }
}

TEST_CASE("a user-written measure drives the reconnection pass", "[reconnect]") {
  const test::VolumeOverRmsEdge measure;
  const TetMesh input = Generated(RandomMeshKind::kRand1, 300, 3);
  TetMesh m = input;
  SwapContext context(m);
  ReconnectOptions o;
  o.rules.quality = quality::TetQuality::FromMeasure(measure);
  o.threshold = 0.5;
  const ReconnectSummary s = ReconnectPass(m, context, o);
  m.Compact();
  test::CheckMeshInvariants(input, m);
  CHECK(s.Applied() > 10);
  CHECK(s.worst_after > s.worst_before);
  CHECK(test::MinQuality(m, o.rules.quality) == s.worst_after);
  // The default measure (min sine) would decide differently.
  TetMesh d = input;
  SwapContext dc(d);
  ReconnectOptions od;
  od.threshold = 0.5;
  const ReconnectSummary sd = ReconnectPass(d, dc, od);
  CHECK(sd.Applied() != s.Applied());
}

TEST_CASE("the schedule keeps every invariant and its worst quality rises round by round", "[reconnect][schedule]") {
  for (const CorpusMesh& c : Corpus()) {
    INFO(c.name);
    TetMesh m = c.mesh;
    ImproveOptions o = AggressiveOptions();
    o.smooth_options.threads = 1;
    const ImproveSummary s = ImproveMesh(m, o);
    test::CheckMeshInvariants(c.mesh, m, VolumeTolerance(c.mesh, s.volume_budget));
    CHECK(test::CountCreatedNotPositiveInDoubles(c.mesh, m) == 0);
    CHECK(NoWorseThan(s.after, s.before));
    REQUIRE(s.cycles.size() == 1);
    const ScheduleSummary& sch = s.cycles[0].schedule;
    REQUIRE(!sch.rounds.empty());
    double previous = sch.worst_before;
    for (const ScheduleRound& r : sch.rounds) {
      CHECK(r.worst >= previous);
      CHECK(r.reconnect.worst_after >= r.reconnect.worst_before);
      previous = r.worst;
    }
    CHECK(sch.worst_after == previous);
  }
}

TEST_CASE("with a user-written measure the schedule's worst quality rises round by round", "[reconnect][schedule]") {
  const test::VolumeOverRmsEdge measure;
  const TetMesh input = Generated(RandomMeshKind::kRand1, 400, 5);
  TetMesh m = input;
  ImproveOptions o = AggressiveOptions();
  o.smooth_options.threads = 1;
  o.schedule_options.reconnect.rules.quality = quality::TetQuality::FromMeasure(measure);
  o.schedule_options.reconnect.threshold = 0.6;
  const ImproveSummary s = ImproveMesh(m, o);
  test::CheckMeshInvariants(input, m);
  const ScheduleSummary& sch = s.cycles.at(0).schedule;
  CHECK(sch.reconnections > 10);
  CHECK(sch.worst_after > sch.worst_before);
  double previous = sch.worst_before;
  for (const ScheduleRound& r : sch.rounds) {
    CHECK(r.worst >= previous);
    previous = r.worst;
  }
  CHECK(test::MinQuality(m, o.schedule_options.reconnect.rules.quality) == Approx(sch.worst_after));
}

TEST_CASE("the aggressive schedule beats the paper's pipeline on rand1", "[reconnect][schedule]") {
  const TetMesh input = Generated(RandomMeshKind::kRand1, 600, 1);
  ImproveOptions paper;
  paper.smooth_options.threads = 1;
  TetMesh p = input;
  const ImproveSummary sp = ImproveMesh(p, paper);
  ImproveOptions aggressive = AggressiveOptions();
  aggressive.smooth_options.threads = 1;
  TetMesh a = input;
  const ImproveSummary sa = ImproveMesh(a, aggressive);
  INFO("paper " << sp.after.min_dihedral << " / " << sp.after.max_dihedral << ", aggressive "
                << sa.after.min_dihedral << " / " << sa.after.max_dihedral);
  CHECK(sa.after.min_dihedral > sp.after.min_dihedral);
  // Min sine rates an angle near 180 degrees like its supplement.
  CHECK(WorstEndAngle(sa.after) > WorstEndAngle(sp.after));
  CHECK(a.NumVertices() == input.NumVertices());
}

TEST_CASE("with sliding, boundary vertices stay on their facets and segments and corners stay", "[reconnect][slide]") {
  for (const CorpusMesh& c : Corpus()) {
    INFO(c.name);
    const BoundaryFacets facets(c.mesh, kDefaultCoplanarTolerance);
    const SlideConstraints slide = SlideConstraints::Build(c.mesh, facets, kDefaultCoplanarTolerance);
    TetMesh m = c.mesh;
    ImproveOptions o = AggressiveOptions();
    o.smooth_options.threads = 1;
    o.schedule_options.boundary = BoundaryMode::kSlide;
    const ImproveSummary s = ImproveMesh(m, o);
    REQUIRE(m.NumVertices() == c.mesh.NumVertices());
    CHECK(m.CheckConsistency().empty());
    CHECK(m.CountNonPositive() == 0);
    CHECK(test::CountCreatedNotPositiveInDoubles(c.mesh, m) == 0);
    CHECK(m.Volume() == Approx(c.mesh.Volume()).epsilon(VolumeTolerance(c.mesh, s.volume_budget)));
    CHECK(NoWorseThan(s.after, s.before));
    Eigen::AlignedBox3d box;
    for (Index v = 0; v < c.mesh.NumVertices(); ++v) box.extend(c.mesh.Point(v));
    const double size = box.diagonal().norm();
    Index moved = 0, off = 0;
    for (Index v = 0; v < c.mesh.NumVertices(); ++v) {
      const Vector3d d = m.Point(v) - c.mesh.Point(v);
      switch (slide.kind[v]) {
        case SlideKind::kInterior: break;
        case SlideKind::kFixed:
          if (!test::BitEqual(m.Point(v), c.mesh.Point(v))) UNSCOPED_INFO("fixed vertex " << v << " moved");
          off += !test::BitEqual(m.Point(v), c.mesh.Point(v));
          break;
        case SlideKind::kFacet:
          moved += d.norm() > 0.0;
          if (std::abs(d.dot(slide.direction[v])) > 1e-12 * size) UNSCOPED_INFO("facet vertex " << v << " off by " << d.dot(slide.direction[v]) / size);
          off += std::abs(d.dot(slide.direction[v])) > 1e-12 * size;
          break;
        case SlideKind::kSegment:
          moved += d.norm() > 0.0;
          if (d.cross(slide.direction[v]).norm() > 1e-12 * size) UNSCOPED_INFO("segment vertex " << v << " off by " << d.cross(slide.direction[v]).norm() / size);
          off += d.cross(slide.direction[v]).norm() > 1e-12 * size;
          break;
      }
    }
    CHECK(off == 0);
    if (c.name.rfind("rand", 0) == 0) CHECK(moved > 10);
    const ScheduleSummary& sch = s.cycles.at(0).schedule;
    if (c.name.rfind("rand", 0) == 0) CHECK(sch.boundary_moves > 10);
    double previous = sch.worst_before;
    for (const ScheduleRound& r : sch.rounds) {
      CHECK(r.worst >= previous);
      previous = r.worst;
    }
  }
}

TEST_CASE("the reconnection and schedule enums round-trip through their names", "[reconnect]") {
  const auto round_trip = [](auto value, std::string_view bogus) {
    decltype(value) parsed{};
    REQUIRE(FromString(ToString(value), &parsed));
    CHECK(parsed == value);
    decltype(value) unchanged = value;
    CHECK_FALSE(FromString(bogus, &unchanged));
    CHECK(unchanged == value);
  };
  for (int i = 0; i < kNumReconnectResults; ++i) round_trip(static_cast<ReconnectResult>(i), "bogus");
  round_trip(ReconnectKind::kEdgeRemoval, "edge");
  round_trip(ReconnectKind::kMultiFaceRemoval, "faces");
  for (const ReconnectTermination t : {ReconnectTermination::kQueueEmpty, ReconnectTermination::kOperationLimit,
                                       ReconnectTermination::kStopped})
    round_trip(t, "empty");
  for (const ScheduleTermination t : {ScheduleTermination::kConverged, ScheduleTermination::kRoundsDone,
                                      ScheduleTermination::kBudgetSpent, ScheduleTermination::kStopped})
    round_trip(t, "done");
  round_trip(BoundaryMode::kFixed, "sliding");
  round_trip(BoundaryMode::kSlide, "");
  for (const SlideKind k : {SlideKind::kInterior, SlideKind::kFacet, SlideKind::kSegment, SlideKind::kFixed})
    round_trip(k, "corner");
  CHECK(std::string(ToString(ReconnectResult::kNoImprovement)) == "no_improvement");
  CHECK(std::string(ToString(BoundaryMode::kSlide)) == "slide");
}
