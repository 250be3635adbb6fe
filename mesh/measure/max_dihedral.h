// The largest dihedral angle of a tet given by its four corner points: the
// quantity the minmax swap criterion compares between configurations.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mesh/core/tet_mesh.h"

namespace tetopt {

/// Cosine and sine of the largest dihedral angle of a tet.
struct AngleCosSin {
  double cos = 1.0;
  double sin = 0.0;  ///< >= 0
};

/// The cosine and sine of the largest of the six dihedral angles of tet
/// (p0, p1, p2, p3); either orientation gives the same values.
///
/// The edge with the smallest cosine is found from the face normals. Its
/// sine, and that of any edge whose cosine is within rounding of it (flat
/// slivers have two angles near 180 degrees), is taken as
/// 6 |V| |e| / (|n_k| |n_l|), which keeps full relative accuracy near 0 and
/// 180 degrees; among near-ties the smallest sine of an obtuse angle wins.
/// A face whose area is zero in floating point (collinear corners, or an
/// underflowing cross product) gives the worst value, 180 degrees (cos -1,
/// sin 0), never NaN, so such a tet is never preferred by minmax.
inline AngleCosSin MaxDihedralCosSin(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                     const Eigen::Vector3d& p2, const Eigen::Vector3d& p3) {
  // Cosines within this distance of the smallest one are resolved by their sines.
  constexpr double kCosineTieWindow = 1e-6;
  const Eigen::Vector3d* p[4] = {&p0, &p1, &p2, &p3};
  Eigen::Vector3d n[4];  // outward face normals (for a positive tet), |n| = twice the area
  double inv_norm[4];
  for (int k = 0; k < 4; ++k) {
    const int* c = kFaceCorners[k];
    n[k] = (*p[c[1]] - *p[c[0]]).cross(*p[c[2]] - *p[c[0]]);
    const double norm = n[k].norm();
    if (!(norm > 0.0)) return {-1.0, 0.0};
    inv_norm[k] = 1.0 / norm;
  }
  double cosines[6];
  double min_cosine = 2.0;
  for (int e = 0; e < 6; ++e) {
    const int* o = kEdgeCorners[5 - e];  // edge e lies between the faces opposite these corners
    cosines[e] = -n[o[0]].dot(n[o[1]]) * inv_norm[o[0]] * inv_norm[o[1]];
    min_cosine = std::min(min_cosine, cosines[e]);
  }
  // Face 3 is (p0, p2, p1), so -n[3] . (p3 - p0) is six times the signed volume.
  const double abs_vol6 = std::abs(n[3].dot(p3 - p0));
  AngleCosSin best;
  double best_key = -1.0;
  for (int e = 0; e < 6; ++e) {
    if (cosines[e] > min_cosine + kCosineTieWindow) continue;
    const int* c = kEdgeCorners[e];
    const int* o = kEdgeCorners[5 - e];
    const double sine = abs_vol6 * (*p[c[1]] - *p[c[0]]).norm() * inv_norm[o[0]] * inv_norm[o[1]];
    // Increases with the angle: 1 - cos up to 90 degrees, 2 - sin beyond.
    const double key = cosines[e] >= 0.0 ? 1.0 - cosines[e] : 2.0 - sine;
    if (key > best_key) {
      best_key = key;
      best = {cosines[e], sine};
    }
  }
  return best;
}

/// The largest dihedral angle of the tet in RADIANS, in [0, pi].
inline double MaxDihedralAngle(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                               const Eigen::Vector3d& p2, const Eigen::Vector3d& p3) {
  const AngleCosSin a = MaxDihedralCosSin(p0, p1, p2, p3);
  return std::atan2(a.sin, a.cos);
}

/// A number that increases strictly with the largest dihedral angle, for
/// comparing tets without atan2: 1 - cos for angles up to 90 degrees,
/// 2 - sin above (unitless, in [0, 2]). Its rounding near 180 degrees is
/// that of the angle itself (about 2e-16).
inline double MaxDihedralKey(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                             const Eigen::Vector3d& p2, const Eigen::Vector3d& p3) {
  const AngleCosSin a = MaxDihedralCosSin(p0, p1, p2, p3);
  return a.cos >= 0.0 ? 1.0 - a.cos : 2.0 - a.sin;
}

}  // namespace tetopt
