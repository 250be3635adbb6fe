// The patches driven by the minimax solver: the end-to-end use of quality/.
#include <cmath>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "minimax/solver.h"
#include "quality/hex_patch.h"
#include "quality/vertex_patch.h"
#include "quality_test_util.h"

namespace tetopt::quality {
namespace {

using Eigen::Vector3d;

const auto kOrient = [](const Vector3d& a, const Vector3d& b, const Vector3d& c,
                        const Vector3d& d) { return test::DoubleOrient(a, b, c, d); };

TEST_CASE("patch solve: every criterion improves an off-center vertex",
          "[quality][patch][solve]") {
  const std::vector<OppositeFace> faces = test::OctahedronStar();
  std::mt19937 rng(51);
  for (const Criterion c : kAllCriteria) {
    const CriterionPatch<decltype(kOrient)> patch(faces, CriterionMeasure(c), kOrient);
    for (int trial = 0; trial < 10; ++trial) {
      Vector3d x = 0.3 * test::RandomPoint(rng);
      const double before = patch.MinValue(x);
      const minimax::Summary summary = minimax::Maximize(patch, x);
      INFO(ToString(c) << " termination " << minimax::ToString(summary.termination));
      REQUIRE(summary.termination != minimax::Termination::kInfeasibleStart);
      CHECK(patch.IsFeasible(x));
      CHECK(summary.final_value == Approx(patch.MinValue(x)).epsilon(1e-12));
      CHECK(summary.final_value > before);
    }
  }
}

TEST_CASE("patch solve: maxmin-angle recenters the octahedron vertex",
          "[quality][patch][solve]") {
  const std::vector<OppositeFace> faces = test::OctahedronStar();
  const CriterionPatch<decltype(kOrient)> patch(faces, CriterionMeasure(Criterion::kMaxMinAngle), kOrient);
  Vector3d x(0.2, -0.1, 0.15);
  minimax::Maximize(patch, x);
  // By symmetry the optimum is the center, where the smallest angle is
  // acos(1 / sqrt 3) (the right-corner tet).
  CHECK(x.norm() < 1e-4);
  CHECK(patch.MinValue(x) == Approx(std::acos(1.0 / std::sqrt(3.0))).epsilon(1e-6));
}

TEST_CASE("patch solve: a hex block vertex returns to the cube corner",
          "[quality][hex][solve]") {
  std::vector<HexAroundVertex> hexes;
  for (int i = 0; i < 8; ++i) {
    const Vector3d origin(-(i & 1), -((i >> 1) & 1), -((i >> 2) & 1));
    HexAroundVertex h;
    const double xs[8] = {0, 1, 1, 0, 0, 1, 1, 0}, ys[8] = {0, 0, 1, 1, 0, 0, 1, 1};
    for (int k = 0; k < 8; ++k) {
      h.corners[k] = origin + Vector3d(xs[k], ys[k], k < 4 ? 0.0 : 1.0);
      if (h.corners[k].norm() == 0.0) h.free_corner = k;
    }
    hexes.push_back(h);
  }
  const HexVertexPatch patch(std::span<const HexAroundVertex>(hexes), kOrient);
  Vector3d x(0.2, 0.1, -0.15);
  const double before = patch.MinValue(x);
  minimax::Maximize(patch, x);
  CHECK(before < 0.95);
  CHECK(patch.MinValue(x) == Approx(1.0).epsilon(1e-6));
  CHECK(x.norm() < 1e-3);
}

}  // namespace
}  // namespace tetopt::quality
