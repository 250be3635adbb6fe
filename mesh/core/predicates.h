// Exact geometric predicates for double-precision points.
//
// Each predicate first evaluates its determinant in floating point with a
// guaranteed forward error bound (Shewchuk's static/semi-static filter).
// That filter is inline, here, so that the common case costs no call; when
// it cannot certify the sign, an out-of-line adaptive fallback
// (predicates.cpp) evaluates the determinant exactly: from the coordinate
// differences when they are all exact doubles, else on floating-point
// expansions of the differences, and, for inputs whose products could
// overflow or underflow, in exact rational arithmetic. The returned sign is
// always the sign of the exact determinant of the given doubles.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace tetopt {

/// Sign of det[b - a, c - a, d - a] = dot(cross(b - a, c - a), d - a).
/// +1: (a, b, c, d) is positively oriented (d lies on the side of plane abc
/// that the right-hand normal of abc points to); -1: negatively oriented;
/// 0: the four points are coplanar. This is TetGen's convention, and the
/// opposite of Shewchuk's orient3d.
inline int Orient3d(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Eigen::Vector3d& c, const Eigen::Vector3d& d);

/// In-sphere test for a positively oriented tet (a, b, c, d).
/// +1: e lies strictly inside the circumsphere of abcd; -1: strictly
/// outside; 0: on it. For a negatively oriented tet the sign flips; for a
/// flat tet the result is the sign of the exact lifted determinant.
inline int InSphere(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                    const Eigen::Vector3d& e);

/// The three orientations of a fan around segment ab, as in ClassifyFace:
/// signs[i] = Orient3d(a, p[i], p[(i + 1) % 3], b) for i = 0, 1, 2, each
/// exact. Cheaper than three calls: the differences from a are shared.
inline void Orient3dFan(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d* const (&p)[3], int (&signs)[3]);

/// The floating-point values behind Orient3dFan, for callers that also ask
/// how flat each tet of the fan is (mesh/core/near_coplanar.h): det[i] is the
/// rounded determinant of signs[i] (absolute error below 1e-14 M^3),
/// permanent[i] its absolute-value expansion, and M = max_difference the
/// largest absolute coordinate difference from a.
struct FanDeterminants {
  double det[3];
  double permanent[3];  ///< the absolute-value expansion of each det (finite or not)
  double max_difference;
};

/// Orient3dFan, also writing the rounded determinants to *dets.
inline void Orient3dFan(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d* const (&p)[3], int (&signs)[3], FanDeterminants* dets);

/// Sign of the 2D orientation of (a, b, c) projected onto the coordinate
/// plane that drops axis `drop_axis` (0, 1 or 2): +1 counterclockwise.
/// Used for exact coplanar tests on points known to be coplanar.
int Orient2dProjected(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c, int drop_axis);

