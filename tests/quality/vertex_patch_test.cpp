#include "quality/vertex_patch.h"

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "minimax/problem.h"
#include "quality_test_util.h"

namespace tetopt::quality {
namespace {

using Eigen::Vector3d;

const auto kOrient = [](const Vector3d& a, const Vector3d& b, const Vector3d& c,
                        const Vector3d& d) { return test::DoubleOrient(a, b, c, d); };
using Orient = decltype(kOrient);

static_assert(minimax::Problem<CriterionPatch<Orient>>);
static_assert(minimax::HasFeasibility<CriterionPatch<Orient>>);
static_assert(minimax::HasFusedEvaluation<CriterionPatch<Orient>>);

/// A measure with a compile-time count: the signed volume and minus the
/// squared distance from x to a.
struct TwoValueMeasure {
  static constexpr int kNumValues = 2;
  void Values(const Vector3d& x, const Vector3d& a, const Vector3d& b, const Vector3d& c,
              double* f) const {
    f[0] = (a - x).cross(b - x).dot(c - x);
    f[1] = -(a - x).squaredNorm();
  }
  void ValuesAndGradients(const Vector3d& x, const Vector3d& a, const Vector3d& b,
                          const Vector3d& c, double* f, Vector3d* g) const {
    Values(x, a, b, c, f);
    g[0] = -(b - a).cross(c - a);
    g[1] = 2.0 * (a - x);
  }
};
static_assert(TetMeasure<TwoValueMeasure>);
static_assert(minimax::Problem<VertexPatch<TwoValueMeasure, Orient>>);

TEST_CASE("patch: values and gradients agree with the per-tet functors",
          "[quality][patch]") {
  const std::vector<OppositeFace> faces = test::OctahedronStar();
  std::mt19937 rng(31);
  for (const Criterion c : kAllCriteria) {
    const CriterionPatch<Orient> patch(faces, CriterionMeasure(c), kOrient);
    const int n = NumFunctionsPerTet(c);
    REQUIRE(patch.NumTets() == 8);
    REQUIRE(patch.ValuesPerTet() == n);
    REQUIRE(patch.NumFunctions() == 8 * n);
    for (int trial = 0; trial < 20; ++trial) {
      const Vector3d x = 0.3 * test::RandomPoint(rng);
      REQUIRE(patch.IsFeasible(x));
      double f[48];
      patch.Values(x, f);
      double expected_min = f[0];
      for (int t = 0; t < 8; ++t) {
        double tet_f[6];
        Vector3d tet_g[6];
        TetCriterionValuesAndGradients(c, x, faces[t][0], faces[t][1], faces[t][2], tet_f,
                                       tet_g);
        for (int j = 0; j < n; ++j) {
          REQUIRE(f[t * n + j] == Approx(tet_f[j]).epsilon(1e-14));
          expected_min = std::min(expected_min, tet_f[j]);
        }
        // Request this tet's gradients in reverse, interleaved with another tet's.
        int which[12];
        int count = 0;
        for (int j = n - 1; j >= 0; --j) {
          which[count++] = t * n + j;
          which[count++] = ((t + 3) % 8) * n + j;
        }
        Vector3d g[12];
        patch.Gradients(x, which, count, g);
        for (int k = 0; k < count; ++k) {
          const int tet = which[k] / n, j = which[k] % n;
          double other_f[6];
          Vector3d other_g[6];
          TetCriterionValuesAndGradients(c, x, faces[tet][0], faces[tet][1], faces[tet][2],
                                         other_f, other_g);
          REQUIRE(g[k] == other_g[j]);
        }
      }
      REQUIRE(patch.MinValue(x) == expected_min);
    }
  }
}

TEST_CASE("patch: a measure with a compile-time count", "[quality][patch]") {
  const std::vector<OppositeFace> faces = test::OctahedronStar();
  const VertexPatch patch(faces, TwoValueMeasure{}, kOrient);
  REQUIRE(patch.NumFunctions() == 16);
  const Vector3d x(0.1, -0.2, 0.05);
  double f[16];
  patch.Values(x, f);
  for (int t = 0; t < 8; ++t) {
    CHECK(f[2 * t] == Approx(test::Vol6({x, faces[t][0], faces[t][1], faces[t][2]})));
    CHECK(f[2 * t + 1] == Approx(-(faces[t][0] - x).squaredNorm()));
  }
  const int which[3] = {5, 0, 15};
  Vector3d g[3];
  patch.Gradients(x, which, 3, g);
  CHECK(g[0] == Vector3d(2.0 * (faces[2][0] - x)));
  CHECK(g[2] == Vector3d(2.0 * (faces[7][0] - x)));
  CHECK(g[1] == Vector3d(-(faces[0][1] - faces[0][0]).cross(faces[0][2] - faces[0][0])));
}

TEST_CASE("patch: feasibility rejects non-positive incident tets", "[quality][patch]") {
  const std::vector<OppositeFace> faces = test::OctahedronStar();
  const CriterionPatch<Orient> patch(faces, CriterionMeasure(Criterion::kMaxMinAngle), kOrient);
  CHECK(patch.IsFeasible(Vector3d::Zero()));
  CHECK(patch.IsFeasible(Vector3d(0.3, 0.3, 0.3)));
  // On the plane of the face x + y + z = 1: one tet is flat.
  CHECK_FALSE(patch.IsFeasible(Vector3d(0.5, 0.5, 0.0)));
  // Outside the octahedron: that tet is inverted.
  CHECK_FALSE(patch.IsFeasible(Vector3d(0.6, 0.6, 0.0)));
  CHECK_FALSE(patch.IsFeasible(Vector3d(0.0, 0.0, -1.5)));
}

TEST_CASE("patch: the fused evaluation agrees with IsFeasible, Values and their minimum",
          "[quality][patch]") {
  const std::vector<OppositeFace> faces = test::OctahedronStar();
  std::mt19937 rng(7);
  for (const Criterion c : kAllCriteria) {
    const CriterionPatch<Orient> patch(faces, CriterionMeasure(c), kOrient);
    const int m = patch.NumFunctions();
    int feasible = 0, infeasible = 0;
    // Points inside and outside the octahedron |x|_1 < 1, and on a face.
    std::vector<Vector3d> points;
    for (int trial = 0; trial < 200; ++trial) points.push_back(0.8 * test::RandomPoint(rng));
    points.push_back(Vector3d(0.5, 0.5, 0.0));
    for (const Vector3d& x : points) {
      double fused[48], separate[48], phi = 0.0;
      const bool ok = patch.EvaluateIfFeasible(x, fused, &phi);
      REQUIRE(ok == patch.IsFeasible(x));
      if (!ok) {
        ++infeasible;
        continue;
      }
      ++feasible;
      patch.Values(x, separate);
      double lowest = separate[0];
      for (int i = 0; i < m; ++i) {
        REQUIRE(fused[i] == separate[i]);
        lowest = std::min(lowest, separate[i]);
      }
      CHECK(phi == lowest);
      CHECK(phi == patch.MinValue(x));
    }
    CHECK(feasible > 20);
    CHECK(infeasible > 20);
  }
}

TEST_CASE("patch: face frames change no value, bit for bit", "[quality][patch]") {
  std::mt19937 rng(11);
  // A star of random faces around the origin, moved far from it and scaled
  // down, so that the frames' own rounding matters.
  std::vector<OppositeFace> faces = test::OctahedronStar();
  const Vector3d shift(1234.5, -678.25, 91.125);
  for (OppositeFace& face : faces) {
    for (Vector3d& p : face) p = 1e-3 * (p + 0.05 * test::RandomPoint(rng)) + shift;
  }
  std::vector<FaceFrame> frames;
  for (const OppositeFace& face : faces) frames.push_back(MakeFaceFrame(face[0], face[1], face[2]));
  for (const Criterion c : kAllCriteria) {
    CAPTURE(ToString(c));
    const CriterionPatch<Orient> plain(faces, CriterionMeasure(c), kOrient);
    const CriterionPatch<Orient> framed(faces, frames, CriterionMeasure(c), kOrient);
    REQUIRE(framed.frames().size() == faces.size());
    const int m = plain.NumFunctions();
    int feasible = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const Vector3d x = shift + 1e-3 * 0.5 * test::RandomPoint(rng);
      double a[48], b[48], phi_a = 0.0, phi_b = 0.0;
      plain.Values(x, a);
      framed.Values(x, b);
      for (int i = 0; i < m; ++i) REQUIRE(a[i] == b[i]);
      CHECK(plain.MinValue(x) == framed.MinValue(x));
      const bool ok = plain.EvaluateIfFeasible(x, a, &phi_a);
      REQUIRE(framed.EvaluateIfFeasible(x, b, &phi_b) == ok);
      if (!ok) continue;
      ++feasible;
      CHECK(phi_a == phi_b);
    }
    CHECK(feasible > 20);
  }
  // The framed sines against the gradient functor's, which computes them
  // from TetNormals, on random tets of every shape: the solver's values and
  // its gradients' values must not differ by a rounding.
  for (int trial = 0; trial < 1000; ++trial) {
    const Vector3d x = test::RandomPoint(rng), a = test::RandomPoint(rng);
    const Vector3d b = test::RandomPoint(rng), c = test::RandomPoint(rng);
    double framed[6], reference[6];
    Vector3d g[6];
    DihedralSines(x, a, b, c, MakeFaceFrame(a, b, c), framed);
    DihedralSinesAndGradients(x, a, b, c, reference, g);
    for (int e = 0; e < 6; ++e) REQUIRE(framed[e] == reference[e]);
  }
}

TEST_CASE("patch: the symmetric center is a local optimum of the min angle",
          "[quality][patch]") {
  const std::vector<OppositeFace> faces = test::OctahedronStar();
  const CriterionPatch<Orient> patch(faces, CriterionMeasure(Criterion::kMaxMinAngle), kOrient);
  const double center = patch.MinValue(Vector3d::Zero());
  std::mt19937 rng(32);
  for (int i = 0; i < 100; ++i) {
    CHECK(patch.MinValue(1e-2 * test::RandomPoint(rng)) < center);
  }
}

}  // namespace
}  // namespace tetopt::quality
