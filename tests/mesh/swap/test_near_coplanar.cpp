// Points that are coplanar only up to rounding (issue 16): the fold angle,
// boundary facets, and the swap rules for a boundary quadrilateral whose
// fourth corner lies a little off the plane of the other three.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "mesh/core/boundary_facets.h"
#include "mesh/swap/face_config.h"
#include "mesh/swap/flip.h"
#include "mesh/core/near_coplanar.h"
#include "mesh/core/predicates.h"
#include "mesh/generate/random_mesh.h"

using namespace tetopt;
using Eigen::Vector3d;

namespace {

// A rotation with no axis-aligned plane: the base below is planar only up
// to rounding once rotated.
Eigen::Matrix3d Tilt() {
  return (Eigen::AngleAxisd(0.7, Vector3d::UnitX()) * Eigen::AngleAxisd(0.3, Vector3d::UnitZ())).toRotationMatrix();
}

// The 2-2 configuration of test_swap: base quadrilateral a p b q with the
// long diagonal pq, apex r above; 0 = p, 1 = q, 2 = r, 3 = a, 4 = b. The
// whole is tilted, and b is lifted by `lift` along the base's normal.
TetMesh TiltedQuad(double lift) {
  const Eigen::Matrix3d R = Tilt();
  std::vector<Vector3d> p = {{-1, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, -0.5, 0}, {0, 0.5, 0}};
  for (Vector3d& x : p) x = R * x;
  p[4] += lift * (R * Vector3d::UnitZ());
  MeshData d;
  d.points = p;
  d.tets = {{0, 1, 2, 3}, {0, 1, 2, 4}};
  for (Tet& t : d.tets)
    if (Orient3d(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) < 0) std::swap(t[2], t[3]);
  d.triangles = {{{0, 1, 3}, 7}, {{0, 1, 4}, 7}, {{0, 3, 2}, 1}, {{1, 3, 2}, 2}, {{0, 4, 2}, 3}, {{1, 4, 2}, 4}};
  return TetMesh::Build(std::move(d));
}

// The interior face of the two tets.
std::pair<Index, int> InteriorFace(const TetMesh& m) {
  for (int f = 0; f < 4; ++f)
    if (!m.IsBoundaryFace(0, f)) return {0, f};
  return {kNoIndex, -1};
}

}  // namespace

TEST_CASE("the fold angle of a quadrilateral across its diagonal") {
  const Vector3d p(0, 0, 0), q(1, 1, 0), a(1, 0, 0), b(0, 1, 0);
  CHECK(FoldAngle(p, q, a, b) == 0.0);
  for (const double angle : {1e-9, 1e-5, 0.3, 2.0}) {
    // Rotate b about the diagonal pq by `angle`.
    const Eigen::AngleAxisd turn(angle, (q - p).normalized());
    CHECK(FoldAngle(p, q, a, turn * b) == Approx(angle).epsilon(1e-9));
    if (angle < 1.0) {
      CHECK(WithinFold(p, q, a, turn * b, angle * 1.001));
      CHECK_FALSE(WithinFold(p, q, a, turn * b, angle * 0.999));
    }
  }
  // a and b on the same side of pq: folded shut.
  CHECK(FoldAngle(p, q, a, Vector3d(2, 1, 0)) == Approx(M_PI));
  // A triangle without area.
  CHECK(FoldAngle(p, q, Vector3d(2, 2, 0), b) == M_PI);
  // MaybeFolded never rules out a fold within the tolerance.
  const Vector3d lifted = b + Vector3d(0, 0, 1e-7);
  const double det = (p - a).cross(q - a).dot(lifted - a);
  CHECK(FoldAngle(p, q, a, lifted) < 1e-6);
  CHECK(MaybeFolded(det, 1.0, 1e-6));
  CHECK_FALSE(MaybeFolded(0.5, 1.0, 1e-6));
}

