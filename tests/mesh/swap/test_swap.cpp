// Face swapping: the five-point classification, each reconnection on a
// hand-built configuration, the constraints, and the whole-mesh driver's
// invariants and end states (locally Delaunay; no improving minmax swap).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "mesh/swap/constrained_faces.h"
#include "mesh/swap/face_config.h"
#include "mesh/swap/flip.h"
#include "mesh/measure/max_dihedral.h"
#include "mesh/core/predicates.h"
#include "mesh/measure/quality_report.h"
#include "mesh/generate/random_mesh.h"
#include "mesh/swap/swap.h"
#include "quality/tet_dihedral.h"

#include "mesh_invariants.h"

using namespace tetopt;
using Eigen::Vector3d;

namespace {

// Builds a mesh from points and tets given in any orientation; boundary
// faces not among `triangles` get tag 0.
TetMesh MakeMesh(const std::vector<Vector3d>& points, std::vector<Tet> tets, std::vector<int> regions = {},
                 const std::vector<TaggedTriangle>& triangles = {}) {
  for (Tet& t : tets)
    if (Orient3d(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0) std::swap(t[2], t[3]);
  MeshData d;
  d.points = points;
  d.tets = std::move(tets);
  d.regions = std::move(regions);
  d.triangles = triangles;
  return TetMesh::Build(std::move(d));
}

// The first interior face of the mesh, from its lower tet.
std::pair<Index, int> FirstInteriorFace(const TetMesh& m) {
  for (Index t = 0; t < m.NumTetSlots(); ++t)
    for (int f = 0; f < 4; ++f)
      if (m.IsLive(t) && !m.IsBoundaryFace(t, f)) return {t, f};
  return {kNoIndex, -1};
}

bool TetHasEdge(const Tet& t, Index a, Index b) {
  return std::count(t.begin(), t.end(), a) + std::count(t.begin(), t.end(), b) == 2;
}

// The invariants every swap sequence keeps.
// Swapping moves no vertex at all, interior ones included.
void CheckInvariants(const TetMesh& before, const TetMesh& after) {
  test::CheckMeshInvariants(before, after);
  bool same_points = true;
  for (Index v = 0; v < before.NumVertices(); ++v) same_points &= before.Point(v) == after.Point(v);
  CHECK(same_points);
  test::CheckBoundaryAreas(before, after);
}

// Largest dihedral angle (radians) of a set of tets, by the quality/ functor
// (independent of MaxDihedralAngle).
double MaxAngle(const TetMesh& m, const Tet* tets, int n) {
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    double a[6];
    quality::DihedralAngles(m.Point(tets[i][0]), m.Point(tets[i][1]), m.Point(tets[i][2]),
                            m.Point(tets[i][3]), a);
    worst = std::max(worst, *std::max_element(a, a + 6));
  }
  return worst;
}

// Counts the reconfigurable, allowed interior faces that violate the
// in-sphere rule (b strictly inside t's circumsphere; for a 3-2 also on it).
// "Allowed" is the library's own rule (CheckFlip): constraints, planar
// facets, exact and double-precision positivity, locked slivers, volume
// budget, in the context the swap run ended with.
Index CountNonDelaunay(const TetMesh& m, bool freeze, Index* reconfigurable, double volume_change = 0.0) {
  const SwapContext context(m, CoplanarRules{}, 0.0, volume_change);
  Index bad = 0;
  *reconfigurable = 0;
  for (Index t = 0; t < m.NumTetSlots(); ++t)
    for (int f = 0; f < 4; ++f) {
      if (m.IsBoundaryFace(t, f) || context.constraints().IsConstrained(m, t, f)) continue;
      const FaceConfig c = ClassifyFace(m, t, f, context.rules().tolerance);
      if (!IsReconfigurable(c.kind) || CheckFlip(m, context, c, freeze) != FlipResult::kApplied) continue;
      ++*reconfigurable;
      const Tet& v = m.TetVertices(t);
      const int s = InSphere(m.Point(v[0]), m.Point(v[1]), m.Point(v[2]), m.Point(v[3]), m.Point(c.b));
      bad += c.kind == FaceConfigKind::kReflexEdge ? s >= 0 : s > 0;
    }
  return bad;
}

// Counts the reconfigurable, allowed faces whose swap would lower the local
// largest dihedral angle by more than tolerance (radians).
Index CountMinMaxImprovable(const TetMesh& m, bool freeze, double tolerance, double volume_change = 0.0) {
  const SwapContext context(m, CoplanarRules{}, 0.0, volume_change);
  Index improvable = 0;
  for (Index t = 0; t < m.NumTetSlots(); ++t)
    for (int f = 0; f < 4; ++f) {
      if (m.IsBoundaryFace(t, f) || context.constraints().IsConstrained(m, t, f)) continue;
      const FaceConfig c = ClassifyFace(m, t, f, context.rules().tolerance);
      if (!IsReconfigurable(c.kind) || CheckFlip(m, context, c, freeze) != FlipResult::kApplied) continue;
      Tet old_tets[4];
      for (int i = 0; i < c.num_old; ++i) old_tets[i] = m.TetVertices(c.old_tets[i]);
      improvable += MaxAngle(m, c.new_tets.data(), c.num_new) < MaxAngle(m, old_tets, c.num_old) - tolerance;
    }
  return improvable;
}

TetMesh Rand(RandomMeshKind kind) {
  RandomMeshOptions o;
  o.kind = kind;
  return GenerateRandomMesh(o);
}

// A triangle p q r in z = 0 with apexes a above and b below at height h.
// Flat (small h) the five points prefer three tets around ab, tall two.
std::vector<Vector3d> Bipyramid(double h) {
  return {{1, 0, 0}, {-0.5, 0.8, 0}, {-0.5, -0.8, 0}, {0.05, 0.02, h}, {-0.03, 0.01, -h}};
}

// The octahedron +-x, +-y (equator) and +-z * height, as 4 tets around the
// z axis (vertices 4 and 5).
TetMesh Octahedron(double height, double y_scale = 1.0) {
  const std::vector<Vector3d> p = {{1, 0, 0},  {0, y_scale, 0},  {-1, 0, 0},
                                   {0, -y_scale, 0}, {0, 0, -height}, {0, 0, height}};
  return MakeMesh(p, {{4, 5, 0, 1}, {4, 5, 1, 2}, {4, 5, 2, 3}, {4, 5, 3, 0}});
}

}  // namespace

