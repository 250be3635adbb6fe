// Smoothing: spec parsing, patch gathering, known answers on a symmetric
// star, the invariants after every accepted move of every smoother and
// criterion on rand1 and rand2, the pass driver, and the paper's
// qualitative findings (Tables 3 and 4) on rand1.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include "mesh/core/error.h"
#include "mesh/core/predicates.h"
#include "mesh/measure/quality_report.h"
#include "mesh/generate/random_mesh.h"
#include "mesh/smooth/smooth.h"
#include "mesh/smooth/vertex_patch_gather.h"
#include "mesh/smooth/vertex_smoother.h"
#include "quality/criterion.h"

#include "mesh_invariants.h"
#include "test_budget.h"

using namespace tetopt;
using Eigen::Vector3d;
using quality::Criterion;

namespace {

TetMesh RandomMesh(RandomMeshKind kind) {
  RandomMeshOptions o;
  o.kind = kind;
  return GenerateRandomMesh(o);
}

/// A regular octahedron (vertices +-e_i) split into 8 tets around one
/// interior vertex placed at `centre`.
TetMesh OctahedronStar(const Vector3d& centre) {
  MeshData d;
  d.points = {Vector3d(1, 0, 0), Vector3d(-1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, -1, 0),
              Vector3d(0, 0, 1), Vector3d(0, 0, -1), centre};
  for (Index x : {0, 1})
    for (Index y : {2, 3})
      for (Index z : {4, 5}) {
        Tet t{6, x, y, z};
        if (Orient3d(d.points[t[0]], d.points[t[1]], d.points[t[2]], d.points[t[3]]) < 0)
          std::swap(t[2], t[3]);
        d.tets.push_back(t);
      }
  return TetMesh::Build(std::move(d));
}

SmoothSpec Spec(SmoothMethod method, Criterion criterion) {
  SmoothSpec s;
  s.method = method;
  s.criterion = method == SmoothMethod::kLaplacian ? Criterion::kMaxMinAngle : criterion;
  return s;
}

double StarVolume(const TetMesh& mesh, const VertexIncidence& incidence, Index v) {
  double volume = 0.0;
  for (const Index t : incidence.Of(v)) volume += mesh.TetVolume(t);
  return volume;
}

bool StarPositive(const TetMesh& mesh, const VertexIncidence& incidence, Index v) {
  for (const Index t : incidence.Of(v)) {
    const auto p = mesh.TetPoints(t);
    if (Orient3d(p[0], p[1], p[2], p[3]) <= 0) return false;
  }
  return true;
}

/// One pass over every vertex (boundary ones included, which must be
/// refused) of `stride`-spaced vertices (twice that under the sanitizers,
/// tests/test_budget.h), checking after every accepted move
/// that the star stays positive, its volume is unchanged, and the local
/// minimum did not get worse (strictly better unless plain Laplacian); after
/// the pass, the whole mesh. Returns the smoother's counters.
SmoothCounters CheckInvariantsOnePass(TetMesh& mesh, const SmoothOptions& options, Index stride) {
  const SmoothTopology topology = SmoothTopology::Build(mesh);
  const TetMesh before_pass = mesh;
  const std::vector<Vector3d> original = mesh.Points();
  const auto smoother = MakeVertexSmoother(options, mesh, topology);
  const bool lap = options.spec.method == SmoothMethod::kLaplacian;
  Index failures = 0;
  for (Index v = 0; v < mesh.NumVertices(); v += test::SweepStride(stride)) {
    const double before = smoother->LocalMinimum(v);
    const double star_volume = StarVolume(mesh, topology.incidence, v);
    const MoveResult r = smoother->Move(v);
    if (topology.boundary[v]) {
      if (r != MoveResult::kConstrained) ++failures;
      continue;
    }
    if (r != MoveResult::kApplied) {
      if (mesh.Point(v) != original[v]) ++failures;  // a refused move leaves the vertex alone
      continue;
    }
    const double after = smoother->LocalMinimum(v);
    const bool ok = StarPositive(mesh, topology.incidence, v) &&
                    std::abs(StarVolume(mesh, topology.incidence, v) - star_volume) <=
                        1e-12 * std::max(star_volume, 1e-300) + 1e-15 &&
                    (lap || after > before);
    if (!ok) {
      ++failures;
      INFO("vertex " << v << " before " << before << " after " << after);
      CHECK(ok);
    }
  }
  CHECK(failures == 0);
  test::CheckMeshInvariants(before_pass, mesh);
  return smoother->counters();
}

void CheckCriteria(SmoothMethod method, RandomMeshKind kind, Index stride,
                   std::initializer_list<Criterion> criteria) {
  const TetMesh initial = RandomMesh(kind);
  for (const Criterion c : criteria) {
    if (method == SmoothMethod::kLaplacian && c != Criterion::kMaxMinAngle) continue;
    SmoothOptions o;
    o.spec = Spec(method, c);
    TetMesh mesh = initial;
    INFO(ToString(o.spec) << " on " << ToString(kind));
    const SmoothCounters counters = CheckInvariantsOnePass(mesh, o, stride);
    CHECK(counters.Accepted() > 0);
  }
}

void CheckEveryCriterion(SmoothMethod method, RandomMeshKind kind, Index stride) {
  CheckCriteria(method, kind, stride,
                {Criterion::kMaxMinAngle, Criterion::kMinMaxAngle, Criterion::kMaxMinCosine,
                 Criterion::kMinMaxCosine, Criterion::kMaxMinSine, Criterion::kMaxMinAspect});
}

}  // namespace

