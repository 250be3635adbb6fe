// The inverse mean ratio of a corner matrix: a smooth barrier for global
// smoothing (Mesquite's feasible-Newton objective), with its analytic
// gradient.
//
// A corner is given by its edge matrix A = [e_0 e_1 e_2] (columns: the three
// edges from the corner, det A > 0 when valid) and a constant M that maps the
// ideal element's corner to the identity: S = A M. Then
//   f(A) = |S|_F^2 / (3 det(S)^(2/3))  >= 1,
// equal to 1 exactly when S is a multiple of a rotation (the ideal shape, at
// any size and orientation), and going to +infinity as det S -> 0+: a
// barrier that no descent method crosses. It is invariant under scaling,
// rotation and translation of the element. Its gradient is
//   df/dS = 2 / (3 det(S)^(2/3)) (S - |S|_F^2 / 3 S^-T),   df/dA = df/dS M^T.
//
// Tets: the corner is p0 with edges p1 - p0, p2 - p0, p3 - p0 (positive
// orientation as in quality/tet_normals.h), and M = W^-1 for the regular tet
// W. Hex corners: the edges of quality/hex_corner.h, M = I (the cube).
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <Eigen/LU>

namespace tetopt::quality {

/// W^-1 for the regular tet of unit edges with corners 0, (1, 0, 0),
/// (1/2, sqrt(3)/2, 0), (1/2, sqrt(3)/6, sqrt(2/3)), as columns of W.
inline Eigen::Matrix3d RegularTetCornerInverse() {
  Eigen::Matrix3d w;
  w << 1.0, 0.5, 0.5,                                //
      0.0, std::sqrt(3.0) / 2.0, std::sqrt(3.0) / 6.0,  //
      0.0, 0.0, std::sqrt(2.0 / 3.0);
  return w.inverse();
}

/// f(A) above for S = A M; +infinity if det S <= 0 (or is not finite). With
/// gradient not null, writes df/dA to it (zero when f is infinite).
inline double InverseMeanRatio(const Eigen::Matrix3d& a, const Eigen::Matrix3d& m,
                               Eigen::Matrix3d* gradient) {
  const Eigen::Matrix3d s = a * m;
  const double det = s.determinant();
  if (!(det > 0.0) || !std::isfinite(det)) {
    if (gradient != nullptr) gradient->setZero();
    return std::numeric_limits<double>::infinity();
  }
  const double norm2 = s.squaredNorm();
  const double det23 = std::cbrt(det * det);
  const double f = norm2 / (3.0 * det23);
  if (gradient != nullptr) {
    const Eigen::Matrix3d d_s = (2.0 / (3.0 * det23)) * (s - (norm2 / 3.0) * s.inverse().transpose());
    *gradient = d_s * m.transpose();
  }
  return f;
}

/// The inverse mean ratio of tet (p0, p1, p2, p3) against the regular tet
/// (m = RegularTetCornerInverse()); with gradient not null, gradient[i] =
/// df / dp_i.
inline double TetInverseMeanRatio(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                  const Eigen::Vector3d& p2, const Eigen::Vector3d& p3,
                                  const Eigen::Matrix3d& m,
                                  std::array<Eigen::Vector3d, 4>* gradient) {
  Eigen::Matrix3d a;
  a << p1 - p0, p2 - p0, p3 - p0;
  if (gradient == nullptr) return InverseMeanRatio(a, m, nullptr);
  Eigen::Matrix3d g;
  const double f = InverseMeanRatio(a, m, &g);
  for (int i = 0; i < 3; ++i) (*gradient)[i + 1] = g.col(i);
  (*gradient)[0] = -(g.col(0) + g.col(1) + g.col(2));
  return f;
}

/// The inverse mean ratio of a hex corner p with its three neighbours q_i (in
/// the order of kHexCornerNeighbors) against the cube corner; with gradient
/// not null, gradient[0] = df/dp and gradient[1 + i] = df/dq_i.
inline double HexCornerInverseMeanRatio(const Eigen::Vector3d& p, const Eigen::Vector3d& q0,
                                        const Eigen::Vector3d& q1, const Eigen::Vector3d& q2,
                                        std::array<Eigen::Vector3d, 4>* gradient) {
  return TetInverseMeanRatio(p, q0, q1, q2, Eigen::Matrix3d::Identity(), gradient);
}

}  // namespace tetopt::quality
