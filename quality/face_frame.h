// What a free-vertex tet (x, a, b, c) owes to its fixed face (a, b, c) alone.
// A vertex patch evaluates every incident tet at 20 or so trial positions of
// x; computing these once per patch instead of once per trial saves four of
// the ten square roots and one of the four divisions of a tet's dihedral
// sines.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tetopt::quality {

/// The fixed face of a free-vertex tet, in the conventions of
/// quality/tet_normals.h (face 0 is the face opposite x).
struct FaceFrame {
  /// (b - a) x (c - a): the outward normal of face 0 scaled by twice its
  /// area, as TetNormals::normal[0].
  Eigen::Vector3d normal;
  /// 1 / |normal| (1 / length^2).
  double inv_norm;
  /// |b - a|, |c - a|, |c - b|: the lengths of edges 3, 4, 5 in
  /// kTetEdgeCorners order.
  Eigen::Array3d length;
};

/// The frame of face (a, b, c). Each quantity is computed with the same
/// operations as TetNormals and the dihedral functors, so that a functor
/// that reads them gives the same values, bit for bit.
inline FaceFrame MakeFaceFrame(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c) {
  FaceFrame frame;
  const Eigen::Vector3d ab = b - a, ac = c - a, bc = c - b;
  frame.normal = ab.cross(ac);
  frame.inv_norm = 1.0 / std::sqrt(frame.normal.squaredNorm());
  frame.length = Eigen::Array3d(ab.squaredNorm(), ac.squaredNorm(), bc.squaredNorm()).sqrt();
  return frame;
}

}  // namespace tetopt::quality
