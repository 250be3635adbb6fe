// The six dihedral angles of a tet with one free vertex, their cosines and
// sines, each with its analytic gradient with respect to the free vertex.
//
// The tet is (x, a, b, c), positively oriented when
// dot(cross(a - x, b - x), c - x) > 0. Values are reported per edge in the
// order of kTetEdgeCorners: x-a, x-b, x-c, a-b, a-c, b-c. A function given
// gradients writes gradient[e] = d value[e] / dx.
//
// The dihedral angle at an edge is the interior angle between the two faces
// that meet there. With outward face normals n_k, n_l it is
//   cos = -n_k . n_l / (|n_k| |n_l|),
//   sin = |n_k x n_l| / (|n_k| |n_l|) = 6 |V| |edge| / (|n_k| |n_l|),
// where |n| is twice the face area. The second form of the sine is used: it
// is accurate for angles near 0 and 180 degrees, where 1 - cos^2 cancels, and
// its gradient is defined for flat tets. The angle is atan2(sin, cos), never
// acos of a clipped cosine; since atan2 ignores a common positive factor,
// the angle functors skip normalizing the normals and use Atan2Upper, a
// faster atan2 for a nonnegative first argument.
//
// Preconditions: every face has positive area. Angles and sines are
// meaningful for positive tets; for an inverted tet the values are those of
// its mirror image (the patch's feasibility test rejects inverted tets).
#pragma once

#include <cmath>
#include <type_traits>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "quality/atan2_upper.h"
#include "quality/face_frame.h"
#include "quality/tet_normals.h"

