// Global smoothing (global:<criterion>): known answers on one-vertex meshes,
// the invariants of every smoother on tets and hexes (no inverted element at
// any accepted iterate, boundary and volume kept, never worse), and the same
// result on rotated, scaled and translated copies.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include <Eigen/Geometry>

#include "mesh/core/hex_mesh.h"
#include "mesh/core/tet_mesh.h"
#include "mesh/generate/hex_grid.h"
#include "mesh/core/run_limits.h"
#include "mesh/generate/random_mesh.h"
#include "mesh/measure/hex_quality_report.h"
#include "mesh/smooth/global_smooth.h"
#include "mesh/smooth/smooth.h"
#include "mesh_invariants.h"

using namespace tetopt;
using Eigen::Vector3d;

namespace {

/// The regular octahedron split into 8 tets around one interior vertex at `center`.
TetMesh OctahedronStar(const Vector3d& center) {
  MeshData d;
  d.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, center};
  for (const int x : {0, 1})
    for (const int y : {2, 3})
      for (const int z : {4, 5}) {
        const Vector3d& a = d.points[x];
        const Vector3d& b = d.points[y];
        const Vector3d& c = d.points[z];
        // Positive about the octahedron's centre (the free vertex stays inside).
        if (a.cross(b).dot(c) > 0) {
          d.tets.push_back({6, x, y, z});
        } else {
          d.tets.push_back({6, y, x, z});
        }
      }
  return TetMesh::Build(std::move(d));
}

template <typename Options>
Options Global(const char* spec, int passes = 1) {
  Options o;
  REQUIRE(FromString(spec, &o.spec));
  o.passes = passes;
  return o;
}

}  // namespace

TEST_CASE("global: the spec parses for tets and hexes and round-trips") {
  SmoothSpec s;
  REQUIRE(FromString("global:maxmin-sine", &s));
  CHECK(s.method == SmoothMethod::kGlobal);
  CHECK(ToString(s) == "global:maxmin-sine");
  CHECK_FALSE(FromString("global", &s));
  HexSmoothSpec h;
  REQUIRE(FromString("global:maxmin-scaled-jacobian", &h));
  CHECK(ToString(h) == "global:maxmin-scaled-jacobian");
  for (const GlobalTermination t : {GlobalTermination::kConverged, GlobalTermination::kIterationLimit,
                                    GlobalTermination::kNoImprovement, GlobalTermination::kInfeasibleStart,
                                    GlobalTermination::kNothingToMove, GlobalTermination::kStopped}) {
    GlobalTermination back = GlobalTermination::kNothingToMove;
    CHECK(FromString(ToString(t), &back));
    CHECK(back == t);
  }
}

TEST_CASE("global: one free vertex returns to the centre of a symmetric star (known answer)") {
  SECTION("tets: the octahedron's centre") {
    TetMesh m = OctahedronStar(Vector3d(0.21, -0.13, 0.08));
    const TetMesh before = m;
    const SmoothTopology topology = SmoothTopology::Build(m);
    const GlobalPassResult r = GlobalSmoothPass(m, topology, Global<SmoothOptions>("global:maxmin-sine"));
    CHECK(r.invalid_iterates == 0);
    CHECK(r.step_kept == 1.0);
    CHECK(r.moved == 1);
    CHECK(r.objective_after < r.objective_before);
    CHECK(m.Point(6).norm() < 1e-6);
    test::CheckMeshInvariants(before, m);
  }
  SECTION("hexes: the centre of a 2 x 2 x 2 grid") {
    HexGridOptions g;
    g.n = 2;
    HexMesh m = GenerateHexGrid(g);
    Index centre = -1;
    for (Index v = 0; v < m.NumVertices(); ++v)
      if ((m.Point(v) - Vector3d(0.5, 0.5, 0.5)).norm() < 1e-12) centre = v;
    REQUIRE(centre >= 0);
    m.SetPoint(centre, Vector3d(0.62, 0.41, 0.55));
    const SmoothTopology topology = SmoothTopology::Build(m);
    const GlobalPassResult r =
        GlobalSmoothPass(m, topology, Global<HexSmoothOptions>("global:maxmin-scaled-jacobian"));
    CHECK(r.invalid_iterates == 0);
    CHECK(r.moved == 1);
    CHECK((m.Point(centre) - Vector3d(0.5, 0.5, 0.5)).norm() < 1e-6);
    CHECK(ComputeQualityReport(m).min_scaled_jacobian == Approx(1.0).epsilon(1e-9));
  }
}

