// The area-weighted outward face normals of a tet with one free vertex, and
// how they move with it. Every tet functor in quality/ starts from these.
//
// Conventions (the same as mesh/core/tet_mesh.h): the tet is (p0, p1, p2, p3) =
// (x, a, b, c) with x the free vertex. It is positively oriented when
// dot(cross(a - x, b - x), c - x) > 0. Face k is the face opposite corner k;
// its corners are kFaceCorners[k] = {{1,2,3},{0,3,2},{0,1,3},{0,2,1}}, so the
// right-hand normal of every face points out of a positive tet.
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tetopt::quality {

/// The six edges of a tet (p0, p1, p2, p3) = (x, a, b, c), in the order in
/// which every per-edge functor reports its values:
///   0: x-a   1: x-b   2: x-c   3: a-b   4: a-c   5: b-c.
/// Edges 0..2 are incident to the free vertex x.
inline constexpr std::array<std::array<int, 2>, 6> kTetEdgeCorners = {
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

/// The two faces (each numbered by its opposite corner) that meet at edge e.
/// They are the faces opposite the two corners that are not on the edge.
inline constexpr std::array<std::array<int, 2>, 6> kTetEdgeFaces = {
    {{2, 3}, {1, 3}, {1, 2}, {0, 3}, {0, 2}, {0, 1}}};

/// Per-tet quantities shared by the dihedral and aspect functors.
///
/// normal[k] is the outward normal of face k scaled by twice the face's area
/// (the cross product of two face edges). Face 0 does not depend on x. For
/// k = 1..3 the normal moves with x as dN_k = dx x axis[k], so for any scalar
/// f(N_k) the chain rule gives grad_x f = axis[k] x (df / dN_k).
///
/// Precondition for the functors that use this: every face has positive
/// area (a zero-area face makes its normal undefined and yields NaN).
struct TetNormals {
  TetNormals(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
             const Eigen::Vector3d& c) {
    edge[0] = a - x;
    edge[1] = b - x;
    edge[2] = c - x;
    edge[3] = b - a;
    edge[4] = c - a;
    edge[5] = c - b;
    axis[0].setZero();
    axis[1] = edge[5];
    axis[2] = -edge[4];
    axis[3] = edge[3];
    normal[0] = edge[3].cross(edge[4]);
    normal[1] = edge[2].cross(edge[1]);
    normal[2] = edge[0].cross(edge[2]);
    normal[3] = edge[1].cross(edge[0]);
    vol6 = edge[0].dot(normal[0]);
  }

  /// Edge vectors in kTetEdgeCorners order, each from its first corner to
  /// its second: a-x, b-x, c-x, b-a, c-a, c-b.
  std::array<Eigen::Vector3d, 6> edge;
  /// axis[k] for the chain rule above: 0, c-b, a-c, b-a.
  std::array<Eigen::Vector3d, 4> axis;
  /// Outward face normals, |normal[k]| = 2 * area of face k.
  std::array<Eigen::Vector3d, 4> normal;
  /// Six times the signed volume; > 0 for a positively oriented tet.
  /// Its gradient with respect to x is -normal[0].
  double vol6;
};

/// |normal[k]| for k = 0..3 (square roots taken in SIMD lanes).
inline Eigen::Array4d FaceNormalLengths(const TetNormals& t) {
  Eigen::Array4d squared;
  for (int k = 0; k < 4; ++k) squared[k] = t.normal[k].squaredNorm();
  return squared.sqrt();
}

/// The lengths and directions of a tet's face normals, for the functors
/// that need unit normals (the angle functors do not).
struct TetUnitNormals {
  explicit TetUnitNormals(const TetNormals& t) : norm(FaceNormalLengths(t)) {
    inv_norm = norm.inverse();
    for (int k = 0; k < 4; ++k) unit[k] = t.normal[k] * inv_norm[k];
  }

  /// |normal[k]| = 2 * area of face k.
  Eigen::Array4d norm;
  /// 1 / |normal[k]|.
  Eigen::Array4d inv_norm;
  /// Unit outward face normals.
  std::array<Eigen::Vector3d, 4> unit;
};

}  // namespace tetopt::quality
