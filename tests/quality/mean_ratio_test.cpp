// The inverse mean ratio barrier: known answers, invariance, the barrier
// property and its gradient against finite differences.
#include "quality/mean_ratio.h"

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "quality_test_util.h"

namespace tetopt::quality {
namespace {

using Eigen::Vector3d;

const std::array<Vector3d, 4> kRegular = {Vector3d(0, 0, 0), Vector3d(1, 0, 0),
                                          Vector3d(0.5, std::sqrt(3.0) / 2, 0),
                                          Vector3d(0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3.0))};

double TetF(const std::array<Vector3d, 4>& p, std::array<Vector3d, 4>* g = nullptr) {
  return TetInverseMeanRatio(p[0], p[1], p[2], p[3], RegularTetCornerInverse(), g);
}

TEST_CASE("mean ratio: 1 for the ideal shapes, at any placement", "[quality][mean_ratio]") {
  CHECK(TetF(kRegular) == Approx(1.0).epsilon(1e-14));
  const Vector3d o(0.3, -2.0, 7.0);
  CHECK(HexCornerInverseMeanRatio(o, o + Vector3d::UnitX(), o + Vector3d::UnitY(), o + Vector3d::UnitZ(),
                                  nullptr) == Approx(1.0).epsilon(1e-14));
  // Rotated, scaled by 1e-3 and 1e3, translated far away.
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (const double scale : {1e-3, 1.0, 1e3}) {
    std::array<Vector3d, 4> q;
    for (int i = 0; i < 4; ++i) q[i] = scale * (r * kRegular[i]) + Vector3d(1000, -2000, 500);
    CHECK(TetF(q) == Approx(1.0).epsilon(1e-9));
  }
  // A right-angled corner tet is worse than the regular one: f > 1.
  CHECK(TetF({Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1)}) > 1.1);
}

TEST_CASE("mean ratio: at least 1, and a barrier at flat and inverted corners", "[quality][mean_ratio]") {
  std::mt19937 rng(3);
  int positive = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const std::array<Vector3d, 4> p = {test::RandomPoint(rng), test::RandomPoint(rng), test::RandomPoint(rng),
                                       test::RandomPoint(rng)};
    const double volume6 = (p[1] - p[0]).cross(p[2] - p[0]).dot(p[3] - p[0]);
    std::array<Vector3d, 4> g;
    const double f = TetF(p, &g);
    if (volume6 > 0.0) {
      ++positive;
      CHECK(f >= 1.0 - 1e-12);
    } else {
      CHECK(f == std::numeric_limits<double>::infinity());
      for (const Vector3d& gi : g) CHECK(gi.isZero(0.0));
    }
  }
  CHECK(positive > 500);
  // Squashing the regular tet towards its base face sends f to infinity.
  double last = 0.0;
  for (const double h : {1e-1, 1e-2, 1e-3, 1e-4}) {
    std::array<Vector3d, 4> q = kRegular;
    q[3].z() = h;
    const double f = TetF(q);
    CHECK(f > last);
    last = f;
  }
  CHECK(last > 100.0);
  std::array<Vector3d, 4> flat = kRegular;
  flat[3].z() = 0.0;
  CHECK(TetF(flat) == std::numeric_limits<double>::infinity());
}

TEST_CASE("mean ratio: the analytic gradient equals central differences", "[quality][mean_ratio]") {
  std::mt19937 rng(9);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::array<Vector3d, 4> p = {test::RandomPoint(rng), test::RandomPoint(rng), test::RandomPoint(rng),
                                 test::RandomPoint(rng)};
    const double volume6 = (p[1] - p[0]).cross(p[2] - p[0]).dot(p[3] - p[0]);
    if (volume6 < 0.0) std::swap(p[2], p[3]);
    if (std::abs(volume6) < 0.05) continue;  // keep the differences away from the barrier
    std::array<Vector3d, 4> g;
    const double f = TetF(p, &g);
    for (int i = 0; i < 4; ++i) {
      for (int d = 0; d < 3; ++d) {
        const double h = 1e-6;
        std::array<Vector3d, 4> plus = p, minus = p;
        plus[i][d] += h;
        minus[i][d] -= h;
        const double fd = (TetF(plus) - TetF(minus)) / (2 * h);
        CAPTURE(trial, i, d, f);
        CHECK(g[i][d] == Approx(fd).epsilon(1e-5).margin(1e-6 * f));
      }
    }
    // Translation invariance: the gradients sum to zero.
    CHECK((g[0] + g[1] + g[2] + g[3]).norm() <= 1e-9 * f);
    ++checked;
  }
  CHECK(checked > 100);
}

}  // namespace
}  // namespace tetopt::quality