TEST_CASE("criterion and result names round-trip") {
  for (const SwapCriterion c : {SwapCriterion::kInSphere, SwapCriterion::kMinMax}) {
    SwapCriterion back = c == SwapCriterion::kInSphere ? SwapCriterion::kMinMax : SwapCriterion::kInSphere;
    CHECK(FromString(ToString(c), &back));
    CHECK(back == c);
  }
  SwapCriterion c = SwapCriterion::kMinMax;
  CHECK_FALSE(FromString("delaunay", &c));
  CHECK(c == SwapCriterion::kMinMax);
  CHECK(std::string(ToString(SwapCriterion::kInSphere)) == "insphere");
  CHECK(std::string(ToString(FlipKind::k44)) == "4-4");
  SwapTermination t = SwapTermination::kConverged;
  CHECK(FromString(ToString(SwapTermination::kSwapLimit), &t));
  CHECK(t == SwapTermination::kSwapLimit);
}

TEST_CASE("MaxDihedralAngle agrees with the six angles, also for slivers") {
  const Vector3d o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  CHECK(MaxDihedralAngle(o, x, y, z) == Approx(M_PI / 2).epsilon(1e-14));
  const Vector3d r0(1, 1, 1), r1(1, -1, -1), r2(-1, 1, -1), r3(-1, -1, 1);
  CHECK(MaxDihedralAngle(r0, r1, r2, r3) == Approx(std::acos(1.0 / 3.0)).epsilon(1e-14));
  // A flat sliver: a square with one diagonal lifted by eps has two angles near 180 degrees.
  for (const double eps : {1e-3, 1e-8, 1e-13}) {
    const Vector3d a(0, 0, 0), b(1, 0, 0), c(1, 1, eps), d(0, 1, 0);
    double angles[6];
    quality::DihedralAngles(a, b, c, d, angles);
    const double expected = *std::max_element(angles, angles + 6);
    CHECK(std::abs(MaxDihedralAngle(a, b, c, d) - expected) < 1e-15 + 1e-9 * (M_PI - expected));
    // Either orientation gives the same angle.
    CHECK(std::abs(MaxDihedralAngle(a, b, d, c) - MaxDihedralAngle(a, b, c, d)) < 1e-14);
  }
  // A face area that underflows to zero gives the worst value, not NaN.
  const double tiny = 1e-170;
  CHECK(MaxDihedralAngle(o, Vector3d(tiny, 0, 0), Vector3d(0, tiny, 0), Vector3d(0, 0, tiny)) == M_PI);
  // The key orders angles like the angles themselves.
  const Vector3d a(0, 0, 0), b(1, 0, 0), d(0, 1, 0);
  double previous_key = -1.0;
  for (const double lift : {1.0, 0.5, 0.1, 1e-3, 1e-7, 1e-12}) {
    const double key = MaxDihedralKey(a, b, Vector3d(1, 1, lift), d);
    CHECK(key > previous_key);
    previous_key = key;
  }
}

