// Edge removal: the ring triangulation of Klincsek's dynamic programming is
// the best one, as brute-force enumeration finds it; interior rings of 3 to
// 7 tets and open boundary rings are removed exactly when that raises their
// minimum quality, with the triangulation brute force finds best.
#include <catch2/catch.hpp>

#include <algorithm>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "mesh/core/predicates.h"
#include "mesh/core/near_coplanar.h"
#include "mesh/reconnect/edge_removal.h"
#include "mesh/reconnect/ring_triangulation.h"
#include "reconnect_fixtures.h"

using namespace tetopt;
using Eigen::Vector3d;

namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();

// Every triangulation of the polygon lo..hi, as lists of triangles.
void Enumerate(int lo, int hi, std::vector<RingTriangle>& current,
               const std::function<void(const std::vector<RingTriangle>&)>& visit) {
  // Triangulate a list of pending sub-polygons one at a time.
  std::function<void(std::vector<std::pair<int, int>>)> rec = [&](std::vector<std::pair<int, int>> pending) {
    while (!pending.empty() && pending.back().second - pending.back().first < 2) pending.pop_back();
    if (pending.empty()) {
      visit(current);
      return;
    }
    const auto [i, j] = pending.back();
    pending.pop_back();
    for (int k = i + 1; k < j; ++k) {
      current.push_back({i, k, j});
      auto next = pending;
      next.push_back({i, k});
      next.push_back({k, j});
      rec(next);
      current.pop_back();
    }
  };
  rec({{lo, hi}});
}

double BruteForceBest(int n, const std::function<double(int, int, int)>& score, int* count = nullptr) {
  double best = kNone;
  std::vector<RingTriangle> current;
  int c = 0;
  Enumerate(0, n - 1, current, [&](const std::vector<RingTriangle>& tris) {
    ++c;
    double m = std::numeric_limits<double>::infinity();
    for (const RingTriangle& t : tris) m = std::min(m, score(t.i, t.j, t.k));
    best = std::max(best, m);
  });
  if (count != nullptr) *count = c;
  return best;
}

// The number of triangulations of a convex n-gon: the Catalan number C(n - 2).
int Catalan(int k) {
  long long c = 1;
  for (int i = 0; i < k; ++i) c = c * 2 * (2 * i + 1) / (i + 2);
  return static_cast<int>(c);
}

}  // namespace

TEST_CASE("the dynamic program finds the best triangulation of random scores", "[edge_removal]") {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 3; n <= 9; ++n) {
    for (int trial = 0; trial < 30; ++trial) {
      double table[kMaxRing][kMaxRing][kMaxRing];
      for (auto& x : table)
        for (auto& y : x)
          for (double& z : y) z = u(rng) < 0.1 ? kNone : u(rng);
      const auto score = [&](int i, int j, int k) { return table[i][j][k]; };
      int count = 0;
      const double brute = BruteForceBest(n, score, &count);
      CHECK(count == Catalan(n - 2));
      const RingTriangulation dp = BestRingTriangulation(n, score);
      INFO("n " << n << " trial " << trial);
      CHECK(dp.min_score == brute);
      REQUIRE(dp.num_triangles == n - 2);
      double m = std::numeric_limits<double>::infinity();
      for (int t = 0; t < dp.num_triangles; ++t) m = std::min(m, score(dp.triangles[t].i, dp.triangles[t].j, dp.triangles[t].k));
      CHECK(m == dp.min_score);  // the triangles it returns reach its figure
    }
  }
}

