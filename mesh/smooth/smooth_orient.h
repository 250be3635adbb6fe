// The orientation test of smoothing (SmoothOrient): exact positivity plus a
// flatness margin, shared by the tet and hex smoothers (a hex corner is
// tested as the tet of the corner and its three neighbours).
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "mesh/core/predicates.h"

namespace tetopt {

/// The orientation test of smoothing, a quality::OrientPredicate. For the
/// free-vertex tet (x, a, b, c) it returns +1 only when the tet is exactly
/// positive and not too flat: 6V > tolerance * L^3, with L the tet's
/// longest edge (all six, so that a tet accepted for one of its vertices is
/// not refused for another). Flatter tets give 0: their dihedral angles are
/// not reliable in doubles (when three vertices close up, the angle
/// functors' error grows far past a degree), and an optimizer would chase
/// that noise. With tolerance 0 this is the exact predicate. The float
/// determinant decides when it exceeds its rounding bound (kCertified of
/// the absolute-value expansion), Orient3d otherwise, so +1 always means
/// exactly positive. docs/SMOOTHING.md gives the measurements.
struct SmoothOrient {
  /// A determinant above this fraction of its absolute-value expansion has a
  /// certain sign (the worst rounding error is below 1e-15 of it).
  static constexpr double kCertified = 1e-14;
  /// Relative flatness margin; 0, or at least 1e-13 (below that the
  /// rounding bound, not the margin, decides).
  double tolerance = 0.0;

  // Inlined into the patch's sweeps (a call per tet and trial point cost a
  // tenth of smoothing's time); the rare careful test stays out of line.
  [[gnu::always_inline]] int operator()(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                        const Eigen::Vector3d& b, const Eigen::Vector3d& c) const {
    // Fast path for the usual tet, far from the rounding bound and from the
    // margin: the tet's longest edge is at most twice the longest edge at x,
    // so 6V > 8 tolerance Lx^3 (with slack) settles it for every order.
    const Determinant d(x, a, b, c);
    if (d.det < -kCertified * d.perm) return -1;
    if (d.det > kCertified * d.perm) {
      if (tolerance == 0.0) return 1;
      const double lx2 = std::max({d.u.squaredNorm(), d.v.squaredNorm(), d.w.squaredNorm()});
      if (d.det * d.det > 65.0 * tolerance * tolerance * (lx2 * lx2 * lx2)) return 1;
    }
    return NearMargin(x, a, b, c);
  }

 private:
  /// det = dot(cross(a - x, b - x), c - x) in doubles and its absolute-value
  /// expansion perm, which bounds the rounding error (< 1e-15 perm).
  struct Determinant {
    Eigen::Vector3d u, v, w;
    double det, perm;
    [[gnu::always_inline]] Determinant(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c)
        : u(a - x), v(b - x), w(c - x) {
      const double xy = u.x() * v.y(), yx = u.y() * v.x();
      const double yz = u.y() * v.z(), zy = u.z() * v.y();
      const double zx = u.z() * v.x(), xz = u.x() * v.z();
      det = (yz - zy) * w.x() + (zx - xz) * w.y() + (xy - yx) * w.z();
      perm = (std::abs(yz) + std::abs(zy)) * std::abs(w.x()) +
             (std::abs(zx) + std::abs(xz)) * std::abs(w.y()) +
             (std::abs(xy) + std::abs(yx)) * std::abs(w.z());
    }
  };

  /// The careful test. Optimizers end on the margin, so the determinant is
  /// computed from a canonical even permutation of the corners: the tet gets
  /// the same rounded value, and the same answer, whichever vertex moves.
  [[gnu::noinline]] int NearMargin(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                 const Eigen::Vector3d& c) const {
    const Canonical t(x, a, b, c);
    const Determinant d(*t.p[0], *t.p[1], *t.p[2], *t.p[3]);
    if (d.det > kCertified * d.perm) {
      if (tolerance == 0.0) return 1;
      const double l2 = std::max({d.u.squaredNorm(), d.v.squaredNorm(), d.w.squaredNorm(),
                                  (d.v - d.u).squaredNorm(), (d.w - d.u).squaredNorm(),
                                  (d.w - d.v).squaredNorm()});
      return d.det * d.det > tolerance * tolerance * (l2 * l2 * l2) ? 1 : 0;
    }
    const int exact = Orient3d(x, a, b, c);
    return exact > 0 && tolerance > 0.0 ? 0 : exact;
  }

  /// The corners reordered by an even permutation: the lexicographically
  /// smallest point first, then the smallest of the other three.
  struct Canonical {
    const Eigen::Vector3d* p[4];
    Canonical(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
              const Eigen::Vector3d& c) {
      // The four even permutations that bring corner k to the front.
      static constexpr int kFront[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
      const Eigen::Vector3d* in[4] = {&x, &a, &b, &c};
      int k = 0;
      for (int i = 1; i < 4; ++i) k = Less(*in[i], *in[k]) ? i : k;
      const Eigen::Vector3d* q[4];
      for (int i = 0; i < 4; ++i) q[i] = in[kFront[k][i]];
      // A cyclic rotation of the last three is even as well.
      int j = 1;
      for (int i = 2; i < 4; ++i) j = Less(*q[i], *q[j]) ? i : j;
      p[0] = q[0];
      for (int i = 0; i < 3; ++i) p[1 + i] = q[1 + (j - 1 + i) % 3];
    }
    static bool Less(const Eigen::Vector3d& s, const Eigen::Vector3d& t) {
      if (s.x() != t.x()) return s.x() < t.x();
      if (s.y() != t.y()) return s.y() < t.y();
      return s.z() < t.z();
    }
  };
};

}  // namespace tetopt
