// Dihedral angles of a tet computed from exact rationals, written apart from
// quality/ so that tests can check tetopt's angles against it: the squared
// cosine and squared sine of each angle are exact, only their square roots
// and the final atan2 round.
#pragma once

#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "exact_rational.h"

namespace tetopt::test {

/// The six dihedral angles of the tet (p0, p1, p2, p3), in degrees, in any
/// order, for either orientation. No face may have zero area.
inline std::array<double, 6> ExactDihedralDegrees(const std::array<Eigen::Vector3d, 4>& p) {
  using boost::multiprecision::cpp_rational;
  using Vec = std::array<cpp_rational, 3>;
  auto exact = [](const Eigen::Vector3d& v) { return Vec{Exact(v.x()), Exact(v.y()), Exact(v.z())}; };
  auto sub = [](const Vec& a, const Vec& b) { return Vec{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  auto dot = [](const Vec& a, const Vec& b) { return cpp_rational(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]); };
  auto cross = [](const Vec& a, const Vec& b) {
    return Vec{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  std::array<Vec, 4> q;
  for (int i = 0; i < 4; ++i) q[i] = exact(p[i]);
  // normal[k]: normal of the face opposite vertex k, pointing away from it.
  std::array<Vec, 4> normal;
  for (int k = 0; k < 4; ++k) {
    const int a = (k + 1) % 4, b = (k + 2) % 4, c = (k + 3) % 4;
    Vec n = cross(sub(q[b], q[a]), sub(q[c], q[a]));
    if (dot(n, sub(q[k], q[a])) > 0) n = Vec{-n[0], -n[1], -n[2]};
    normal[k] = n;
  }
  std::array<double, 6> angles{};
  int e = 0;
  for (int k = 0; k < 4; ++k) {
    for (int l = k + 1; l < 4; ++l) {
      // The angle at the edge shared by faces k and l: cos = -n_k.n_l / (|n_k| |n_l|).
      const cpp_rational d = dot(normal[k], normal[l]);
      const cpp_rational norms = dot(normal[k], normal[k]) * dot(normal[l], normal[l]);
      const cpp_rational cos2 = d * d / norms;
      const double cosine = (d > 0 ? -1.0 : 1.0) * std::sqrt(static_cast<double>(cos2));
      const double sine = std::sqrt(static_cast<double>(cpp_rational(1 - cos2)));
      angles[e++] = std::atan2(sine, cosine) * 180.0 / std::numbers::pi;
    }
  }
  return angles;
}

}  // namespace tetopt::test