namespace {

// n tets around the edge (a, b) = (0, 0, +-h): ring points on a perturbed
// circle of radius 1 in z = 0. With `squeeze` (n >= 5), ring points 0 and 1 are 3
// degrees apart, so that tet 0 is a wedge sliver. Vertex 0 is a, 1 is b,
// ring i is 2 + i.
TetMesh InteriorRing(int n, double h, std::mt19937& rng, bool squeeze = false,
                     std::vector<Vector3d>* points_out = nullptr) {
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  std::vector<Vector3d> p = {{0, 0, h}, {0, 0, -h}};
  for (int i = 0; i < n; ++i) {
    double angle = 2 * M_PI * (i + jitter(rng) * 0.8) / n;
    if (squeeze && n >= 5 && i == 1) angle = std::atan2(p[2].y(), p[2].x()) + 3.0 * M_PI / 180.0;
    const double r = 1.0 + jitter(rng);
    p.push_back({r * std::cos(angle), r * std::sin(angle), 0.3 * jitter(rng)});
  }
  std::vector<Tet> tets;
  for (int i = 0; i < n; ++i) tets.push_back({0, 1, 2 + i, 2 + (i + 1) % n});
  if (points_out != nullptr) *points_out = p;
  return test::BuildOriented(p, tets);
}

// The minimum quality of the best triangulation of the ring of `ring`
// around (a, b), by brute force over all triangulations, with exact
// orientation and certain double-precision volumes.
double BruteForceRing(const TetMesh& mesh, Index a, Index b, const std::vector<Index>& ring,
                      const quality::TetQuality& quality) {
  const auto tet_score = [&](const Tet& v) {
    const Vector3d &p0 = mesh.Point(v[0]), &p1 = mesh.Point(v[1]), &p2 = mesh.Point(v[2]), &p3 = mesh.Point(v[3]);
    if (Orient3d(p0, p1, p2, p3) <= 0 || !CertainlyPositive(p0, p1, p2, p3)) return kNone;
    return quality(p0, p1, p2, p3);
  };
  const int n = static_cast<int>(ring.size());
  return BruteForceBest(n, [&](int i, int j, int k) {
    return std::min(tet_score({a, ring[i], ring[j], ring[k]}), tet_score({b, ring[i], ring[k], ring[j]}));
  });
}

void CheckInteriorRings(const quality::TetQuality& quality, int n) {
  std::mt19937 rng(100 + n);
  int applied = 0, refused = 0;
  for (const double h : {0.15, 0.4, 1.0, 2.5}) {
    for (int trial = 0; trial < 25; ++trial) {
      TetMesh mesh = InteriorRing(n, h, rng, trial % 2 == 1);
      SwapContext context(mesh);
      ReconnectRules rules;
      rules.quality = quality;
      const std::vector<Index> ring = [&] {
        std::vector<Index> r;
        for (int i = 0; i < n; ++i) r.push_back(2 + i);
        return r;
      }();
      // The ring in the order the plan uses: (a, b, r0, r1) positive.
      Index a = 0, b = 1;
      if (Orient3d(mesh.Point(0), mesh.Point(1), mesh.Point(2), mesh.Point(3)) < 0) std::swap(a, b);
      const double brute = BruteForceRing(mesh, a, b, ring, quality);
      const double old_min = test::MinQuality(mesh, quality);
      Reconnection plan;
      const ReconnectResult r = PlanEdgeRemoval(mesh, context, rules, 0, 0, 1, &plan);
      INFO("n " << n << " h " << h << " trial " << trial << " result " << ToString(r));
      if (brute > old_min + 1e-12 * std::abs(old_min)) {
        REQUIRE(r == ReconnectResult::kApplied);
        CHECK(plan.new_min == Approx(brute).epsilon(1e-12));  // the same tets, corners maybe rotated
        CHECK(plan.num_new == 2 * n - 4);
        CHECK(plan.num_old == n);
        const double volume = mesh.Volume();
        REQUIRE(ApplyReconnection(mesh, context, plan) == ReconnectResult::kApplied);
        CHECK(mesh.CheckConsistency().empty());
        CHECK(mesh.CountNonPositive() == 0);
        CHECK(mesh.NumTets() == 2 * n - 4);
        CHECK(mesh.Volume() == Approx(volume).epsilon(1e-13));
        CHECK(test::MinQuality(mesh, quality) == Approx(brute).epsilon(1e-12));
        ++applied;
      } else {
        CHECK(r != ReconnectResult::kApplied);
        ++refused;
      }
    }
  }
  // Both outcomes occur, so both branches were tested.
  CHECK(applied > 3);
  CHECK(refused > 3);
}

}  // namespace

TEST_CASE("interior edge removal, n = 3 to 7, matches brute force", "[edge_removal]") {
  for (int n = 3; n <= 7; ++n) CheckInteriorRings(quality::TetQuality(), n);
}

TEST_CASE("edge removal decides by a user-written measure", "[edge_removal]") {
  const test::VolumeOverRmsEdge measure;
  for (int n = 3; n <= 6; ++n) CheckInteriorRings(quality::TetQuality::FromMeasure(measure), n);
}