TEST_CASE("smooth specs, orders and results round-trip through their names") {
  for (SmoothMethod m : {SmoothMethod::kLaplacian, SmoothMethod::kSmartLaplacian,
                         SmoothMethod::kOptimize, SmoothMethod::kCeres}) {
    SmoothMethod parsed = SmoothMethod::kCeres;
    REQUIRE(FromString(ToString(m), &parsed));
    CHECK(parsed == m);
    for (Criterion c : quality::kAllCriteria) {
      const SmoothSpec spec = Spec(m, c);
      SmoothSpec back;
      REQUIRE(FromString(ToString(spec), &back));
      CHECK(back.method == spec.method);
      CHECK(back.criterion == spec.criterion);
    }
  }
  SmoothSpec spec;
  REQUIRE(FromString("smartlap:minmax-angle", &spec));
  CHECK(spec.method == SmoothMethod::kSmartLaplacian);
  CHECK(spec.criterion == Criterion::kMinMaxAngle);
  CHECK(ToString(spec) == "smartlap:minmax-angle");
  REQUIRE(FromString("lap", &spec));
  CHECK(ToString(spec) == "lap");
  CHECK_FALSE(spec.RequiresImprovement());
  for (const char* bad : {"", "opt", "opt:", "lap:maxmin-angle", "laplace", "opt:maxmin",
                          "ceres:maxmin-sine:x", "OPT:maxmin-sine", ":maxmin-sine"}) {
    SmoothSpec untouched;
    untouched.method = SmoothMethod::kCeres;
    untouched.criterion = Criterion::kMaxMinAspect;
    INFO(bad);
    CHECK_FALSE(FromString(bad, &untouched));
    CHECK(untouched.method == SmoothMethod::kCeres);
    CHECK(untouched.criterion == Criterion::kMaxMinAspect);
  }
  for (SmoothOrder o : {SmoothOrder::kMeshOrder, SmoothOrder::kWorstFirst}) {
    SmoothOrder back = SmoothOrder::kMeshOrder;
    REQUIRE(FromString(ToString(o), &back));
    CHECK(back == o);
  }
  for (int k = 0; k < kNumMoveResults; ++k) {
    MoveResult back = MoveResult::kApplied;
    REQUIRE(FromString(ToString(static_cast<MoveResult>(k)), &back));
    CHECK(static_cast<int>(back) == k);
  }
  for (SmoothTermination t : {SmoothTermination::kPassesDone, SmoothTermination::kConverged,
                              SmoothTermination::kNothingToMove}) {
    SmoothTermination back = SmoothTermination::kPassesDone;
    REQUIRE(FromString(ToString(t), &back));
    CHECK(back == t);
  }
  SmoothOrder order = SmoothOrder::kWorstFirst;
  CHECK_FALSE(FromString("worst", &order));
  CHECK(order == SmoothOrder::kWorstFirst);
  for (OptStart st : {OptStart::kCurrent, OptStart::kLaplacian}) {
    OptStart back = st == OptStart::kCurrent ? OptStart::kLaplacian : OptStart::kCurrent;
    REQUIRE(FromString(ToString(st), &back));
    CHECK(back == st);
  }
  OptStart start = OptStart::kLaplacian;
  CHECK_FALSE(FromString("lap", &start));
  CHECK(start == OptStart::kLaplacian);
}

