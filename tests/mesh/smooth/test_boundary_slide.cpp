// Boundary sliding: the unit cube's vertices are classified as corners,
// edge (segment) and face (facet) vertices, also on rotated copies written
// with 17 and 9 digits; single slides keep their vertex on its plane or
// line and raise the local minimum.
#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Geometry>

#include "mesh/core/near_coplanar.h"
#include "mesh/generate/random_mesh.h"
#include "mesh/smooth/boundary_slide.h"
#include "mesh_invariants.h"
#include "placement.h"

using namespace tetopt;
using Eigen::Vector3d;

namespace {

// How many of x's coordinates lie on the unit cube's faces.
int OnFaces(const Vector3d& x) {
  int n = 0;
  for (int i = 0; i < 3; ++i) n += x[i] == 0.0 || x[i] == 1.0;
  return n;
}

}  // namespace

TEST_CASE("sliding classifies the cube's corners, edges and faces on any placement", "[slide]") {
  RandomMeshOptions o;
  o.num_points = 400;
  const TetMesh cube = GenerateRandomMesh(o);
  const Eigen::Matrix3d tilt = test::TiltedRotation();
  struct Case {
    const char* name;
    TetMesh mesh;
    Eigen::Matrix3d rotation;
  };
  for (const Case& c : {Case{"unit cube", cube, Eigen::Matrix3d::Identity()},
                        Case{"rotated, 17 digits", test::Placed(cube, tilt, Vector3d::Zero(), 1.0, 17), tilt},
                        Case{"rotated, 9 digits", test::Placed(cube, tilt, Vector3d::Zero(), 1.0, 9), tilt}}) {
    INFO(c.name);
    const BoundaryFacets facets(c.mesh, kDefaultCoplanarTolerance);
    CHECK(facets.NumFacets() == 6);
    const SlideConstraints s = SlideConstraints::Build(c.mesh, facets, kDefaultCoplanarTolerance);
    int counts[4] = {};
    for (Index v = 0; v < c.mesh.NumVertices(); ++v) {
      const int faces = OnFaces(cube.Point(v));
      const SlideKind expected = faces == 0   ? SlideKind::kInterior
                                 : faces == 1 ? SlideKind::kFacet
                                 : faces == 2 ? SlideKind::kSegment
                                              : SlideKind::kFixed;
      CHECK(s.kind[v] == expected);
      ++counts[static_cast<int>(s.kind[v])];
      // Facet normals and segment directions along the rotated axes.
      if (expected == SlideKind::kFacet || expected == SlideKind::kSegment) {
        const Vector3d local = c.rotation.transpose() * s.direction[v];
        const double largest = local.cwiseAbs().maxCoeff();
        CHECK(largest == Approx(1.0).epsilon(1e-6));
      }
    }
    CHECK(counts[static_cast<int>(SlideKind::kFixed)] == 8);
    CHECK(counts[static_cast<int>(SlideKind::kSegment)] > 12);
    CHECK(counts[static_cast<int>(SlideKind::kFacet)] > 6);
  }
}

TEST_CASE("a slide keeps its vertex on its plane or line and raises the local minimum", "[slide]") {
  RandomMeshOptions o;
  o.num_points = 400;
  const TetMesh input = GenerateRandomMesh(o);
  TetMesh mesh = input;
  const BoundaryFacets facets(mesh, kDefaultCoplanarTolerance);
  const SlideConstraints s = SlideConstraints::Build(mesh, facets, kDefaultCoplanarTolerance);
  const SmoothTopology topology = SmoothTopology::Build(mesh);
  SmoothOptions options;
  BoundarySlider slider(options, mesh, topology, s, 1e-12 * mesh.Volume(), 0.0);
  const auto local_min = [&](Index v) {
    double m = 2.0;
    for (const Index t : topology.incidence.Of(v)) {
      const auto p = mesh.TetPoints(t);
      m = std::min(m, quality::TetCriterionQuality(quality::Criterion::kMaxMinSine, p[0], p[1], p[2], p[3]));
    }
    return m;
  };
  int applied = 0;
  for (Index v = 0; v < mesh.NumVertices(); ++v) {
    const Vector3d before = mesh.Point(v);
    const double q = local_min(v);
    const MoveResult r = slider.Move(v);
    if (!s.IsSlidable(v)) {
      CHECK(r == MoveResult::kConstrained);
      CHECK(test::BitEqual(mesh.Point(v), before));
      continue;
    }
    if (r != MoveResult::kApplied) {
      CHECK(test::BitEqual(mesh.Point(v), before));
      continue;
    }
    ++applied;
    // Raised strictly in the patch's own evaluation; here, in another corner order, up to rounding.
    CHECK(local_min(v) >= q - 1e-12);
    const Vector3d moved = mesh.Point(v) - before;
    if (s.kind[v] == SlideKind::kFacet) CHECK(std::abs(moved.dot(s.direction[v])) <= 1e-15);
    else CHECK(moved.cross(s.direction[v]).norm() <= 1e-15);
  }
  CHECK(applied > 20);
  CHECK(mesh.CountNonPositive() == 0);
  CHECK(mesh.Volume() == Approx(input.Volume()).epsilon(1e-12));
  CHECK(std::abs(slider.volume_change()) <= 1e-12 * input.Volume());
}