TEST_CASE("edge removal refuses rings that are too large or constrained", "[edge_removal]") {
  std::mt19937 rng(5);
  {
    TetMesh mesh = InteriorRing(kMaxRing + 1, 0.2, rng);
    SwapContext context(mesh);
    Reconnection plan;
    CHECK(PlanEdgeRemoval(mesh, context, {}, 0, 0, 1, &plan) == ReconnectResult::kNotApplicable);
  }
  {
    // Two regions around the edge: the faces between them must stay.
    std::vector<Vector3d> p;
    TetMesh ring = InteriorRing(4, 0.15, rng, false, &p);
    MeshData d = ring.ToData();
    d.regions = {1, 1, 2, 2};
    TetMesh mesh = TetMesh::Build(std::move(d));
    SwapContext context(mesh);
    Reconnection plan;
    CHECK(PlanEdgeRemoval(mesh, context, {}, 0, 0, 1, &plan) == ReconnectResult::kConstrained);
  }
}

namespace {

// An open ring: the boundary edge (a, b) = (+-L, 0, 0) on the plane z = 0,
// r0 and rm on that plane on either side of it, r1 .. r(m-1) below on a
// perturbed half circle; with `squeeze`, r1 is 3 degrees from r0, so that
// tet 0 is a wedge sliver. Removing (a, b) makes r0 rm the boundary's new
// edge. Vertex 0 is a, 1 is b, ring i is 2 + i.
std::vector<Vector3d> OpenRingPoints(int m, double half_length = 1.0, bool squeeze = false, unsigned seed = 0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::vector<Vector3d> p = {{-half_length, 0, 0}, {half_length, 0, 0}};
  for (int i = 0; i <= m; ++i) {
    double angle = M_PI * (i + (i > 0 && i < m ? jitter(rng) : 0.0)) / m;  // from -y through -z to +y
    if (squeeze && i == 1) angle = 3.0 * M_PI / 180.0;
    const double r = 0.6 * (1.0 + jitter(rng));
    p.push_back({0.1 * std::sin(3.0 * i), -r * std::cos(angle), -r * std::sin(angle)});
  }
  p[2].z() = 0.0;
  p[2 + m].z() = 0.0;
  return p;
}

std::vector<Tet> OpenRingTets(int m) {
  std::vector<Tet> tets;
  for (int i = 0; i < m; ++i) tets.push_back({0, 1, 2 + i, 3 + i});
  return tets;
}

// The sorted triangles of mesh's boundary that lie on z = 0.
std::vector<std::array<Index, 3>> FlatBoundary(const TetMesh& mesh) {
  std::vector<std::array<Index, 3>> flat;
  for (Index bf = 0; bf < mesh.NumBoundaryFaces(); ++bf) {
    const FaceRef f = mesh.Boundary(bf).face;
    Triangle v = mesh.FaceVertices(FaceTet(f), FaceCorner(f));
    bool on_plane = true;
    for (const Index x : v) on_plane = on_plane && mesh.Point(x).z() == 0.0;
    if (!on_plane) continue;
    std::sort(v.begin(), v.end());
    flat.push_back(v);
  }
  std::sort(flat.begin(), flat.end());
  return flat;
}

}  // namespace

TEST_CASE("boundary edge removal: open rings against brute force, with known new boundary faces", "[edge_removal]") {
  const quality::TetQuality quality;
  for (int m = 2; m <= 6; ++m) {
    int applied = 0;
    for (int trial = 0; trial < 40; ++trial) {
      const double half_length = 0.4 + 0.1 * (trial % 8);
      TetMesh mesh = test::BuildOriented(OpenRingPoints(m, half_length, trial % 2 == 1, trial), OpenRingTets(m));
      INFO("m " << m << " trial " << trial);
      SwapContext context(mesh);
      std::vector<Index> ring;
      for (int i = 0; i <= m; ++i) ring.push_back(2 + i);
      Index a = 0, b = 1;
      if (Orient3d(mesh.Point(0), mesh.Point(1), mesh.Point(2), mesh.Point(3)) < 0) std::swap(a, b);
      const double brute = BruteForceRing(mesh, a, b, ring, quality);
      const double before = test::MinQuality(mesh, quality);
      Reconnection plan;
      const ReconnectResult r = PlanEdgeRemoval(mesh, context, {}, 0, 0, 1, &plan);
      if (!(brute > before + 1e-12 * std::abs(before))) {
        CHECK(r != ReconnectResult::kApplied);
        continue;
      }
      REQUIRE(r == ReconnectResult::kApplied);
      ++applied;
      CHECK(plan.boundary);
      CHECK(plan.num_new == 2 * m - 2);
      CHECK(plan.new_min == Approx(brute).epsilon(1e-12));
      CHECK(plan.volume_change == 0.0);  // exactly planar: nothing to spend
      const double volume = mesh.Volume();
      REQUIRE(ApplyReconnection(mesh, context, plan) == ReconnectResult::kApplied);
      CHECK(mesh.CheckConsistency().empty());
      CHECK(mesh.CountNonPositive() == 0);
      CHECK(mesh.Volume() == Approx(volume).epsilon(1e-14));
      CHECK(test::MinQuality(mesh, quality) > before);
      // The boundary's two triangles on z = 0 are now (a, r0, rm) and (b, r0, rm).
      const std::vector<std::array<Index, 3>> expected = {{0, 2, 2 + m}, {1, 2, 2 + m}};
      CHECK(FlatBoundary(mesh) == expected);
      // No tet holds both a and b any more.
      for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
        if (!mesh.IsLive(t)) continue;
        const Tet& v = mesh.TetVertices(t);
        CHECK(!(std::count(v.begin(), v.end(), 0) && std::count(v.begin(), v.end(), 1)));
      }
    }
    INFO("m " << m);
    CHECK(applied > 3);
  }
}