TEST_CASE("the smoothing orientation test refuses tets too flat to evaluate") {
  const Vector3d x(0, 0, 0), a(1, 0, 0), b(0, 1, 0);
  const SmoothOrient margin{1e-8};
  const SmoothOrient exact{0.0};
  for (const SmoothOrient* o : {&margin, &exact}) {
    CHECK((*o)(x, a, b, Vector3d(0.2, 0.3, 1.0)) == 1);
    CHECK((*o)(x, a, b, Vector3d(0.2, 0.3, -1.0)) == -1);
    CHECK((*o)(x, a, b, Vector3d(0.2, 0.3, 0.0)) == 0);
    CHECK((*o)(x, a, b, Vector3d(0.2, 0.3, -1e-300)) == -1);
  }
  // 6V = 1e-12 with edges of length ~1: exactly positive, below the margin.
  const Vector3d flat(0.2, 0.3, 1e-12);
  REQUIRE(Orient3d(x, a, b, flat) == 1);
  CHECK(margin(x, a, b, flat) == 0);
  CHECK(exact(x, a, b, flat) == 1);
  // Far below the rounding bound: the exact predicate decides.
  CHECK(exact(x, a, b, Vector3d(0.2, 0.3, 1e-300)) == 1);
  CHECK(margin(x, a, b, Vector3d(0.2, 0.3, 1e-300)) == 0);
  CHECK(margin(x, a, b, Vector3d(0.2, 0.3, 1e-7)) == 1);
  // Three vertices closing up: the margin is relative to the longest edge,
  // so a tiny tet is fine but a collapsing one is not, whichever vertex moves.
  const double s = 1e-6;
  CHECK(margin(x, s * a, s * b, Vector3d(0, 0, s)) == 1);
  REQUIRE(Orient3d(Vector3d(0, 0, 1), Vector3d(0, 0, 0), Vector3d(0, s, 0), Vector3d(s, 0, 0)) == 1);
  CHECK(margin(Vector3d(0, 0, 1), Vector3d(0, 0, 0), Vector3d(0, s, 0), Vector3d(s, 0, 0)) == 0);
  CHECK(margin(Vector3d(0, 0, 0), Vector3d(s, 0, 0), Vector3d(0, s, 0), Vector3d(0, 0, 1)) == 0);
}

TEST_CASE("the flatness test gives a tet the same answer whichever vertex moves") {
  // Near-margin tets: every even permutation of the corners (each corner as
  // the free vertex) must agree, or a tet accepted for one vertex would be
  // refused for the next one.
  const SmoothOrient margin{1e-8};
  const int even[12][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 0, 3, 2},
                           {1, 3, 2, 0}, {1, 2, 0, 3}, {2, 3, 0, 1}, {2, 0, 1, 3},
                           {2, 1, 3, 0}, {3, 2, 1, 0}, {3, 1, 0, 2}, {3, 0, 2, 1}};
  int accepted = 0, refused = 0;
  const Vector3d p0(0.31, 0.47, 0.52), p1(0.92, 0.41, 0.53), p2(0.35, 1.01, 0.49);
  const Vector3d n = (p1 - p0).cross(p2 - p0);
  const double l = (p1 - p2).norm();  // the longest edge
  for (int k = 0; k < 400; ++k) {
    // A flat tet whose height h (6V = |n| h) straddles the margin 1e-8 l^3.
    const double h = (0.5 + 0.0025 * k) * 1e-8 * l * l * l / n.norm();
    const Vector3d p[4] = {p0, p1, p2, p0 + 0.3 * (p1 - p0) + 0.3 * (p2 - p0) + h * n.normalized()};
    REQUIRE(Orient3d(p[0], p[1], p[2], p[3]) == 1);
    const int first = margin(p[0], p[1], p[2], p[3]);
    for (const auto& e : even) REQUIRE(margin(p[e[0]], p[e[1]], p[e[2]], p[e[3]]) == first);
    (first == 1 ? accepted : refused) += 1;
  }
  CHECK(accepted > 0);
  CHECK(refused > 0);
}

