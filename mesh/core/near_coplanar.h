// Points that are coplanar only up to rounding. A planar face of a real part
// is rarely aligned with the axes, and a file written with 9 or 17 digits
// leaves its vertices off the plane by a few units in the last place. The
// exact predicates then see a fold where the user sees a plane, and a swap
// that trusts them creates a tet lying flat on that plane. Face swapping
// therefore treats four points as coplanar when the fold between the two
// triangles of their quadrilateral is below a tolerance (docs/SWAPPING.md,
// "Reconfigurable faces").
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tetopt {

/// Default fold tolerance of face swapping and of boundary facets, in
/// radians. Rounding to 9 significant digits folds a boundary quadrilateral
/// of a unit part by up to about 1e-7 radians; 1e-5 keeps a factor of 100
/// over that, and stays far below the folds of a meshed curved surface
/// (h / R, about 1e-2 for 100 elements around a cylinder). The measurements
/// are in docs/SWAPPING.md.
inline constexpr double kDefaultCoplanarTolerance = 1e-5;

/// The fold, in radians in [0, pi], of the quadrilateral a-p-b-q across its
/// diagonal pq: the angle between the normals (q - p) x (a - p) and
/// (p - q) x (b - q) of its two triangles (p, q, a) and (q, p, b). It is 0
/// for a flat convex quadrilateral (a and b on either side of pq), pi when
/// a and b lie on the same side of pq in one plane, and pi when a triangle
/// has no area in doubles. Either orientation of the quadrilateral gives
/// the same fold.
inline double FoldAngle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b) {
  const Eigen::Vector3d pq = q - p;
  const Eigen::Vector3d na = pq.cross(a - p);
  const Eigen::Vector3d nb = pq.cross(q - b);
  const double sine = na.cross(nb).norm(), cosine = na.dot(nb);
  if (!(na.squaredNorm() > 0.0 && nb.squaredNorm() > 0.0)) return M_PI;
  return std::atan2(sine, cosine);
}

/// FoldAngle(p, q, a, b) <= tolerance (radians, below pi / 2), without the
/// square roots and the arc tangent: the normals' dot product is positive
/// and the squared sine of their angle is at most sin^2(tolerance).
/// WithinFold with sin(tolerance) given, for callers that test many folds.
inline bool WithinFoldSine(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b, double sin_tolerance) {
  const Eigen::Vector3d pq = q - p;
  const Eigen::Vector3d na = pq.cross(a - p);
  const Eigen::Vector3d nb = pq.cross(q - b);
  if (!(na.dot(nb) > 0.0)) return false;
  const double s2 = sin_tolerance * sin_tolerance;
  return na.cross(nb).squaredNorm() <= s2 * (na.squaredNorm() * nb.squaredNorm());
}

inline bool WithinFold(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b, double tolerance) {
  return WithinFoldSine(p, q, a, b, std::sin(tolerance));
}

/// True if a tet's volume determinant det, rounded, with absolute-value
/// expansion `permanent`, is positive beyond doubt: it exceeds 32 eps times
/// the permanent, so the exact value exceeds 24 eps times it and any
/// evaluation with up to 16 roundings (a solver's own volume formula) is
/// positive too. The absolute term covers products that underflow (each
/// loses at most 2^-1074); a determinant that overflows is not finite and
/// fails.
inline bool CertainlyPositive(double det, double permanent) {
  return std::isfinite(permanent) && det > 32.0 * 0x1p-53 * permanent + 0x1p-1060;
}

/// CertainlyPositive for TetMesh::TetVolume's determinant det[b - a, c - a, d - a].
inline bool CertainlyPositive(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                              const Eigen::Vector3d& d) {
  const Eigen::Vector3d u = b - a, v = c - a, w = d - a;
  const double det = u.cross(v).dot(w);
  const double permanent = (std::abs(u.y() * v.z()) + std::abs(u.z() * v.y())) * std::abs(w.x()) +
                           (std::abs(u.z() * v.x()) + std::abs(u.x() * v.z())) * std::abs(w.y()) +
                           (std::abs(u.x() * v.y()) + std::abs(u.y() * v.x())) * std::abs(w.z());
  return CertainlyPositive(det, permanent);
}

/// The bound B of a necessary condition |det| <= B for
/// FoldAngle(p, q, a, b) <= tolerance, with det the rounded Orient3d
/// determinant of (a, p, q, b) and M = max_difference the largest
/// coordinate difference among p - a, q - a and b - a (both as Orient3dFan
/// gives them). The fold's sine is |det| |pq| / (|n_a| |n_b|)
/// and |n_a| |n_b| / |pq| <= |pq| |a - p| |b - q| <= 12 sqrt(3) M^3, so a
/// fold within tolerance needs |det| <= 21 tolerance M^3 (plus the
/// determinant's rounding, below 1e-14 M^3). Nearly every face fails it
/// and skips the exact fold.
inline double MaybeFoldedBound(double max_difference, double tolerance) {
  const double m3 = max_difference * max_difference * max_difference;
  return (21.0 * tolerance + 1e-14) * m3;
}

/// |det| within MaybeFoldedBound: the test for one determinant.
inline bool MaybeFolded(double det, double max_difference, double tolerance) {
  return std::abs(det) <= MaybeFoldedBound(max_difference, tolerance);
}

}  // namespace tetopt