TEST_CASE("classification of five points by exact orientations") {
  SECTION("convex bipyramid") {
    const TetMesh m = MakeMesh(Bipyramid(0.3), {{0, 1, 2, 3}, {0, 1, 2, 4}});
    const auto [t, f] = FirstInteriorFace(m);
    const FaceConfig c = ClassifyFace(m, t, f);
    CHECK(c.kind == FaceConfigKind::kConvex);
    CHECK(c.num_old == 2);
    CHECK(c.num_new == 3);
    for (int i = 0; i < 3; ++i) CHECK(TetHasEdge(c.new_tets[i], 3, 4));
  }
  SECTION("a is moved outside edge 0-1: reflex edge of degree 2 is not swappable") {
    std::vector<Vector3d> p = Bipyramid(0.3);
    p[3] = {0.6, 0.9, 0.3};
    const TetMesh m = MakeMesh(p, {{0, 1, 2, 3}, {0, 1, 2, 4}});
    const auto [t, f] = FirstInteriorFace(m);
    CHECK(ClassifyFace(m, t, f).kind == FaceConfigKind::kReflexBusy);
  }
  SECTION("boundary face") {
    const TetMesh m = MakeMesh(Bipyramid(0.3), {{0, 1, 2, 3}, {0, 1, 2, 4}});
    for (int f = 0; f < 4; ++f)
      if (m.IsBoundaryFace(0, f)) CHECK(ClassifyFace(m, 0, f).kind == FaceConfigKind::kBoundaryFace);
  }
}