// ---------------------------------------------------------------------------
// Implementation: the filters (stage 1, see predicate_stage.h). Not API.
namespace predicates_internal {

inline constexpr double kEpsilon = 0x1p-53;  // unit roundoff of double
inline constexpr int kUndecided = 2;         // filter result when the sign is not certified

// Each monomial reaches the computed determinant through at most k roundings
// (the coordinate differences included), so |computed - exact| <= gamma_k P
// with gamma_k = k eps / (1 - k eps) and P the exact permanent; the computed
// permanent P~ satisfies P <= P~ / (1 - gamma_k), and the bound itself is
// rounded once. (k + 1) eps P~ covers all of that with a spare eps P~, which
// absorbs the absolute error (at most 2^-1075, times the remaining factors)
// of every product that underflows. k = 4 for orient2d (2 differences,
// product, difference), 8 for orient3d (3 differences, 2 products, minor,
// 2 sums), 16 for insphere (5 differences, square, 2 lift sums, 2 for the
// minor, z product, 2 sums, lift product, 2 sums).
inline constexpr double kOrient2dBound = 5.0 * kEpsilon;
inline constexpr double kOrient3dBound = 9.0 * kEpsilon;
inline constexpr double kInSphereBound = 17.0 * kEpsilon;
// The in-sphere filter's cheap tier bounds the exact permanent P by
// 72 M^2 mx my mz (M, mx, my, mz: the largest computed difference overall
// and per axis), which the rounded differences and the 4 roundings of the
// product C~ raise by at most (1 - eps)^-9; with C~ >= 2^-600 every partial
// product is normal and the underflow error (2^-683) is below 2^-83 C~. So
// |computed - exact| <= 16 eps / (1 - 16 eps) 72 C~ (1 + 10 eps) + 2^-83 C~
// < 1160 eps C~, and 1280 eps C~ (rounded once) covers it.
inline constexpr double kInSphereCheapBound = 1280.0 * kEpsilon;

// Underflow guards. orient2d: at most 2 * 2^-1075 of absolute error, far
// below eps P~ >= 2^-953. orient3d: with |differences| <= 2^128 at most
// 3 (2 * 2^128 + 1) 2^-1075 < 2^-944, below eps P~ >= 2^-883. insphere: at
// most 2^8 (2^128)^3 2^-1075 = 2^-683, below eps P~ >= 2^-653. The upper
// guards exclude overflow; NaN fails every comparison.
inline constexpr double kOrient2dMinPermanent = 0x1p-900;
inline constexpr double kOrient2dMaxPermanent = 0x1p+1000;
inline constexpr double kOrient3dMinPermanent = 0x1p-830;
inline constexpr double kInSphereMinPermanent = 0x1p-600;
inline constexpr double kMaxFilterDifference = 0x1p+128;

inline double MaxOf(double a, double b, double c) { return std::max(std::max(a, b), c); }

inline int CertifiedSign(double det, double bound) {
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return kUndecided;
}

[[gnu::always_inline]] inline int Orient2dFilter(double ax, double ay, double bx, double by,
                                                 double cx, double cy) {
  const double ux = bx - ax, uy = by - ay;
  const double vx = cx - ax, vy = cy - ay;
  const double left = ux * vy, right = uy * vx;
  const double det = left - right;
  const double permanent = std::abs(left) + std::abs(right);
  if (!(permanent >= kOrient2dMinPermanent && permanent <= kOrient2dMaxPermanent)) {
    return kUndecided;
  }
  return CertifiedSign(det, kOrient2dBound * permanent);
}

[[gnu::always_inline]] inline int Orient3dFilter(const Eigen::Vector3d& a,
                                                 const Eigen::Vector3d& b,
                                                 const Eigen::Vector3d& c,
                                                 const Eigen::Vector3d& d) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  const double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
  const double vywz = vy * wz, vzwy = vz * wy;
  const double vzwx = vz * wx, vxwz = vx * wz;
  const double vxwy = vx * wy, vywx = vy * wx;
  const double det = ux * (vywz - vzwy) + uy * (vzwx - vxwz) + uz * (vxwy - vywx);
  const double aux = std::abs(ux), auy = std::abs(uy), auz = std::abs(uz);
  const double permanent = aux * (std::abs(vywz) + std::abs(vzwy)) +
                           auy * (std::abs(vzwx) + std::abs(vxwz)) +
                           auz * (std::abs(vxwy) + std::abs(vywx));
  const double max_difference =
      std::max(MaxOf(aux, auy, auz), std::max(MaxOf(std::abs(vx), std::abs(vy), std::abs(vz)),
                                              MaxOf(std::abs(wx), std::abs(wy), std::abs(wz))));
  if (!(permanent >= kOrient3dMinPermanent && max_difference <= kMaxFilterDifference)) {
    return kUndecided;
  }
  return CertifiedSign(det, kOrient3dBound * permanent);
}

// Evaluates det[[|p - e|^2, p - e]] over the rows p = a, b, c, d by
// cofactors along the lift column.
[[gnu::always_inline]] inline int InSphereFilter(const Eigen::Vector3d& a,
                                                 const Eigen::Vector3d& b,
                                                 const Eigen::Vector3d& c,
                                                 const Eigen::Vector3d& d,
                                                 const Eigen::Vector3d& e) {
  const double ax = a[0] - e[0], ay = a[1] - e[1], az = a[2] - e[2];
  const double bx = b[0] - e[0], by = b[1] - e[1], bz = b[2] - e[2];
  const double cx = c[0] - e[0], cy = c[1] - e[1], cz = c[2] - e[2];
  const double dx = d[0] - e[0], dy = d[1] - e[1], dz = d[2] - e[2];
  // xy minors m_ij = x_i y_j - y_i x_j, as product pairs.
  const double axby = ax * by, bxay = bx * ay, axcy = ax * cy, cxay = cx * ay;
  const double axdy = ax * dy, dxay = dx * ay, bxcy = bx * cy, cxby = cx * by;
  const double bxdy = bx * dy, dxby = dx * by, cxdy = cx * dy, dxcy = dx * cy;
  const double ab = axby - bxay, ac = axcy - cxay, ad = axdy - dxay;
  const double bc = bxcy - cxby, bd = bxdy - dxby, cd = cxdy - dxcy;
  // 3x3 determinants of the other three rows, expanded along z.
  const double bcd = bz * cd - cz * bd + dz * bc;
  const double acd = az * cd - cz * ad + dz * ac;
  const double abd = az * bd - bz * ad + dz * ab;
  const double abc = az * bc - bz * ac + cz * ab;
  const double alift = ax * ax + ay * ay + az * az;
  const double blift = bx * bx + by * by + bz * bz;
  const double clift = cx * cx + cy * cy + cz * cz;
  const double dlift = dx * dx + dy * dy + dz * dz;
  const double det = (alift * bcd - blift * acd) + (clift * abd - dlift * abc);

  const double aaz = std::abs(az), abz = std::abs(bz), acz = std::abs(cz), adz = std::abs(dz);
  const double mx = std::max(std::max(std::abs(ax), std::abs(bx)), std::max(std::abs(cx), std::abs(dx)));
  const double my = std::max(std::max(std::abs(ay), std::abs(by)), std::max(std::abs(cy), std::abs(dy)));
  const double mz = std::max(std::max(aaz, abz), std::max(acz, adz));
  const double max_difference = MaxOf(mx, my, mz);
  if (!(max_difference <= kMaxFilterDifference)) return kUndecided;
  // Cheap tier: the permanent is at most 72 M^2 mx my mz (a lift is at most
  // 3 M^2, a 3x3 permanent at most 6 mx my mz).
  const double cheap = (max_difference * max_difference) * ((mx * my) * mz);
  if (cheap >= kInSphereMinPermanent) {
    const int sign = CertifiedSign(det, kInSphereCheapBound * cheap);
    if (sign != kUndecided) return sign;
  }
  const double pab = std::abs(axby) + std::abs(bxay), pac = std::abs(axcy) + std::abs(cxay);
  const double pad = std::abs(axdy) + std::abs(dxay), pbc = std::abs(bxcy) + std::abs(cxby);
  const double pbd = std::abs(bxdy) + std::abs(dxby), pcd = std::abs(cxdy) + std::abs(dxcy);
  const double pbcd = abz * pcd + acz * pbd + adz * pbc;
  const double pacd = aaz * pcd + acz * pad + adz * pac;
  const double pabd = aaz * pbd + abz * pad + adz * pab;
  const double pabc = aaz * pbc + abz * pac + acz * pab;
  const double permanent = (alift * pbcd + blift * pacd) + (clift * pabd + dlift * pabc);
  if (!(permanent >= kInSphereMinPermanent)) return kUndecided;
  return CertifiedSign(det, kInSphereBound * permanent);
}