TEST_CASE("boundary edge removal on a tilted plane written with 17 and 9 digits", "[edge_removal]") {
  for (const int digits : {17, 9}) {
    for (const double scale : {1.0, 1e-3}) {
      INFO(digits << " digits, scale " << scale);
      const int m = 3;
      TetMesh mesh = test::BuildOriented(
          test::Placed(OpenRingPoints(m, 0.6, true), test::TiltedRotation(), {10.0, -3.0, 7.0}, scale, digits),
          OpenRingTets(m));
      SwapContext context(mesh);
      Reconnection plan;
      REQUIRE(PlanEdgeRemoval(mesh, context, {}, 0, 0, 1, &plan) == ReconnectResult::kApplied);
      const double volume = mesh.Volume();
      REQUIRE(ApplyReconnection(mesh, context, plan) == ReconnectResult::kApplied);
      CHECK(mesh.CheckConsistency().empty());
      CHECK(mesh.CountNonPositive() == 0);
      // The volume moves only by the flat tet between the two diagonals,
      // within the budget the input's rounding allows.
      CHECK(std::abs(mesh.Volume() - volume) <= context.volume_budget() + 1e-15 * volume);
      CHECK(std::abs(context.volume_change()) <= context.volume_budget());
      if (digits == 17) CHECK(std::abs(mesh.Volume() - volume) <= 1e-12 * volume);
    }
  }
}

TEST_CASE("boundary edge removal keeps frozen, folded and mixed-tag boundaries", "[edge_removal]") {
  const int m = 3;
  {
    TetMesh mesh = test::BuildOriented(OpenRingPoints(m, 0.6, true), OpenRingTets(m));
    SwapContext context(mesh);
    Reconnection unconstrained;
    REQUIRE(PlanEdgeRemoval(mesh, context, {}, 0, 0, 1, &unconstrained) == ReconnectResult::kApplied);
    ReconnectRules rules;
    rules.freeze_boundary = true;
    Reconnection plan;
    CHECK(PlanEdgeRemoval(mesh, context, rules, 0, 0, 1, &plan) == ReconnectResult::kConstrained);
  }
  {
    // r0 lifted off the plane by a visible fold: not one facet.
    std::vector<Vector3d> p = OpenRingPoints(m, 0.6, true);
    p[2].z() = 0.05;
    TetMesh mesh = test::BuildOriented(p, OpenRingTets(m));
    SwapContext context(mesh);
    Reconnection plan;
    CHECK(PlanEdgeRemoval(mesh, context, {}, 0, 0, 1, &plan) == ReconnectResult::kConstrained);
  }
  {
    MeshData d = test::BuildOriented(OpenRingPoints(m, 0.6, true), OpenRingTets(m)).ToData();
    // Tag the two flat boundary triangles differently.
    d.triangles.clear();
    d.triangles.push_back({{0, 1, 2}, 5});
    d.triangles.push_back({{0, 1, 2 + m}, 6});
    TetMesh mesh = TetMesh::Build(std::move(d));
    SwapContext context(mesh);
    Reconnection plan;
    CHECK(PlanEdgeRemoval(mesh, context, {}, 0, 0, 1, &plan) == ReconnectResult::kConstrained);
  }
}