TEST_CASE("2-3 and 3-2 swaps by the in-sphere criterion on a bipyramid") {
  FlipOptions o;
  o.criterion = SwapCriterion::kInSphere;
  SECTION("flat: two tets become three around the new edge") {
    const TetMesh before = MakeMesh(Bipyramid(0.1), {{0, 1, 2, 3}, {0, 1, 2, 4}});
    TetMesh m = before;
    SwapContext constraints(m);
    const auto [t, f] = FirstInteriorFace(m);
    const FlipOutcome out = TryFlip(m, constraints, t, f, o);
    REQUIRE(out.result == FlipResult::kApplied);
    CHECK(out.kind == FlipKind::k23);
    CHECK(m.NumTets() == 3);
    for (int i = 0; i < 3; ++i) CHECK(TetHasEdge(m.TetVertices(out.new_tets[i]), 3, 4));
    CheckInvariants(before, m);
    // The reverse is not preferred now.
    for (int f2 = 0; f2 < 4; ++f2)
      if (!m.IsBoundaryFace(out.new_tets[0], f2))
        CHECK(TryFlip(m, constraints, out.new_tets[0], f2, o).result != FlipResult::kApplied);
  }
  SECTION("tall: three tets around the edge become two") {
    const TetMesh before = MakeMesh(Bipyramid(3.0), {{3, 4, 0, 1}, {3, 4, 1, 2}, {3, 4, 2, 0}});
    TetMesh m = before;
    SwapContext constraints(m);
    const auto [t, f] = FirstInteriorFace(m);
    const FlipOutcome out = TryFlip(m, constraints, t, f, o);
    REQUIRE(out.result == FlipResult::kApplied);
    CHECK(out.kind == FlipKind::k32);
    CHECK(m.NumTets() == 2);
    for (int i = 0; i < 2; ++i) CHECK_FALSE(TetHasEdge(m.TetVertices(out.new_tets[i]), 3, 4));
    CheckInvariants(before, m);
  }
  SECTION("tall as two tets and flat as three are kept") {
    TetMesh tall = MakeMesh(Bipyramid(3.0), {{0, 1, 2, 3}, {0, 1, 2, 4}});
    TetMesh flat = MakeMesh(Bipyramid(0.1), {{3, 4, 0, 1}, {3, 4, 1, 2}, {3, 4, 2, 0}});
    for (TetMesh* m : {&tall, &flat}) {
      SwapContext constraints(*m);
      const auto [t, f] = FirstInteriorFace(*m);
      CHECK(TryFlip(*m, constraints, t, f, o).result == FlipResult::kNoImprovement);
    }
  }
}

TEST_CASE("minmax prefers the configuration with the smaller largest angle") {
  FlipOptions o;
  o.criterion = SwapCriterion::kMinMax;
  for (const double h : {0.1, 0.3, 1.0, 3.0}) {
    TetMesh two = MakeMesh(Bipyramid(h), {{0, 1, 2, 3}, {0, 1, 2, 4}});
    const TetMesh three = MakeMesh(Bipyramid(h), {{3, 4, 0, 1}, {3, 4, 1, 2}, {3, 4, 2, 0}});
    Tet t2[2], t3[3];
    for (int i = 0; i < 2; ++i) t2[i] = two.TetVertices(i);
    for (int i = 0; i < 3; ++i) t3[i] = three.TetVertices(i);
    const bool three_better = MaxAngle(three, t3, 3) < MaxAngle(two, t2, 2);
    SwapContext constraints(two);
    const auto [t, f] = FirstInteriorFace(two);
    INFO("h = " << h);
    CHECK((TryFlip(two, constraints, t, f, o).result == FlipResult::kApplied) == three_better);
  }
}

