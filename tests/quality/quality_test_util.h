// Shared helpers for the quality/ tests: random and nearly degenerate tets,
// a floating-point orientation test, finite-difference gradients and a
// model vertex star.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "quality/vertex_patch.h"

namespace tetopt::quality::test {

using Eigen::Vector3d;
using Tet = std::array<Vector3d, 4>;  ///< (x, a, b, c)

/// Sign of dot(cross(b - a, c - a), d - a) in doubles. Good enough for the
/// well-separated configurations of these tests; the library's users pass
/// the exact predicate.
inline int DoubleOrient(const Vector3d& a, const Vector3d& b, const Vector3d& c,
                        const Vector3d& d) {
  const double det = (b - a).cross(c - a).dot(d - a);
  return (det > 0.0) - (det < 0.0);
}

inline double Vol6(const Tet& t) { return (t[1] - t[0]).cross(t[2] - t[0]).dot(t[3] - t[0]); }

/// Makes the tet positively oriented by swapping b and c when needed.
inline Tet Positive(Tet t) {
  if (Vol6(t) < 0.0) std::swap(t[2], t[3]);
  return t;
}

/// The smallest altitude of a tet: a length scale for finite differences.
inline double SmallestAltitude(const Tet& t) {
  const double area2 = std::max({(t[2] - t[1]).cross(t[3] - t[1]).norm(),
                                 (t[2] - t[0]).cross(t[3] - t[0]).norm(),
                                 (t[1] - t[0]).cross(t[3] - t[0]).norm(),
                                 (t[1] - t[0]).cross(t[2] - t[0]).norm()});
  return std::abs(Vol6(t)) / area2;
}

inline Vector3d RandomPoint(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Vector3d(u(rng), u(rng), u(rng));
}

/// A random positive tet in [-1, 1]^3 whose smallest altitude is at least
/// 1e-3 (so that it is a generic, not a degenerate, tet).
inline Tet RandomTet(std::mt19937& rng) {
  for (;;) {
    Tet t = Positive({RandomPoint(rng), RandomPoint(rng), RandomPoint(rng), RandomPoint(rng)});
    if (SmallestAltitude(t) > 1e-3) return t;
  }
}

/// Nearly degenerate positive tets of the four classic kinds, with the free
/// vertex within `eps` (relative to unit size) of the degenerate position.
/// kind: 0 sliver, 1 cap, 2 needle, 3 wedge.
inline Tet NearlyDegenerateTet(std::mt19937& rng, int kind, double eps) {
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  const Vector3d a(1.0 + jitter(rng), jitter(rng), 0.0);
  const Vector3d b(1.0 + jitter(rng), 1.0 + jitter(rng), 0.0);
  const Vector3d c(jitter(rng), 1.0 + jitter(rng), 0.0);
  Vector3d x;
  switch (kind) {
    case 0:  // sliver: four nearly coplanar points in convex position
      x = Vector3d(jitter(rng), jitter(rng), eps);
      break;
    case 1:  // cap: x just above the interior of triangle abc
      x = (a + b + c) / 3.0 + Vector3d(jitter(rng), jitter(rng), 0.0) * 0.5 +
          Vector3d(0.0, 0.0, eps);
      break;
    case 2:  // needle: x very close to a
      x = a + eps * Vector3d(jitter(rng), jitter(rng), 1.0);
      break;
    default:  // wedge: x very close to the middle of edge ab
      x = 0.5 * (a + b) + eps * Vector3d(jitter(rng), 1.0, 1.0);
      break;
  }
  return Positive({x, a, b, c});
}

/// Fourth-order central differences of n functions of x:
/// values(x, f) writes f[0..n-1]; writes g[i] ~ grad f_i at x.
template <typename F>
void FiniteDifferenceGradients(const F& values, const Vector3d& x, double h, int n,
                               Vector3d* g) {
  std::array<double, 16> fp2{}, fp1{}, fm1{}, fm2{};
  for (int axis = 0; axis < 3; ++axis) {
    Vector3d step = Vector3d::Zero();
    step[axis] = h;
    values(Vector3d(x + 2.0 * step), fp2.data());
    values(Vector3d(x + step), fp1.data());
    values(Vector3d(x - step), fm1.data());
    values(Vector3d(x - 2.0 * step), fm2.data());
    for (int i = 0; i < n; ++i) {
      g[i][axis] = (-fp2[i] + 8.0 * fp1[i] - 8.0 * fm1[i] + fm2[i]) / (12.0 * h);
    }
  }
}

/// Checks analytic gradients g of n functions with values f at x against
/// finite differences, and returns the worst over i of
///
///   min over h of |g_i - fd_i(h)| / (rel_tol * scale_i + noise_i(h)),
///
/// so a result <= 1 passes. The steps h are length_scale times 1e-1 .. 1e-4
/// (length_scale must keep x + 2h inside the region where the functions are
/// smooth, e.g. the tet's smallest altitude): no single step suits every
/// function of a degenerate tet. scale_i = max(|g_i|, floor * max_j |g_j|)
/// judges a gradient far smaller than its siblings on the tet's scale.
/// noise_i(h) = 3 eps |f_i| / h bounds the rounding error of the difference
/// quotient itself; where it dominates, finite differences cannot check the
/// gradient and other tests must.
template <typename F>
double GradientCheckRatio(const F& values, const Vector3d& x, double length_scale, int n,
                          const double* f, const Vector3d* g, double rel_tol = 1e-6,
                          double floor = 1e-3) {
  double largest = 0.0;
  for (int i = 0; i < n; ++i) largest = std::max(largest, g[i].norm());
  std::array<double, 16> best;
  best.fill(std::numeric_limits<double>::infinity());
  std::array<Vector3d, 16> fd;
  for (double relative_step = 1e-1; relative_step > 1e-5; relative_step *= 0.1) {
    const double h = relative_step * length_scale;
    FiniteDifferenceGradients(values, x, h, n, fd.data());
    for (int i = 0; i < n; ++i) {
      const double scale = std::max(g[i].norm(), floor * largest);
      const double noise = 3.0 * std::numeric_limits<double>::epsilon() * std::abs(f[i]) / h;
      const double allowed = rel_tol * scale + noise;
      best[i] = std::min(best[i], (g[i] - fd[i]).norm() / allowed);
    }
  }
  double worst = 0.0;
  for (int i = 0; i < n; ++i) worst = std::max(worst, best[i]);
  return worst;
}

/// The star of the origin in the octahedron with vertices +-e_i: eight
/// tets, each face ordered so that (origin, face) is positive.
inline std::vector<OppositeFace> OctahedronStar() {
  std::vector<OppositeFace> faces;
  for (int sx = -1; sx <= 1; sx += 2) {
    for (int sy = -1; sy <= 1; sy += 2) {
      for (int sz = -1; sz <= 1; sz += 2) {
        OppositeFace f = {Vector3d(sx, 0, 0), Vector3d(0, sy, 0), Vector3d(0, 0, sz)};
        if (DoubleOrient(Vector3d::Zero(), f[0], f[1], f[2]) < 0) std::swap(f[1], f[2]);
        faces.push_back(f);
      }
    }
  }
  return faces;
}

}  // namespace tetopt::quality::test