TEST_CASE("boundary facets of a tilted quadrilateral and of a rotated cube") {
  const BoundaryFacets quad(TiltedQuad(1e-12), kDefaultCoplanarTolerance);
  CHECK(quad.NumFacets() == 5);  // the base and the four sides
  CHECK(quad.NumPlanar() == 5);
  // Lifted far beyond the tolerance, the base is two facets.
  CHECK(BoundaryFacets(TiltedQuad(1e-2), kDefaultCoplanarTolerance).NumFacets() == 6);
  // Exactly coplanar points need no tolerance.
  CHECK(BoundaryFacets(TiltedQuad(0.0), 0.0).NumFacets() <= 6);

  RandomMeshOptions o;
  o.num_points = 300;
  MeshData d = GenerateRandomMesh(o).ToData();
  for (Vector3d& x : d.points) x = Tilt() * x;
  const TetMesh rotated = TetMesh::Build(d);
  const BoundaryFacets facets(rotated, kDefaultCoplanarTolerance);
  CHECK(facets.NumFacets() == 6);
  CHECK(facets.NumPlanar() == 6);
  for (int k = 0; k < 6; ++k) CHECK(facets.Area(k) == Approx(1.0).epsilon(1e-12));
  // With no tolerance every rounding fold splits the faces.
  CHECK(BoundaryFacets(rotated, 0.0).NumFacets() > 6);
  CHECK(facets.NoiseVolume() < 1e-13);
}

TEST_CASE("a boundary quadrilateral planar up to rounding is swapped 2-2, never 2-3") {
  for (const double sign : {1.0, -1.0}) {
    const double lift = sign * 1e-10;
    CAPTURE(lift);
    const TetMesh before = TiltedQuad(lift);
    const auto [t, f] = InteriorFace(before);
    // Exact signs alone see a fold, not a plane.
    const FaceConfig exact = ClassifyFace(before, t, f, 0.0);
    CHECK(exact.kind == (sign > 0 ? FaceConfigKind::kConvex : FaceConfigKind::kReflexBusy));
    const FaceConfig c = ClassifyFace(before, t, f, kDefaultCoplanarTolerance);
    REQUIRE(c.kind == FaceConfigKind::kBoundaryQuad);
    CHECK(c.near_coplanar);

    TetMesh m = before;
    SwapContext context(m);
    const FlipOutcome out = TryFlip(m, context, t, f, FlipOptions{});
    REQUIRE(out.result == FlipResult::kApplied);
    CHECK(out.kind == FlipKind::k22);
    CHECK(out.near_coplanar);
    // The domain's volume changes by the flat tet between the diagonals,
    // and the context records it.
    const double change = m.Volume() - before.Volume();
    CHECK(std::abs(change) == Approx(std::abs(lift) * 1.0 * 0.5 / 3.0).epsilon(1e-4));  // base area 1, half each side
    CHECK(context.volume_change() == Approx(change).epsilon(1e-4));
    CHECK(m.CountNonPositive() == 0);
    CHECK(m.CheckConsistency().empty());
  }
}

TEST_CASE("the volume budget, and the rule against locked slivers") {
  SECTION("a budget below the swap's volume change refuses it") {
    TetMesh m = TiltedQuad(1e-10);
    const auto [t, f] = InteriorFace(m);
    CoplanarRules rules;
    rules.volume_budget = 1e-15;
    rules.budget_within_rounding = false;
    SwapContext context(m, rules);
    CHECK(TryFlip(m, context, t, f, FlipOptions{}).result == FlipResult::kVolumeBudget);
    CHECK(context.volume_change() == 0.0);
  }
  SECTION("with exact signs only, the 2-3 would lay a flat tet of four fixed vertices on the base") {
    TetMesh m = TiltedQuad(1e-10);
    const auto [t, f] = InteriorFace(m);
    CoplanarRules exact;
    exact.tolerance = 0.0;
    SwapContext context(m, exact);
    const FlipOptions in_sphere;  // the default criterion, which prefers the 2-3 here
    const FlipOutcome out = TryFlip(m, context, t, f, in_sphere);
    CHECK(out.kind == FlipKind::k23);
    CHECK(out.result == FlipResult::kLockedSliver);
    CHECK(m.NumTets() == 2);
  }
  SECTION("a real fold: the 2-3 would create a tet of four fixed vertices worse than both") {
    TetMesh m = TiltedQuad(1e-3);
    const auto [t, f] = InteriorFace(m);
    SwapContext context(m);
    REQUIRE(ClassifyFace(m, t, f, kDefaultCoplanarTolerance).kind == FaceConfigKind::kConvex);
    CHECK(TryFlip(m, context, t, f, FlipOptions{}).result == FlipResult::kLockedSliver);
  }
}