TEST_CASE("4-4 swap of an octahedron split around its long axis") {
  const TetMesh before = Octahedron(2.0, 1.2);
  SECTION("one face swap reconnects all four tets around the other long diagonal") {
    TetMesh m = before;
    SwapContext constraints(m);
    const auto [t, f] = FirstInteriorFace(m);
    const FaceConfig c = ClassifyFace(m, t, f);
    REQUIRE(c.kind == FaceConfigKind::kBackedQuad);
    CHECK(c.num_old == 4);
    const FlipOutcome out = TryFlip(m, constraints, t, f, FlipOptions{});
    REQUIRE(out.result == FlipResult::kApplied);
    CHECK(out.kind == FlipKind::k44);
    CHECK(m.NumTets() == 4);
    const Tet first = m.TetVertices(out.new_tets[0]);
    const bool x_axis = TetHasEdge(first, 0, 2), y_axis = TetHasEdge(first, 1, 3);
    CHECK(x_axis != y_axis);
    for (int i = 0; i < 4; ++i) {
      CHECK_FALSE(TetHasEdge(m.TetVertices(out.new_tets[i]), 4, 5));
      CHECK(TetHasEdge(m.TetVertices(out.new_tets[i]), x_axis ? 0 : 1, x_axis ? 2 : 3));
    }
    CheckInvariants(before, m);
    CHECK(m.NumBoundaryFaces() == 8);
  }
  SECTION("the driver makes exactly one 4-4 swap and then none") {
    TetMesh m = before;
    const SwapSummary s = SwapFaces(m, {});
    REQUIRE(s.stages.size() == 2);
    CHECK(s.stages[0].Swaps(FlipKind::k44) == 1);
    CHECK(s.stages[0].TotalSwaps() == 1);
    CHECK(s.stages[1].TotalSwaps() == 0);
    CheckInvariants(before, m);
  }
  SECTION("the regular octahedron is cospherical: a tie, no swap") {
    TetMesh m = Octahedron(1.0);
    SwapContext constraints(m);
    const auto [t, f] = FirstInteriorFace(m);
    CHECK(ClassifyFace(m, t, f).kind == FaceConfigKind::kBackedQuad);
    CHECK(TryFlip(m, constraints, t, f, FlipOptions{}).result == FlipResult::kNoImprovement);
    SwapOptions minmax;
    minmax.criteria = {SwapCriterion::kMinMax};
    CHECK(SwapFaces(m, minmax).stages[0].TotalSwaps() == 0);
  }
}

TEST_CASE("2-2 swap of two tets on a boundary quadrilateral") {
  // Base quad a p b q in z = 0 with the long diagonal pq; apex r above.
  const std::vector<Vector3d> p = {{-1, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, -0.5, 0}, {0, 0.5, 0}};
  // 0 = p, 1 = q, 2 = r, 3 = a, 4 = b; base triangles tagged 7, sides 1..4.
  const std::vector<TaggedTriangle> tris = {{{0, 1, 3}, 7}, {{0, 1, 4}, 7}, {{0, 3, 2}, 1},
                                            {{1, 3, 2}, 2}, {{0, 4, 2}, 3}, {{1, 4, 2}, 4}};
  const TetMesh before = MakeMesh(p, {{0, 1, 2, 3}, {0, 1, 2, 4}}, {}, tris);
  const auto [t, f] = FirstInteriorFace(before);
  SECTION("the diagonal is exchanged, the tags and the boundary stay") {
    TetMesh m = before;
    SwapContext constraints(m);
    REQUIRE(ClassifyFace(m, t, f).kind == FaceConfigKind::kBoundaryQuad);
    const FlipOutcome out = TryFlip(m, constraints, t, f, FlipOptions{});
    REQUIRE(out.result == FlipResult::kApplied);
    CHECK(out.kind == FlipKind::k22);
    for (int i = 0; i < 2; ++i) CHECK(TetHasEdge(m.TetVertices(out.new_tets[i]), 3, 4));
    CheckInvariants(before, m);
    CHECK(m.NumBoundaryFaces() == 6);
    int base = 0;
    for (Index b = 0; b < m.NumBoundaryFaces(); ++b) {
      const Triangle v = m.FaceVertices(FaceTet(m.Boundary(b).face), FaceCorner(m.Boundary(b).face));
      const bool on_base = std::all_of(v.begin(), v.end(), [&](Index x) { return m.Point(x).z() == 0.0; });
      if (!on_base) continue;
      ++base;
      CHECK(m.Boundary(b).tag == 7);
      CHECK(std::count(v.begin(), v.end(), 3) + std::count(v.begin(), v.end(), 4) == 2);
    }
    CHECK(base == 2);
  }
  SECTION("freeze_boundary forbids it") {
    TetMesh m = before;
    SwapContext constraints(m);
    FlipOptions o;
    o.freeze_boundary = true;
    CHECK(TryFlip(m, constraints, t, f, o).result == FlipResult::kConstrained);
    SwapOptions so;
    so.freeze_boundary = true;
    CHECK(SwapFaces(m, so).stages[0].TotalSwaps() == 0);
  }
  SECTION("different tags forbid it") {
    std::vector<TaggedTriangle> mixed = tris;
    mixed[1].tag = 8;
    TetMesh m = MakeMesh(p, {{0, 1, 2, 3}, {0, 1, 2, 4}}, {}, mixed);
    SwapContext constraints(m);
    const auto [t2, f2] = FirstInteriorFace(m);
    CHECK(TryFlip(m, constraints, t2, f2, FlipOptions{}).result == FlipResult::kConstrained);
  }
}