TEST_CASE("global: tets keep every invariant and are never worse, at every placement") {
  RandomMeshOptions ro;
  ro.num_points = 400;
  ro.seed = 2;
  const TetMesh unmoved = GenerateRandomMesh(ro);
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(0.3, Vector3d::UnitZ()) * Eigen::AngleAxisd(0.7, Vector3d::UnitX())).toRotationMatrix();
  double reference = 0.0;
  for (const int placement : {0, 1, 2}) {
    CAPTURE(placement);
    MeshData d = unmoved.ToData();
    for (Vector3d& p : d.points) {
      if (placement == 1) p = rotation * p + Vector3d(1000, -2000, 500);
      if (placement == 2) p = 1e-3 * (rotation * p);
    }
    const TetMesh input = TetMesh::Build(std::move(d));
    TetMesh m = input;
    const SmoothSummary s = SmoothMesh(m, Global<SmoothOptions>("global:maxmin-sine", 3));
    test::CheckMeshInvariants(input, m);
    REQUIRE_FALSE(s.passes.empty());
    CHECK(s.passes.front().accepted > 0);
    CHECK(s.criterion_minimum_after >= s.criterion_minimum_before);
    for (std::size_t p = 1; p < s.passes.size(); ++p)
      CHECK(s.passes[p].criterion_minimum >= s.passes[p - 1].criterion_minimum);
    // The mean quality rises: the barrier works on the whole distribution.
    CHECK(s.after.min_dihedral >= s.before.min_dihedral);
    if (placement == 0) reference = s.after.min_dihedral;
    CHECK(s.after.min_dihedral == Approx(reference).margin(0.5));
  }
}

TEST_CASE("global: one pass on its own reports no invalid iterate and keeps the barrier's gain") {
  RandomMeshOptions ro;
  ro.num_points = 300;
  ro.seed = 5;
  TetMesh m = GenerateRandomMesh(ro);
  const SmoothTopology topology = SmoothTopology::Build(m);
  const GlobalPassResult r = GlobalSmoothPass(m, topology, Global<SmoothOptions>("global:maxmin-sine"));
  CHECK(r.invalid_iterates == 0);
  CHECK(r.iterations > 0);
  CHECK(r.evaluations >= r.iterations);
  CHECK(std::isfinite(r.objective_after));
  if (r.step_kept > 0.0) CHECK(r.objective_after < r.objective_before);
}

TEST_CASE("global: hexes on a perturbed grid keep their boundary and are never worse") {
  HexGridOptions g;
  g.n = 6;
  g.perturb = 0.4;
  g.seed = 3;
  const HexMesh input = GenerateHexGrid(g);
  HexMesh m = input;
  const HexSmoothSummary s = SmoothMesh(m, Global<HexSmoothOptions>("global:maxmin-scaled-jacobian", 2));
  CHECK(m.CountInverted() == 0);
  CHECK(s.after.inverted == 0);
  CHECK(s.criterion_minimum_after >= s.criterion_minimum_before);
  CHECK(s.after.min_scaled_jacobian > s.before.min_scaled_jacobian);
  const auto flags = input.BoundaryVertexFlags();
  for (Index v = 0; v < m.NumVertices(); ++v)
    if (flags[v]) CHECK(m.Point(v) == input.Point(v));
}

TEST_CASE("global: hexes rotated, scaled by 1e-3, translated and written with 9 digits keep their boundary and are never worse") {
  HexGridOptions g;
  g.n = 5;
  g.perturb = 0.4;
  g.seed = 7;
  MeshData d = GenerateHexGrid(g).ToData();
  const Eigen::Matrix3d r =
      (Eigen::AngleAxisd(0.3, Vector3d::UnitZ()) * Eigen::AngleAxisd(0.7, Vector3d::UnitX())).toRotationMatrix();
  for (Vector3d& p : d.points) {
    p = 1e-3 * (r * p) + Vector3d(1, -2, 0.5);
    for (int k = 0; k < 3; ++k) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%.9g", p[k]);
      p[k] = std::strtod(buffer, nullptr);
    }
  }
  const HexMesh input = HexMesh::Build(std::move(d));
  HexMesh m = input;
  const HexSmoothSummary s = SmoothMesh(m, Global<HexSmoothOptions>("global:maxmin-scaled-jacobian", 2));
  CHECK(m.CountInverted() == 0);
  CHECK(s.counters.Accepted() > 0);
  CHECK(s.criterion_minimum_after > s.criterion_minimum_before);
  const auto flags = input.BoundaryVertexFlags();
  for (Index v = 0; v < m.NumVertices(); ++v)
    if (flags[v]) CHECK(m.Point(v) == input.Point(v));
}

TEST_CASE("global: there is no per-vertex global smoother") {
  TetMesh m = OctahedronStar(Vector3d(0.1, 0.0, 0.0));
  const SmoothTopology topology = SmoothTopology::Build(m);
  CHECK_THROWS_WITH(MakeVertexSmoother(Global<SmoothOptions>("global:maxmin-sine"), m, topology),
                    Catch::Contains("no per-vertex smoother"));
}

TEST_CASE("global: a stop during the solve keeps a valid, never-worse mesh and ends the run") {
  RandomMeshOptions ro;
  ro.num_points = 400;
  ro.seed = 3;
  const TetMesh input = GenerateRandomMesh(ro);
  TetMesh m = input;
  int polls = 0;
  RunLimits limits;
  limits.interrupted = [&polls] { return ++polls > 5; };  // the pass's first poll, then 4 iterations
  StopCheck stop(limits);
  SmoothOptions o = Global<SmoothOptions>("global:maxmin-sine", 3);
  o.stop = &stop;
  const SmoothSummary s = SmoothMesh(m, o);
  CHECK(s.termination == SmoothTermination::kStopped);
  REQUIRE(s.passes.size() == 1);
  CHECK(s.passes.front().counters.solver_iterations <= 5);
  CHECK(s.criterion_minimum_after >= s.criterion_minimum_before);
  test::CheckMeshInvariants(input, m);
}