TEST_CASE("patch gathering gives positive opposite faces and distinct neighbours") {
  const TetMesh mesh = RandomMesh(RandomMeshKind::kRand1);
  const VertexIncidence incidence = BuildIncidence(mesh);
  VertexPatchGather gather;
  Index checked = 0;
  for (Index v = 0; v < mesh.NumVertices(); ++v) {
    const auto faces = gather.Faces(mesh, incidence, v);
    REQUIRE(faces.size() == incidence.Of(v).size());
    for (const auto& f : faces) REQUIRE(Orient3d(mesh.Point(v), f[0], f[1], f[2]) > 0);
    const auto neighbours = gather.Neighbours(mesh, incidence, v);
    REQUIRE(std::adjacent_find(neighbours.begin(), neighbours.end(),
                               [](Index a, Index b) { return a >= b; }) == neighbours.end());
    REQUIRE(std::find(neighbours.begin(), neighbours.end(), v) == neighbours.end());
    // Every vertex of every incident tet but v is listed.
    for (const Index t : incidence.Of(v))
      for (const Index w : mesh.TetVertices(t))
        if (w != v) REQUIRE(std::binary_search(neighbours.begin(), neighbours.end(), w));
    ++checked;
  }
  CHECK(checked == mesh.NumVertices());
}

TEST_CASE("on a symmetric star every smoother moves the vertex to the centre") {
  // The octahedron's centre is the neighbour mean and, by symmetry, the
  // optimum of every criterion.
  const Vector3d start(0.21, -0.13, 0.08);
  for (SmoothMethod m : {SmoothMethod::kLaplacian, SmoothMethod::kSmartLaplacian,
                         SmoothMethod::kOptimize, SmoothMethod::kCeres}) {
    for (Criterion c : quality::kAllCriteria) {
      if (m == SmoothMethod::kLaplacian && c != Criterion::kMaxMinAngle) continue;
      TetMesh mesh = OctahedronStar(start);
      const SmoothTopology topology = SmoothTopology::Build(mesh);
      SmoothOptions o;
      o.spec = Spec(m, c);
      const auto smoother = MakeVertexSmoother(o, mesh, topology);
      INFO(ToString(o.spec));
      for (Index v = 0; v < 6; ++v) CHECK(smoother->Move(v) == MoveResult::kConstrained);
      const double before = smoother->LocalMinimum(6);
      REQUIRE(smoother->Move(6) == MoveResult::kApplied);
      const double after = smoother->LocalMinimum(6);
      CHECK(after > before);
      const double tolerance = m == SmoothMethod::kLaplacian || m == SmoothMethod::kSmartLaplacian
                                   ? 1e-15
                                   : 2e-3;
      CHECK(mesh.Point(6).norm() <= tolerance);
      CHECK(mesh.Volume() == Approx(4.0 / 3.0).epsilon(1e-14));
      // The Laplacians land exactly on the mean: a second move finds no change.
      if (tolerance < 1e-12) CHECK(smoother->Move(6) == MoveResult::kNoImprovement);
      CHECK(smoother->counters().Calls() == (tolerance < 1e-12 ? 8 : 7));
    }
  }
}