// The fan's determinants det[u_i, u_j, w] = w . (u_i x u_j), with u_i =
// p_i - a, u_j = p_{(i+1)%3} - a and w = b - a: every monomial has the 8
// roundings of Orient3dFilter, so its bound and guards apply unchanged
// (the difference guard is taken over all 12 differences, which can only
// leave more signs undecided).
[[gnu::always_inline]] inline void Orient3dFanFilter(const Eigen::Vector3d& a,
                                                    const Eigen::Vector3d& b,
                                                    const Eigen::Vector3d* const (&p)[3],
                                                    int (&signs)[3], FanDeterminants* dets = nullptr) {
  double u[3][3];
  double max_difference = 0.0;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      u[i][k] = (*p[i])[k] - a[k];
      max_difference = std::max(max_difference, std::abs(u[i][k]));
    }
  }
  const double wx = b[0] - a[0], wy = b[1] - a[1], wz = b[2] - a[2];
  const double awx = std::abs(wx), awy = std::abs(wy), awz = std::abs(wz);
  max_difference = std::max(max_difference, MaxOf(awx, awy, awz));
  const bool in_range = max_difference <= kMaxFilterDifference;
  for (int i = 0; i < 3; ++i) {
    const double* x = u[i];
    const double* y = u[(i + 1) % 3];
    const double yz = x[1] * y[2], zy = x[2] * y[1];
    const double zx = x[2] * y[0], xz = x[0] * y[2];
    const double xy = x[0] * y[1], yx = x[1] * y[0];
    const double det = wx * (yz - zy) + wy * (zx - xz) + wz * (xy - yx);
    const double permanent = awx * (std::abs(yz) + std::abs(zy)) +
                             awy * (std::abs(zx) + std::abs(xz)) +
                             awz * (std::abs(xy) + std::abs(yx));
    signs[i] = in_range && permanent >= kOrient3dMinPermanent
                   ? CertifiedSign(det, kOrient3dBound * permanent)
                   : kUndecided;
    if (dets != nullptr) {
      dets->det[i] = det;
      dets->permanent[i] = permanent;
    }
  }
  if (dets != nullptr) dets->max_difference = max_difference;
}

/// The exact sign after an undecided filter (every stage after it).
int Orient3dAdaptive(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                     const Eigen::Vector3d& c, const Eigen::Vector3d& d);
int InSphereAdaptive(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                     const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                     const Eigen::Vector3d& e);

}  // namespace predicates_internal

inline int Orient3d(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  const int sign = predicates_internal::Orient3dFilter(a, b, c, d);
  if (sign != predicates_internal::kUndecided) [[likely]] return sign;
  return predicates_internal::Orient3dAdaptive(a, b, c, d);
}

// Forced inline: GCC kept it out of line, a call per in-sphere test.
[[gnu::always_inline]] inline int InSphere(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                           const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                                           const Eigen::Vector3d& e) {
  const int sign = predicates_internal::InSphereFilter(a, b, c, d, e);
  if (sign != predicates_internal::kUndecided) [[likely]] return sign;
  return predicates_internal::InSphereAdaptive(a, b, c, d, e);
}

inline void Orient3dFan(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d* const (&p)[3], int (&signs)[3]) {
  Orient3dFan(a, b, p, signs, nullptr);
}

inline void Orient3dFan(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d* const (&p)[3], int (&signs)[3], FanDeterminants* dets) {
  predicates_internal::Orient3dFanFilter(a, b, p, signs, dets);
  for (int i = 0; i < 3; ++i) {
    if (signs[i] != predicates_internal::kUndecided) [[likely]] continue;
    signs[i] = predicates_internal::Orient3dAdaptive(a, *p[i], *p[(i + 1) % 3], b);
  }
}

}  // namespace tetopt
