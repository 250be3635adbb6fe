// The per-slot quality cache (mesh/reconnect/tet_quality_cache.h): its
// check catches a stale slot, and after a reconnection pass, a lookahead
// pass and a whole schedule (fixed and sliding, the default measure and a
// user-written one) every slot still equals a fresh evaluation bit for bit;
// compacting keeps each entry with its tet. A pass given a cache decides
// exactly as one that evaluates every tet itself.
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <vector>

#include "mesh/core/spatial_order.h"
#include "mesh/improve/improve.h"
#include "mesh/improve/lookahead.h"
#include "mesh/improve/quality_schedule.h"
#include "mesh/reconnect/reconnect_pass.h"
#include "mesh/reconnect/tet_quality_cache.h"
#include "mesh_invariants.h"
#include "reconnect_fixtures.h"
#include "test_corpus.h"

using namespace tetopt;

namespace {

bool SameTets(const TetMesh& a, const TetMesh& b) {
  if (a.NumTetSlots() != b.NumTetSlots()) return false;
  for (Index t = 0; t < a.NumTetSlots(); ++t)
    if (a.TetVertices(t) != b.TetVertices(t)) return false;
  return true;
}

// The same live tets, in any slots.
bool SameTetSet(const TetMesh& a, const TetMesh& b) {
  const auto live = [](const TetMesh& m) {
    std::vector<Tet> tets;
    for (Index t = 0; t < m.NumTetSlots(); ++t)
      if (m.IsLive(t)) tets.push_back(m.TetVertices(t));
    std::sort(tets.begin(), tets.end());
    return tets;
  };
  return live(a) == live(b);
}

}  // namespace

TEST_CASE("the quality cache's check finds a slot left stale", "[reconnect][cache]") {
  TetMesh m = test::Generated(RandomMeshKind::kRand1, 300, 7);
  const quality::TetQuality quality;
  TetQualityCache cache(m, quality);
  REQUIRE(cache.size() == m.NumTetSlots());
  CHECK(cache.CheckConsistency().empty());
  CHECK(cache.Min() == test::MinQuality(m, quality));
  // Move an interior vertex a little without telling the cache.
  const std::vector<char> boundary = m.BoundaryVertexFlags();
  Index v = 0;
  while (boundary[v]) ++v;
  const Eigen::Vector3d old = m.Point(v);
  m.SetPoint(v, old + Eigen::Vector3d(1e-6, -1e-6, 1e-6));
  CHECK_FALSE(cache.CheckConsistency().empty());
  std::vector<Index> star;
  cache.RefreshStar(v, star);
  CHECK(cache.CheckConsistency().empty());
  // A new slot the cache was not told about.
  const Tet first = m.TetVertices(0);
  const int region = m.Region(0);
  m.RemoveTet(0);
  CHECK_FALSE(cache.CheckConsistency().empty());
  cache.Refresh(0);
  CHECK(cache.CheckConsistency().empty());
  CHECK(cache[0] == std::numeric_limits<double>::infinity());
  m.NewTet(first, region);  // reuses slot 0
  CHECK_FALSE(cache.CheckConsistency().empty());
  cache.Refresh(0);
  CHECK(cache.CheckConsistency().empty());
}

TEST_CASE("a reconnection pass keeps its cache valid and decides as without one", "[reconnect][cache]") {
  for (const test::CorpusMesh& c : test::BaseCorpus()) {
    INFO(c.name);
    TetMesh plain = c.mesh, cached = c.mesh;
    SwapContext plain_context(plain), cached_context(cached);
    ReconnectOptions o;
    const ReconnectSummary sp = ReconnectPass(plain, plain_context, o);
    TetQualityCache cache(cached, o.rules.quality);
    o.cache = &cache;
    const ReconnectSummary sc = ReconnectPass(cached, cached_context, o);
    CHECK(cache.CheckConsistency().empty());
    CHECK(sc.Applied() == sp.Applied());
    CHECK(sc.worst_after == sp.worst_after);
    CHECK(SameTets(cached, plain));
    // Compacting through the cache keeps every entry with its tet.
    cache.Compact(cached);
    CHECK(cached.NumTets() == cached.NumTetSlots());
    CHECK(cache.CheckConsistency().empty());
    CHECK(cache.Min() == sc.worst_after);
    // So does a renumbering in space, which leaves the same tets.
    cache.Reorder(cached, SpatialTetOrder(cached));
    CHECK(cache.CheckConsistency().empty());
    CHECK(SameTetSet(cached, plain));
  }
}

TEST_CASE("a lookahead pass keeps its cache valid", "[lookahead][cache]") {
  for (const bool slide : {false, true}) {
    INFO("slide " << slide);
    TetMesh m = test::Generated(RandomMeshKind::kRand1, 600, 1);
    SwapContext context(m);
    const SlideConstraints constraints =
        SlideConstraints::Build(m, context.facets(), context.rules().tolerance);
    LookaheadOptions o;
    o.max_tets = 40;
    o.window = 1.0;
    o.slide = slide ? &constraints : nullptr;
    TetQualityCache cache(m, o.rules.quality);
    o.cache = &cache;
    const LookaheadSummary s = LookaheadPass(m, context, o);
    CHECK(s.applied > 0);
    CHECK(cache.CheckConsistency().empty());
    CHECK(s.worst_after == test::MinQuality(m, o.rules.quality));
  }
}

TEST_CASE("after a whole schedule the cache equals a fresh evaluation", "[reconnect][schedule][cache]") {
  const test::VolumeOverRmsEdge measure;
  std::vector<test::CorpusMesh> corpus = test::BaseCorpus();
  corpus.push_back({"rand1 600 seed 1", test::Generated(RandomMeshKind::kRand1, 600, 1)});
  for (const test::CorpusMesh& c : corpus) {
    for (const BoundaryMode boundary : {BoundaryMode::kFixed, BoundaryMode::kSlide}) {
      for (const bool custom : {false, true}) {
        // The spatial renumbering runs by default; once without it.
        const bool spatial = !(custom && boundary == BoundaryMode::kSlide);
        INFO(c.name << ", boundary " << ToString(boundary) << (custom ? ", a user measure" : "")
                    << (spatial ? "" : ", tets in input order"));
        TetMesh m = c.mesh;
        SwapContext context(m);
        ScheduleOptions o = AggressiveOptions().schedule_options;
        o.boundary = boundary;
        o.spatial_order = spatial;
        if (custom) {
          o.reconnect.rules.quality = quality::TetQuality::FromMeasure(measure);
          o.reconnect.threshold = 0.6;
        }
        TetQualityCache cache(m, o.reconnect.rules.quality);
        o.cache = &cache;
        const ScheduleSummary s = RunQualitySchedule(m, context, o);
        CHECK(cache.CheckConsistency().empty());
        CHECK(m.NumTets() == m.NumTetSlots());  // compacted, with the cache
        CHECK(s.worst_after == test::MinQuality(m, o.reconnect.rules.quality));
        CHECK(m.CountNonPositive() == 0);
        CHECK(m.CheckConsistency().empty());
        double previous = s.worst_before;
        for (const ScheduleRound& r : s.rounds) {
          CHECK(r.worst >= previous);
          previous = r.worst;
        }
        if (c.name.rfind("rand", 0) == 0) CHECK(s.reconnections + s.smoothing_moves > 10);
      }
    }
  }
}