TEST_CASE("smart Laplacian refuses a move that lowers the local minimum") {
  // At the centre of the regular star the neighbour mean is the current point.
  {
    TetMesh mesh = OctahedronStar(Vector3d::Zero());
    const SmoothTopology topology = SmoothTopology::Build(mesh);
    SmoothOptions o;
    o.spec = Spec(SmoothMethod::kSmartLaplacian, Criterion::kMaxMinSine);
    CHECK(MakeVertexSmoother(o, mesh, topology)->Move(6) == MoveResult::kNoImprovement);
  }
  // Squash the star (+x pulled in to 0.3) and put the vertex at the
  // maxmin-sine optimum: the neighbour mean lies elsewhere and is worse.
  // Plain Laplacian moves there anyway; smart Laplacian must refuse.
  TetMesh mesh = OctahedronStar(Vector3d::Zero());
  mesh.SetPoint(0, Vector3d(0.3, 0, 0));
  const SmoothTopology topology = SmoothTopology::Build(mesh);
  SmoothOptions o;
  o.spec = Spec(SmoothMethod::kOptimize, Criterion::kMaxMinSine);
  REQUIRE(MakeVertexSmoother(o, mesh, topology)->Move(6) == MoveResult::kApplied);
  const Vector3d optimum = mesh.Point(6);

  o.spec = Spec(SmoothMethod::kSmartLaplacian, Criterion::kMaxMinSine);
  const auto smart = MakeVertexSmoother(o, mesh, topology);
  const double at_optimum = smart->LocalMinimum(6);
  CHECK(smart->Move(6) == MoveResult::kNoImprovement);
  CHECK(mesh.Point(6) == optimum);

  o.spec = Spec(SmoothMethod::kLaplacian, Criterion::kMaxMinAngle);
  CHECK(MakeVertexSmoother(o, mesh, topology)->Move(6) == MoveResult::kApplied);
  CHECK(mesh.Point(6).x() == Approx((0.3 - 1.0) / 6.0));
  CHECK(smart->LocalMinimum(6) < at_optimum);
}

TEST_CASE("the guard keeps Laplacian from inverting tets on rand2") {
  TetMesh mesh = RandomMesh(RandomMeshKind::kRand2);
  SmoothOptions o;
  o.spec = Spec(SmoothMethod::kLaplacian, Criterion::kMaxMinAngle);
  o.passes = 3;
  const SmoothSummary s = SmoothMesh(mesh, o);
  CHECK(s.counters.results[static_cast<int>(MoveResult::kWouldInvert)] > 0);
  CHECK(s.counters.Accepted() > 0);
  CHECK(mesh.CountNonPositive() == 0);
  CHECK(s.after.inverted == 0);
}

TEST_CASE("invariants after every move: Laplacian on rand1 and rand2") {
  CheckEveryCriterion(SmoothMethod::kLaplacian, RandomMeshKind::kRand1, 1);
  CheckEveryCriterion(SmoothMethod::kLaplacian, RandomMeshKind::kRand2, 1);
}

TEST_CASE("invariants after every move: smart Laplacian, every criterion, rand1") {
  CheckEveryCriterion(SmoothMethod::kSmartLaplacian, RandomMeshKind::kRand1, 1);
}

TEST_CASE("invariants after every move: smart Laplacian, every criterion, rand2") {
  CheckEveryCriterion(SmoothMethod::kSmartLaplacian, RandomMeshKind::kRand2, 1);
}

TEST_CASE("invariants after every move: optimization, every criterion, rand1") {
  CheckEveryCriterion(SmoothMethod::kOptimize, RandomMeshKind::kRand1, 1);
}

// rand2 is split in two so that each test case takes a few seconds.
TEST_CASE("invariants after every move: optimization, angle and cosine criteria, rand2") {
  CheckCriteria(SmoothMethod::kOptimize, RandomMeshKind::kRand2, 1,
                {Criterion::kMaxMinAngle, Criterion::kMinMaxAngle, Criterion::kMaxMinCosine});
}