TEST_CASE("region boundaries and interface triangles are never removed") {
  SECTION("two regions") {
    TetMesh m = MakeMesh(Bipyramid(0.1), {{0, 1, 2, 3}, {0, 1, 2, 4}}, {1, 2});
    SwapContext constraints(m);
    const auto [t, f] = FirstInteriorFace(m);
    CHECK(TryFlip(m, constraints, t, f, FlipOptions{}).result == FlipResult::kConstrained);
  }
  SECTION("an interface triangle") {
    TetMesh m = MakeMesh(Bipyramid(0.1), {{0, 1, 2, 3}, {0, 1, 2, 4}}, {}, {{{0, 1, 2}, 5}});
    REQUIRE(m.Interfaces().size() == 1);
    SwapContext constraints(m);
    const auto [t, f] = FirstInteriorFace(m);
    CHECK(TryFlip(m, constraints, t, f, FlipOptions{}).result == FlipResult::kConstrained);
    CHECK(SwapFaces(m, {}).stages[0].TotalSwaps() == 0);
  }
  SECTION("an interface face among the three around a reflex edge") {
    // The tall bipyramid as three tets: the 3-2 would remove face 3-4-0.
    TetMesh m = MakeMesh(Bipyramid(3.0), {{3, 4, 0, 1}, {3, 4, 1, 2}, {3, 4, 2, 0}}, {}, {{{3, 4, 0}, 5}});
    const TetMesh before = m;
    CHECK(SwapFaces(m, {}).stages[0].TotalSwaps() == 0);
    CHECK(m.NumTets() == 3);
    CheckInvariants(before, m);
  }
}

TEST_CASE("in-sphere swapping of rand1 keeps the invariants and ends locally Delaunay") {
  const TetMesh before = Rand(RandomMeshKind::kRand1);
  for (const bool freeze : {false, true}) {
    TetMesh m = before;
    SwapOptions o;
    o.criteria = {SwapCriterion::kInSphere};
    o.freeze_boundary = freeze;
    const SwapSummary s = SwapFaces(m, o);
    INFO("freeze " << freeze);
    CHECK(s.termination == SwapTermination::kConverged);
    CHECK(m.NumTets() == m.NumTetSlots());  // compacted
    CHECK(s.stages[0].Swaps(FlipKind::k23) > 0);
    CHECK(s.stages[0].Swaps(FlipKind::k32) > 0);
    CHECK((s.stages[0].Swaps(FlipKind::k22) > 0) == !freeze);
    CheckInvariants(before, m);
    Index reconfigurable = 0;
    CHECK(CountNonDelaunay(m, freeze, &reconfigurable) == 0);
    CHECK(reconfigurable > m.NumTets() / 2);
    Index before_reconfigurable = 0;
    CHECK(CountNonDelaunay(before, freeze, &before_reconfigurable) > 0);
  }
}

