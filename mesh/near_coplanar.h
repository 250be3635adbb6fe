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

/// A necessary condition for FoldAngle(p, q, a, b) <= tolerance, from the
/// rounded determinant det = Orient3d-determinant of (a, p, q, b) and M, the
/// largest coordinate difference among p - a, q - a and b - a (both as
/// Orient3dFan gives them). The fold's sine is |det| |pq| / (|n_a| |n_b|)
/// and |n_a| |n_b| / |pq| <= |pq| |a - p| |b - q| <= 12 sqrt(3) M^3, so a
/// fold within tolerance needs |det| <= 21 tolerance M^3 (plus the
/// determinant's rounding, below 1e-14 M^3). Nearly every face fails it
/// and skips the exact fold.
inline bool MaybeFolded(double det, double max_difference, double tolerance) {
  const double m3 = max_difference * max_difference * max_difference;
  return std::abs(det) <= (21.0 * tolerance + 1e-14) * m3;
}

}  // namespace tetopt