TEST_CASE("invariants after every move: optimization, other criteria, rand2") {
  CheckCriteria(SmoothMethod::kOptimize, RandomMeshKind::kRand2, 1,
                {Criterion::kMinMaxCosine, Criterion::kMaxMinSine, Criterion::kMaxMinAspect});
}

TEST_CASE("invariants after every move: optimization from the Laplacian point, rand1 and rand2") {
  for (const RandomMeshKind kind : {RandomMeshKind::kRand1, RandomMeshKind::kRand2}) {
    for (const Criterion c : {Criterion::kMaxMinSine, Criterion::kMinMaxAngle}) {
      TetMesh mesh = RandomMesh(kind);
      SmoothOptions o;
      o.spec = Spec(SmoothMethod::kOptimize, c);
      o.opt_start = OptStart::kLaplacian;
      INFO(ToString(o.spec) << " from the Laplacian point on " << ToString(kind));
      CHECK(CheckInvariantsOnePass(mesh, o, 1).Accepted() > 0);
    }
  }
}

// The Laplacian point is taken as the start exactly when smart Laplacian
// would accept it, and the solve never loses what it gave: from the same
// mesh, each vertex's opt move ends at least as high as smart Laplacian's.
TEST_CASE("optimization from the Laplacian point does at least as well as smart Laplacian") {
  TetMesh opt_mesh = RandomMesh(RandomMeshKind::kRand1);
  TetMesh lap_mesh = opt_mesh;
  SmoothOptions opt_options;
  opt_options.spec = Spec(SmoothMethod::kOptimize, Criterion::kMaxMinSine);
  opt_options.opt_start = OptStart::kLaplacian;
  SmoothOptions lap_options;
  lap_options.spec = Spec(SmoothMethod::kSmartLaplacian, Criterion::kMaxMinSine);
  const SmoothTopology topology = SmoothTopology::Build(opt_mesh);
  const auto opt = MakeVertexSmoother(opt_options, opt_mesh, topology);
  const auto lap = MakeVertexSmoother(lap_options, lap_mesh, topology);
  Index compared = 0, worse = 0;
  for (Index v = 0; v < opt_mesh.NumVertices(); ++v) {
    const Vector3d original = opt_mesh.Point(v);
    if (lap->Move(v) != MoveResult::kApplied) continue;
    REQUIRE(opt->Move(v) == MoveResult::kApplied);
    ++compared;
    if (opt->LocalMinimum(v) < lap->LocalMinimum(v)) ++worse;
    opt_mesh.SetPoint(v, original);
    lap_mesh.SetPoint(v, original);
  }
  CHECK(compared > 100);
  CHECK(worse == 0);
}

TEST_CASE("invariants after every move: Ceres, every criterion, rand1") {
  CheckEveryCriterion(SmoothMethod::kCeres, RandomMeshKind::kRand1, 1);
}

TEST_CASE("invariants after every move: Ceres, every criterion, rand2 (every 5th vertex)") {
  CheckEveryCriterion(SmoothMethod::kCeres, RandomMeshKind::kRand2, 5);
}