TEST_CASE("in-sphere swapping of rand2 keeps the invariants and ends locally Delaunay") {
  const TetMesh before = Rand(RandomMeshKind::kRand2);
  TetMesh m = before;
  SwapOptions o;
  o.criteria = {SwapCriterion::kInSphere};
  SwapFaces(m, o);
  CheckInvariants(before, m);
  Index reconfigurable = 0;
  CHECK(CountNonDelaunay(m, false, &reconfigurable) == 0);
}

TEST_CASE("minmax swapping leaves no face whose swap lowers the local largest angle") {
  const TetMesh rand1 = Rand(RandomMeshKind::kRand1);
  TetMesh delaunay = rand1;
  SwapOptions insphere;
  insphere.criteria = {SwapCriterion::kInSphere};
  SwapFaces(delaunay, insphere);
  const TetMesh rand2 = Rand(RandomMeshKind::kRand2);
  int which = 0;
  for (const TetMesh* before : {&rand1, &rand2, static_cast<const TetMesh*>(&delaunay)}) {
    INFO("mesh " << which++);
    TetMesh m = *before;
    SwapOptions o;
    o.criteria = {SwapCriterion::kMinMax};
    const SwapSummary s = SwapFaces(m, o);
    CHECK(s.termination == SwapTermination::kConverged);
    CHECK(s.stages[0].TotalSwaps() > 0);
    CheckInvariants(*before, m);
    CHECK(CountMinMaxImprovable(*before, false, 1e-9) > 0);
    CHECK(CountMinMaxImprovable(m, false, 1e-9) == 0);
    CHECK(ComputeQualityReport(m).max_dihedral <= ComputeQualityReport(*before).max_dihedral + 1e-9);
  }
}

TEST_CASE("Tables 1 and 2 qualitatively: the four swap sequences on rand1 and rand2") {
  const std::vector<std::vector<SwapCriterion>> sequences = {
      {SwapCriterion::kInSphere},
      {SwapCriterion::kMinMax},
      {SwapCriterion::kInSphere, SwapCriterion::kMinMax},
      {SwapCriterion::kMinMax, SwapCriterion::kInSphere}};
  for (const RandomMeshKind kind : {RandomMeshKind::kRand1, RandomMeshKind::kRand2}) {
    INFO(ToString(kind));
    const TetMesh before = Rand(kind);
    std::vector<QualityReport> q;
    for (const auto& sequence : sequences) {
      TetMesh m = before;
      SwapOptions o;
      o.criteria = sequence;
      SwapFaces(m, o);
      CheckInvariants(before, m);
      q.push_back(ComputeQualityReport(m));
    }
    const QualityReport initial = ComputeQualityReport(before);
    // Every sequence lowers the share of bad angles.
    for (const QualityReport& r : q) {
      CHECK(r.pct_below_12 < initial.pct_below_12);
      CHECK(r.pct_above_168 < initial.pct_above_168);
    }
    // In-sphere then minmax leaves the fewest angles below 12 and above 168 degrees.
    for (int i : {0, 1, 3}) {
      CHECK(q[2].pct_below_12 < q[i].pct_below_12);
      CHECK(q[2].pct_above_168 < q[i].pct_above_168);
    }
    // Minmax never makes the largest angle worse, alone or after in-sphere.
    CHECK(q[1].max_dihedral <= initial.max_dihedral);
    CHECK(q[2].max_dihedral <= q[0].max_dihedral);
    // In-sphere alone creates slivers: worse extreme angles than the input
    // and than minmax alone, on both meshes. (Before near-coplanar points
    // were treated as coplanar they were flat, 1e-6 degrees, as the
    // paper's; docs/SWAPPING.md.)
    CHECK(q[0].min_dihedral < initial.min_dihedral);
    CHECK(q[0].max_dihedral > initial.max_dihedral);
    CHECK(q[0].min_dihedral < q[1].min_dihedral);
    CHECK(q[0].max_dihedral > q[1].max_dihedral);
  }
}