namespace tetopt::quality {

namespace detail {

/// Calls f(std::integral_constant<int, e>) for e = 0..5, unrolled at
/// compile time so that the face indices of each edge are constants.
template <typename F>
inline void ForEachTetEdge(F&& f) {
  [&]<int... kE>(std::integer_sequence<int, kE...>) {
    (f(std::integral_constant<int, kE>{}), ...);
  }(std::make_integer_sequence<int, 6>{});
}

/// grad_x (n_k . n_l) = axis_k x n_l + axis_l x n_k for the faces k, l of
/// one edge (axis_0 = 0: face 0 does not move).
template <int kK, int kL>
inline Eigen::Vector3d DotGradient(const TetNormals& t) {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  if constexpr (kK != 0) r += t.axis[kK].cross(t.normal[kL]);
  if constexpr (kL != 0) r += t.axis[kL].cross(t.normal[kK]);
  return r;
}

/// grad_x |n_k| / |n_k| for each face (zero for face 0).
inline void LogAreaGradients(const TetNormals& t, const TetUnitNormals& u, Eigen::Vector3d* h) {
  h[0].setZero();
  for (int k = 1; k < 4; ++k) h[k] = u.inv_norm[k] * t.axis[k].cross(u.unit[k]);
}

/// The gradient with respect to x of 6 |V| |edge e|:
/// |vol6| grad|edge| - sign(vol6) |edge| n_0, where grad|edge| is nonzero
/// only for the edges incident to x (e < 3).
template <int kE>
inline Eigen::Vector3d VolumeLengthGradient(const TetNormals& t, double abs_vol6, double sign,
                                            double length) {
  Eigen::Vector3d r = (-sign * length) * t.normal[0];
  if constexpr (kE < 3) r -= (abs_vol6 / length) * t.edge[kE];
  return r;
}

/// The six edge lengths, in edge order (square roots taken in SIMD lanes).
inline Eigen::Array<double, 6, 1> EdgeLengths(const TetNormals& t) {
  Eigen::Array<double, 6, 1> squared;
  for (int e = 0; e < 6; ++e) squared[e] = t.edge[e].squaredNorm();
  return squared.sqrt();
}

/// 1 / |n_0|^2: a factor, constant in x, that brings the unnormalized sine
/// and cosine products (length^4) to order one before the angle functors
/// square them.
inline double AngleScale(const TetNormals& t) { return 1.0 / t.normal[0].squaredNorm(); }

}  // namespace detail

/// The six dihedral cosines, in edge order (see kTetEdgeCorners). Unitless,
/// in [-1, 1]; 1/3 for every edge of the regular tet.
inline void DihedralCosines(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                            double* cosines) {
  const TetNormals t(x, a, b, c);
  const TetUnitNormals u(t);
  detail::ForEachTetEdge([&](auto e) {
    constexpr int kK = kTetEdgeFaces[e][0];
    constexpr int kL = kTetEdgeFaces[e][1];
    cosines[e] = -u.unit[kK].dot(u.unit[kL]);
  });
}

/// The six dihedral cosines and their gradients with respect to x
/// (units: 1 / length).
inline void DihedralCosinesAndGradients(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                        const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                        double* cosines, Eigen::Vector3d* gradients) {
  const TetNormals t(x, a, b, c);
  const TetUnitNormals u(t);
  Eigen::Vector3d h[4];
  detail::LogAreaGradients(t, u, h);
  detail::ForEachTetEdge([&](auto e) {
    constexpr int kK = kTetEdgeFaces[e][0];
    constexpr int kL = kTetEdgeFaces[e][1];
    const double cosine = -u.unit[kK].dot(u.unit[kL]);
    cosines[e] = cosine;
    // cos = -(n_k . n_l) / (|n_k| |n_l|): the dot product's gradient, then
    // the normals' lengths.
    gradients[e] = -(u.inv_norm[kK] * u.inv_norm[kL]) * detail::DotGradient<kK, kL>(t) -
                   cosine * (h[kK] + h[kL]);
  });
}

/// The six dihedral sines, in edge order, with the fixed face's quantities
/// precomputed (frame = MakeFaceFrame(a, b, c)). Unitless, in [0, 1]; 0 for
/// a flat tet.
[[gnu::always_inline]] inline void DihedralSines(const Eigen::Vector3d& x,
                                                const Eigen::Vector3d& a,
                                                const Eigen::Vector3d& b,
                                                const Eigen::Vector3d& c,
                                                const FaceFrame& frame, double* sines) {
  const Eigen::Vector3d e0 = a - x, e1 = b - x, e2 = c - x;
  const Eigen::Vector3d n1 = e2.cross(e1), n2 = e0.cross(e2), n3 = e1.cross(e0);
  const double abs_vol6 = std::abs(e0.dot(frame.normal));
  // The lengths of the edges at x and of the moving normals, two SIMD lanes
  // at a time and kept in registers (an Eigen 6-array was spilled and
  // reloaded across lanes, stalling on the store).
  const Eigen::Array2d r01 = Eigen::Array2d(e0.squaredNorm(), e1.squaredNorm()).sqrt();
  const Eigen::Array2d r2n = Eigen::Array2d(e2.squaredNorm(), n1.squaredNorm()).sqrt();
  const Eigen::Array2d inv23 = Eigen::Array2d(n2.squaredNorm(), n3.squaredNorm()).sqrt().inverse();
  // inv_norm[k] of face k = 0..3 (kTetEdgeFaces gives each edge's two faces).
  const double inv_norm[4] = {frame.inv_norm, 1.0 / r2n[1], inv23[0], inv23[1]};
  const double length[6] = {r01[0], r01[1], r2n[0],
                            frame.length[0], frame.length[1], frame.length[2]};
  detail::ForEachTetEdge([&](auto e) {
    constexpr int kK = kTetEdgeFaces[e][0];
    constexpr int kL = kTetEdgeFaces[e][1];
    sines[e] = abs_vol6 * length[e] * (inv_norm[kK] * inv_norm[kL]);
  });
}

/// The six dihedral sines, in edge order. Unitless, in [0, 1]; 0 for a flat
/// tet.
inline void DihedralSines(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b, const Eigen::Vector3d& c, double* sines) {
  DihedralSines(x, a, b, c, MakeFaceFrame(a, b, c), sines);
}

/// The six dihedral sines and their gradients with respect to x
/// (units: 1 / length). At a flat tet the gradient is the one-sided
/// gradient from the positive side.
inline void DihedralSinesAndGradients(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                      const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                      double* sines, Eigen::Vector3d* gradients) {
  const TetNormals t(x, a, b, c);
  const TetUnitNormals u(t);
  const double abs_vol6 = std::abs(t.vol6);
  const double sign = t.vol6 < 0.0 ? -1.0 : 1.0;
  const Eigen::Array<double, 6, 1> length = detail::EdgeLengths(t);
  Eigen::Vector3d h[4];
  detail::LogAreaGradients(t, u, h);
  detail::ForEachTetEdge([&](auto e) {
    constexpr int kK = kTetEdgeFaces[e][0];
    constexpr int kL = kTetEdgeFaces[e][1];
    const double scale = u.inv_norm[kK] * u.inv_norm[kL];
    const double sine = abs_vol6 * length[e] * scale;
    sines[e] = sine;
    gradients[e] = scale * detail::VolumeLengthGradient<e>(t, abs_vol6, sign, length[e]) -
                   sine * (h[kK] + h[kL]);
  });
}

namespace detail {

/// The sine and cosine of every dihedral angle times a common positive
/// factor w |n_k| |n_l| (w = AngleScale), and the edge lengths: all an
/// angle functor needs besides the normals.
struct ScaledSinesCosines {
  ScaledSinesCosines(const TetNormals& t, double w) {
    Eigen::Array<double, 6, 1> squared_length;
    ForEachTetEdge([&](auto e) {
      constexpr int kK = kTetEdgeFaces[e][0];
      constexpr int kL = kTetEdgeFaces[e][1];
      squared_length[e] = t.edge[e].squaredNorm();
      cosine[e] = -t.normal[kK].dot(t.normal[kL]) * w;
    });
    length = squared_length.sqrt();
    sine = (std::abs(t.vol6) * w) * length;
  }
  Eigen::Array<double, 6, 1> length, sine, cosine;
};

}  // namespace detail

/// The six dihedral angles in RADIANS, in edge order, each in [0, pi].
/// acos(1/3) (70.53 degrees) for every edge of the regular tet.
inline void DihedralAngles(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b, const Eigen::Vector3d& c, double* angles) {
  const TetNormals t(x, a, b, c);
  const detail::ScaledSinesCosines sc(t, detail::AngleScale(t));
  Eigen::Map<Eigen::Array<double, 6, 1>> out(angles);
  out = Atan2Upper<6>(sc.sine, sc.cosine);
}

/// The six dihedral angles in RADIANS and their gradients with respect to x
/// (units: radians / length).
inline void DihedralAnglesAndGradients(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                       double* angles, Eigen::Vector3d* gradients) {
  const TetNormals t(x, a, b, c);
  const double w = detail::AngleScale(t);
  const detail::ScaledSinesCosines sc(t, w);
  Eigen::Map<Eigen::Array<double, 6, 1>> out(angles);
  out = Atan2Upper<6>(sc.sine, sc.cosine);
  // d atan2(s, c) = (c ds - s dc) / (s^2 + c^2), for the scaled s and c.
  const Eigen::Array<double, 6, 1> factor = w / (sc.sine.square() + sc.cosine.square());
  const double abs_vol6 = std::abs(t.vol6);
  const double sign = t.vol6 < 0.0 ? -1.0 : 1.0;
  detail::ForEachTetEdge([&](auto e) {
    constexpr int kK = kTetEdgeFaces[e][0];
    constexpr int kL = kTetEdgeFaces[e][1];
    gradients[e] =
        (sc.cosine[e] * detail::VolumeLengthGradient<e>(t, abs_vol6, sign, sc.length[e]) +
         sc.sine[e] * detail::DotGradient<kK, kL>(t)) *
        factor[e];
  });
}

}  // namespace tetopt::quality