TEST_CASE("the pass driver reports consistent statistics") {
  TetMesh mesh = RandomMesh(RandomMeshKind::kRand1);
  const QualityReport initial = ComputeQualityReport(mesh);
  const SmoothTopology topology = SmoothTopology::Build(mesh);
  Index interior = 0;
  for (Index v = 0; v < mesh.NumVertices(); ++v) interior += topology.IsMovable(v);

  for (SmoothOrder order : {SmoothOrder::kMeshOrder, SmoothOrder::kWorstFirst}) {
    TetMesh m = mesh;
    SmoothOptions o;
    o.spec = Spec(SmoothMethod::kOptimize, Criterion::kMaxMinSine);
    o.passes = 3;
    o.order = order;
    int callbacks = 0;
    const SmoothSummary s = SmoothMesh(m, o, [&](const SmoothPassStats& p) {
      ++callbacks;
      CHECK(p.pass == callbacks);
    });
    INFO(ToString(order));
    CHECK(s.termination == SmoothTermination::kPassesDone);
    REQUIRE(s.passes.size() == 3);
    CHECK(callbacks == 3);
    CHECK(s.interior_vertices == interior);
    CHECK(s.before.min_dihedral == initial.min_dihedral);
    const QualityReport final_report = ComputeQualityReport(m);
    CHECK(s.after.min_dihedral == final_report.min_dihedral);
    CHECK(s.after.pct_below_6 == final_report.pct_below_6);
    double previous = s.criterion_minimum_before;
    std::int64_t accepted = 0;
    for (const SmoothPassStats& p : s.passes) {
      CHECK(p.calls == interior);
      CHECK(p.accepted == p.counters.Accepted());
      CHECK(p.accepted > 0);
      CHECK(p.accepted <= p.calls);
      CHECK(p.criterion_minimum >= previous);  // opt never lowers the minimum
      CHECK(p.us_per_call >= 0.0);
      previous = p.criterion_minimum;
      accepted += p.accepted;
    }
    CHECK(s.counters.Accepted() == accepted);
    CHECK(s.criterion_minimum_after == previous);
    CHECK(s.criterion_minimum_after > s.criterion_minimum_before);
    // Solver terminations are counted once per solve, and every interior call solves.
    std::int64_t solves = 0;
    for (std::int64_t n : s.counters.terminations) solves += n;
    CHECK(solves == 3 * interior);
    // The fixed tets (if any) bound the whole mesh's extreme angles.
    if (s.fixed_floor.tets > 0) {
      CHECK(s.after.min_dihedral <= s.fixed_floor.min_dihedral + 1e-9);
      CHECK(s.after.max_dihedral >= s.fixed_floor.max_dihedral - 1e-9);
    } else {
      CHECK(s.fixed_floor.min_dihedral == 180.0);
    }
    CHECK(m.CountNonPositive() == 0);
  }
}

TEST_CASE("the pass driver stops early and handles edge cases") {
  SECTION("a tolerance no pass can meet stops after the first pass") {
    TetMesh mesh = RandomMesh(RandomMeshKind::kRand1);
    SmoothOptions o;
    o.spec = Spec(SmoothMethod::kSmartLaplacian, Criterion::kMaxMinAngle);
    o.min_pass_improvement = 10.0;
    const SmoothSummary s = SmoothMesh(mesh, o);
    CHECK(s.termination == SmoothTermination::kConverged);
    CHECK(s.passes.size() == 1);
  }
  SECTION("a mesh whose vertices are all on the boundary has nothing to move") {
    TetMesh mesh = TetMesh::Build(UnitCubeData());
    const SmoothSummary s = SmoothMesh(mesh, SmoothOptions{});
    CHECK(s.termination == SmoothTermination::kNothingToMove);
    CHECK(s.passes.empty());
    CHECK(s.interior_vertices == 0);
    // Every tet is fixed, so the floor is the mesh's own range.
    CHECK(s.fixed_floor.tets == 6);
    CHECK(s.fixed_floor.min_dihedral == Approx(s.before.min_dihedral).epsilon(1e-12));
    CHECK(s.fixed_floor.max_dihedral == Approx(s.before.max_dihedral).epsilon(1e-12));
  }
  SECTION("a converged star ends the run when a pass accepts nothing") {
    TetMesh mesh = OctahedronStar(Vector3d(0.1, 0.1, 0.1));
    SmoothOptions o;
    o.spec = Spec(SmoothMethod::kLaplacian, Criterion::kMaxMinAngle);
    const SmoothSummary s = SmoothMesh(mesh, o);
    CHECK(s.termination == SmoothTermination::kConverged);
    REQUIRE(s.passes.size() == 2);
    CHECK(s.passes[0].accepted == 1);
    CHECK(s.passes[1].accepted == 0);
  }
  SECTION("zero passes leave the mesh alone, negative passes are an error") {
    TetMesh mesh = RandomMesh(RandomMeshKind::kRand1);
    const std::vector<Vector3d> points = mesh.Points();
    SmoothOptions o;
    o.passes = 0;
    const SmoothSummary s = SmoothMesh(mesh, o);
    CHECK(s.termination == SmoothTermination::kPassesDone);
    CHECK(s.passes.empty());
    CHECK(mesh.Points() == points);
    o.passes = -1;
    CHECK_THROWS_AS(SmoothMesh(mesh, o), Error);
  }
}

