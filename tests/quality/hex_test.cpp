#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "minimax/problem.h"
#include "quality/hex_corner.h"
#include "quality/hex_patch.h"
#include "quality_test_util.h"

namespace tetopt::quality {
namespace {

using Eigen::Vector3d;

const auto kOrient = [](const Vector3d& a, const Vector3d& b, const Vector3d& c,
                        const Vector3d& d) { return test::DoubleOrient(a, b, c, d); };
using Orient = decltype(kOrient);
static_assert(minimax::Problem<HexVertexPatch<Orient>>);
static_assert(minimax::HasFeasibility<HexVertexPatch<Orient>>);

/// The box [0, sx] x [0, sy] x [0, sz] shifted to origin, in VTK order.
Hex Box(const Vector3d& origin, double sx, double sy, double sz) {
  Hex hex;
  const double xs[8] = {0, 1, 1, 0, 0, 1, 1, 0}, ys[8] = {0, 0, 1, 1, 0, 0, 1, 1};
  for (int k = 0; k < 8; ++k) {
    hex[k] = origin + Vector3d(xs[k] * sx, ys[k] * sy, k < 4 ? 0.0 : sz);
  }
  return hex;
}

Hex PerturbedCube(std::mt19937& rng, double amount) {
  Hex hex = Box(Vector3d::Zero(), 1, 1, 1);
  for (Vector3d& p : hex) p += amount * test::RandomPoint(rng);
  return hex;
}

TEST_CASE("hex: the unit cube is perfect at every corner", "[quality][hex]") {
  const Hex cube = Box(Vector3d::Zero(), 1, 1, 1);
  double jac[8], scaled[8], cond[8], inverse[8];
  HexCornerJacobians(cube, jac);
  HexCornerScaledJacobians(cube, scaled);
  HexCornerConditions(cube, cond);
  HexCornerInverseConditions(cube, inverse);
  for (int k = 0; k < 8; ++k) {
    CHECK(jac[k] == Approx(1.0).epsilon(1e-15));
    CHECK(scaled[k] == Approx(1.0).epsilon(1e-15));
    CHECK(cond[k] == Approx(1.0).epsilon(1e-15));
    CHECK(inverse[k] == Approx(1.0).epsilon(1e-15));
  }
}

TEST_CASE("hex: known answers for a box and a sheared hex", "[quality][hex]") {
  const Hex box = Box(Vector3d(3, -2, 1), 2, 3, 5);
  double jac[8], scaled[8], cond[8];
  HexCornerJacobians(box, jac);
  HexCornerScaledJacobians(box, scaled);
  HexCornerConditions(box, cond);
  // A = diag(2, 3, 5) up to signs: |A|_F^2 = 38, |A^-1|_F^2 = 1/4 + 1/9 + 1/25.
  const double expected_cond = std::sqrt(38.0 * (0.25 + 1.0 / 9.0 + 0.04)) / 3.0;
  for (int k = 0; k < 8; ++k) {
    CHECK(jac[k] == Approx(30.0).epsilon(1e-14));
    CHECK(scaled[k] == Approx(1.0).epsilon(1e-14));
    CHECK(cond[k] == Approx(expected_cond).epsilon(1e-14));
  }
  // A flat box: the scaled Jacobian stays 1, the inverse condition number
  // is 3 eps / sqrt((2 + eps^2)(1 + 2 eps^2)).
  const double eps = 1e-3;
  const Hex flat = Box(Vector3d::Zero(), 1, 1, eps);
  double inverse[8];
  HexCornerScaledJacobians(flat, scaled);
  HexCornerInverseConditions(flat, inverse);
  for (int k = 0; k < 8; ++k) {
    CHECK(scaled[k] == Approx(1.0).epsilon(1e-14));
    CHECK(inverse[k] == Approx(3 * eps / std::sqrt((2 + eps * eps) * (1 + 2 * eps * eps))).epsilon(1e-14));
  }
  // Shift the top face by (1, 0, 0) over a unit cube: the vertical edges make
  // 45 degrees with the bottom, so every corner has scaled Jacobian 1/sqrt 2.
  Hex sheared = Box(Vector3d::Zero(), 1, 1, 1);
  for (int k = 4; k < 8; ++k) sheared[k].x() += 1.0;
  HexCornerScaledJacobians(sheared, scaled);
  HexCornerJacobians(sheared, jac);
  for (int k = 0; k < 8; ++k) {
    CHECK(scaled[k] == Approx(1.0 / std::sqrt(2.0)).epsilon(1e-14));
    CHECK(jac[k] == Approx(1.0).epsilon(1e-14));
  }
}

TEST_CASE("hex: an inverted corner", "[quality][hex]") {
  Hex hex = Box(Vector3d::Zero(), 1, 1, 1);
  hex[6] = Vector3d(0.2, 0.2, 0.2);  // pulled through the cube's center
  double jac[8], scaled[8], cond[8], inverse[8];
  HexCornerJacobians(hex, jac);
  HexCornerScaledJacobians(hex, scaled);
  HexCornerConditions(hex, cond);
  HexCornerInverseConditions(hex, inverse);
  CHECK(jac[6] < 0.0);
  CHECK(scaled[6] < 0.0);
  CHECK(cond[6] == std::numeric_limits<double>::max());
  CHECK(inverse[6] == 0.0);
  CHECK(jac[0] == Approx(1.0));  // corner 0 does not touch corner 6
}

template <typename F, typename FG>
double HexGradientRatio(const Hex& hex, int free_corner, const F& values,
                             const FG& with_gradients) {
  double f[8], f_only[8];
  Vector3d g[8];
  with_gradients(hex, free_corner, f, g);
  values(hex, f_only);
  for (int k = 0; k < 8; ++k) REQUIRE(f[k] == Approx(f_only[k]).epsilon(1e-14));
  // Corners away from the free one do not move.
  for (int k = 0; k < 8; ++k) {
    bool touches = k == free_corner;
    for (int n : kHexCornerNeighbors[k]) touches = touches || n == free_corner;
    if (!touches) REQUIRE(g[k].norm() == 0.0);
  }
  return test::GradientCheckRatio(
      [&](const Vector3d& x, double* out) {
        Hex moved = hex;
        moved[free_corner] = x;
        values(moved, out);
      },
      hex[free_corner], 0.1, 8, f, g);
}

TEST_CASE("hex: corner gradients match finite differences", "[quality][hex][gradient]") {
  std::mt19937 rng(41);
  double worst_j = 0, worst_s = 0, worst_c = 0, worst_i = 0;
  for (int i = 0; i < 200; ++i) {
    const Hex hex = PerturbedCube(rng, 0.2);
    const int free_corner = i % 8;
    worst_j = std::max(worst_j, HexGradientRatio(hex, free_corner, HexCornerJacobians,
                                                      HexCornerJacobiansAndGradients));
    worst_s = std::max(worst_s, HexGradientRatio(hex, free_corner, HexCornerScaledJacobians,
                                                      HexCornerScaledJacobiansAndGradients));
    worst_c = std::max(worst_c, HexGradientRatio(hex, free_corner, HexCornerConditions,
                                                      HexCornerConditionsAndGradients));
    worst_i = std::max(worst_i, HexGradientRatio(hex, free_corner, HexCornerInverseConditions,
                                                 HexCornerInverseConditionsAndGradients));
  }
  INFO("worst error / tolerance: jacobian " << worst_j << ", scaled " << worst_s << ", condition " << worst_c
                                            << ", inverse condition " << worst_i);
  CHECK(worst_j <= 1.0);
  CHECK(worst_s <= 1.0);
  CHECK(worst_c <= 1.0);
  CHECK(worst_i <= 1.0);
}

/// The eight unit cubes around the origin, each with the origin as its free
/// corner, in a 2 x 2 x 2 block.
std::vector<HexAroundVertex> CubeBlock() {
  std::vector<HexAroundVertex> hexes;
  for (int i = 0; i < 8; ++i) {
    const Vector3d origin(-(i & 1), -((i >> 1) & 1), -((i >> 2) & 1));
    HexAroundVertex h{Box(origin, 1, 1, 1), -1};
    for (int k = 0; k < 8; ++k) {
      if (h.corners[k].norm() == 0.0) h.free_corner = k;
    }
    hexes.push_back(h);
  }
  return hexes;
}

TEST_CASE("hex patch: values, gradients and feasibility", "[quality][hex][patch]") {
  const std::vector<HexAroundVertex> hexes = CubeBlock();
  for (const HexAroundVertex& h : hexes) REQUIRE(h.free_corner >= 0);
  const HexCriterion criterion =
      GENERATE(HexCriterion::kMaxMinScaledJacobian, HexCriterion::kMaxMinInverseCondition);
  INFO(ToString(criterion));
  const auto corner_values = criterion == HexCriterion::kMaxMinScaledJacobian
                                 ? HexCornerScaledJacobiansAndGradients
                                 : HexCornerInverseConditionsAndGradients;
  const HexVertexPatch patch(std::span<const HexAroundVertex>(hexes), kOrient, criterion);
  REQUIRE(patch.NumFunctions() == 32);
  CHECK(patch.MinValue(Vector3d::Zero()) == Approx(1.0).epsilon(1e-15));
  CHECK(patch.IsFeasible(Vector3d::Zero()));
  CHECK_FALSE(patch.IsFeasible(Vector3d(1.5, 0, 0)));

  std::mt19937 rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector3d x = 0.3 * test::RandomPoint(rng);
    double f[32];
    patch.Values(x, f);
    int which[32];
    for (int i = 0; i < 32; ++i) which[i] = 31 - i;
    Vector3d g[32];
    patch.Gradients(x, which, 32, g);
    for (int h = 0; h < 8; ++h) {
      Hex moved = hexes[h].corners;
      const int free_corner = hexes[h].free_corner;
      moved[free_corner] = x;
      double corner_f[8];
      Vector3d corner_g[8];
      corner_values(moved, free_corner, corner_f, corner_g);
      for (int j = 0; j < 4; ++j) {
        const int corner = j == 0 ? free_corner : kHexCornerNeighbors[free_corner][j - 1];
        REQUIRE(f[4 * h + j] == Approx(corner_f[corner]).epsilon(1e-14));
        REQUIRE((g[31 - (4 * h + j)] - corner_g[corner]).norm() <= 1e-14);
      }
    }
    CHECK(patch.MinValue(x) < 1.0);
  }
}

TEST_CASE("hex criterion: names round-trip", "[quality][hex]") {
  for (const HexCriterion c : {HexCriterion::kMaxMinScaledJacobian, HexCriterion::kMaxMinInverseCondition}) {
    HexCriterion parsed = c == HexCriterion::kMaxMinScaledJacobian ? HexCriterion::kMaxMinInverseCondition
                                                                   : HexCriterion::kMaxMinScaledJacobian;
    REQUIRE(FromString(ToString(c), &parsed));
    CHECK(parsed == c);
  }
  HexCriterion unchanged = HexCriterion::kMaxMinInverseCondition;
  CHECK_FALSE(FromString("maxmin-sine", &unchanged));
  CHECK(unchanged == HexCriterion::kMaxMinInverseCondition);
}

}  // namespace
}  // namespace tetopt::quality