TEST_CASE("max-angle criteria never raise the largest angle, pass by pass") {
  // Every accepted move lowers its star's largest angle, so the mesh's
  // largest angle cannot grow (up to the angle functors' rounding).
  const TetMesh initial = RandomMesh(RandomMeshKind::kRand1);
  for (const Criterion c : {Criterion::kMinMaxAngle, Criterion::kMaxMinCosine}) {
    TetMesh mesh = initial;
    SmoothOptions o;
    o.spec = Spec(SmoothMethod::kOptimize, c);
    o.passes = 5;
    const SmoothSummary s = SmoothMesh(mesh, o);
    double previous = s.before.max_dihedral;
    for (const SmoothPassStats& p : s.passes) {
      INFO(ToString(o.spec) << " pass " << p.pass);
      CHECK(p.quality.max_dihedral <= previous + 1e-6);
      previous = p.quality.max_dihedral;
    }
    CHECK(s.after.max_dihedral < s.before.max_dihedral);
  }
}

TEST_CASE("rand1 reproduces the paper's Table 3 qualitatively") {
  const TetMesh initial_mesh = RandomMesh(RandomMeshKind::kRand1);
  const QualityReport initial = ComputeQualityReport(initial_mesh);
  auto run = [&](SmoothMethod m, Criterion c) {
    TetMesh mesh = initial_mesh;
    SmoothOptions o;
    o.spec = Spec(m, c);
    o.passes = 6;
    const SmoothSummary s = SmoothMesh(mesh, o);
    CHECK(s.after.inverted == 0);
    return s;
  };
  const SmoothSummary lap = run(SmoothMethod::kLaplacian, Criterion::kMaxMinAngle);
  const SmoothSummary sine = run(SmoothMethod::kOptimize, Criterion::kMaxMinSine);
  const SmoothSummary angle = run(SmoothMethod::kOptimize, Criterion::kMaxMinAngle);
  const SmoothSummary minmax = run(SmoothMethod::kOptimize, Criterion::kMinMaxAngle);
  const SmoothSummary cosine = run(SmoothMethod::kOptimize, Criterion::kMaxMinCosine);

  // Plain Laplacian never inverts, thanks to the guard.
  CHECK(lap.after.inverted == 0);
  // maxmin-sine and maxmin-angle: at least 5x Laplacian's smallest angle,
  // and at most half the share of angles below 6 degrees.
  for (const SmoothSummary* s : {&sine, &angle}) {
    INFO(ToString(s->spec) << ": min " << s->after.min_dihedral << " vs lap "
                           << lap.after.min_dihedral << ", <6: " << s->after.pct_below_6
                           << " vs lap " << lap.after.pct_below_6 << " initial "
                           << initial.pct_below_6);
    CHECK(s->after.min_dihedral >= 5.0 * lap.after.min_dihedral);
    CHECK(s->after.pct_below_6 <= 0.5 * lap.after.pct_below_6);
    CHECK(s->after.pct_below_6 < initial.pct_below_6);
  }
  // minmax-angle and maxmin-cosine lower the largest angle but leave many
  // small angles (more than maxmin-sine leaves).
  for (const SmoothSummary* s : {&minmax, &cosine}) {
    INFO(ToString(s->spec) << ": max " << s->after.max_dihedral << " <6: " << s->after.pct_below_6);
    CHECK(s->after.max_dihedral < initial.max_dihedral);
    CHECK(s->after.max_dihedral < lap.after.max_dihedral);
    CHECK(s->after.pct_above_174 < initial.pct_above_174);
    CHECK(s->after.pct_below_6 > 2.0 * sine.after.pct_below_6);
    CHECK(s->after.min_dihedral < sine.after.min_dihedral);
  }
}
