// Corner quality of a hexahedron (Verdict's corner definitions) with
// analytic gradients with respect to one free corner.
//
// Corner ordering is VTK's:
//
//          7-------6
//         /|      /|
//        4-------5 |        bottom face 0-1-2-3 counterclockwise seen from
//        | 3-----|-2        above, top face 4-5-6-7 directly above it
//        |/      |/         (4 over 0, 5 over 1, ...)
//        0-------1
//
// At corner k the three edge vectors are e_i = p[kHexCornerNeighbors[k][i]]
// - p[k], ordered so that det[e_0, e_1, e_2] > 0 for a valid hex, and the
// corner Jacobian matrix is A = [e_0 e_1 e_2]. Per corner:
//   Jacobian         J = det A = e_0 . (e_1 x e_2)           (units: length^3)
//   scaled Jacobian  J / (|e_0| |e_1| |e_2|)                  (in [-1, 1], 1 is best)
//   condition        |A|_F |A^-1|_F / 3                        (>= 1, 1 is best)
// For the unit cube every corner has J = 1, scaled Jacobian 1, condition 1.
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tetopt::quality {

/// The eight corners of a hex in VTK order.
using Hex = std::array<Eigen::Vector3d, 8>;

/// The neighbors of each corner, in the order that makes the corner
/// Jacobian positive for a valid hex.
inline constexpr std::array<std::array<int, 3>, 8> kHexCornerNeighbors = {
    {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}}};

/// The corner Jacobian determinant as a function of the corner's edge
/// vectors. ValueAndPartials writes d[i] = dJ / de_i.
struct CornerJacobian {
  static double Value(const Eigen::Vector3d& e0, const Eigen::Vector3d& e1,
                      const Eigen::Vector3d& e2) {
    return e0.dot(e1.cross(e2));
  }
  static double ValueAndPartials(const Eigen::Vector3d& e0, const Eigen::Vector3d& e1,
                                 const Eigen::Vector3d& e2, Eigen::Vector3d* d) {
    d[0] = e1.cross(e2);
    d[1] = e2.cross(e0);
    d[2] = e0.cross(e1);
    return e0.dot(d[0]);
  }
};

/// The corner scaled Jacobian J / (|e_0| |e_1| |e_2|). Precondition: no
/// edge has zero length.
struct CornerScaledJacobian {
  static double Value(const Eigen::Vector3d& e0, const Eigen::Vector3d& e1,
                      const Eigen::Vector3d& e2) {
    return e0.dot(e1.cross(e2)) / (e0.norm() * e1.norm() * e2.norm());
  }
  static double ValueAndPartials(const Eigen::Vector3d& e0, const Eigen::Vector3d& e1,
                                 const Eigen::Vector3d& e2, Eigen::Vector3d* d) {
    const double jacobian = CornerJacobian::ValueAndPartials(e0, e1, e2, d);
    const double l0 = e0.squaredNorm(), l1 = e1.squaredNorm(), l2 = e2.squaredNorm();
    const double inv_lengths = 1.0 / std::sqrt(l0 * l1 * l2);
    const double scaled = jacobian * inv_lengths;
    d[0] = d[0] * inv_lengths - (scaled / l0) * e0;
    d[1] = d[1] * inv_lengths - (scaled / l1) * e1;
    d[2] = d[2] * inv_lengths - (scaled / l2) * e2;
    return scaled;
  }
};

/// The corner condition number |A|_F |A^-1|_F / 3
/// = sqrt(sum |e_i|^2 * sum |e_i x e_j|^2) / (3 J). As in Verdict, a corner
/// with J <= 0 gets the largest double (and zero partials).
struct CornerCondition {
  static double Value(const Eigen::Vector3d& e0, const Eigen::Vector3d& e1,
                      const Eigen::Vector3d& e2) {
    const Eigen::Vector3d c0 = e1.cross(e2);
    const double jacobian = e0.dot(c0);
    if (!(jacobian > 0.0)) return std::numeric_limits<double>::max();
    const double frobenius2 = e0.squaredNorm() + e1.squaredNorm() + e2.squaredNorm();
    const double adjugate2 = c0.squaredNorm() + e2.cross(e0).squaredNorm() + e0.cross(e1).squaredNorm();
    return std::sqrt(frobenius2 * adjugate2) / (3.0 * jacobian);
  }
  static double ValueAndPartials(const Eigen::Vector3d& e0, const Eigen::Vector3d& e1,
                                 const Eigen::Vector3d& e2, Eigen::Vector3d* d) {
    const Eigen::Vector3d c0 = e1.cross(e2), c1 = e2.cross(e0), c2 = e0.cross(e1);
    const double jacobian = e0.dot(c0);
    if (!(jacobian > 0.0)) {
      d[0].setZero();
      d[1].setZero();
      d[2].setZero();
      return std::numeric_limits<double>::max();
    }
    const double s0 = e0.squaredNorm(), s1 = e1.squaredNorm(), s2 = e2.squaredNorm();
    const double d01 = e0.dot(e1), d12 = e1.dot(e2), d20 = e2.dot(e0);
    const double frobenius2 = s0 + s1 + s2;
    const double adjugate2 = c0.squaredNorm() + c1.squaredNorm() + c2.squaredNorm();
    const double condition = std::sqrt(frobenius2 * adjugate2) / (3.0 * jacobian);
    // d ln(condition) = d ln|A|_F + d ln|adj A|_F - d ln J, with
    // d|e_i x e_j|^2 / de_i = 2 (|e_j|^2 e_i - (e_i . e_j) e_j).
    const double inv_f = 1.0 / frobenius2, inv_a = 1.0 / adjugate2, inv_j = 1.0 / jacobian;
    d[0] = condition * (e0 * inv_f + ((s1 + s2) * e0 - d01 * e1 - d20 * e2) * inv_a - c0 * inv_j);
    d[1] = condition * (e1 * inv_f + ((s2 + s0) * e1 - d12 * e2 - d01 * e0) * inv_a - c1 * inv_j);
    d[2] = condition * (e2 * inv_f + ((s0 + s1) * e2 - d20 * e0 - d12 * e1) * inv_a - c2 * inv_j);
    return condition;
  }
};

/// The inverse corner condition number 1 / CornerCondition, in [0, 1]: 1
/// for a cube corner, 0 for J <= 0. Unlike the scaled Jacobian it falls as
/// one edge shrinks relative to the others, so maximizing its minimum keeps
/// edges from collapsing (a 1 x 1 x eps box scores about 2.12 eps).
struct CornerInverseCondition {
  static double Value(const Eigen::Vector3d& e0, const Eigen::Vector3d& e1,
                      const Eigen::Vector3d& e2) {
    const double condition = CornerCondition::Value(e0, e1, e2);
    return condition == std::numeric_limits<double>::max() ? 0.0 : 1.0 / condition;
  }
  static double ValueAndPartials(const Eigen::Vector3d& e0, const Eigen::Vector3d& e1,
                                 const Eigen::Vector3d& e2, Eigen::Vector3d* d) {
    const double condition = CornerCondition::ValueAndPartials(e0, e1, e2, d);
    if (condition == std::numeric_limits<double>::max()) return 0.0;
    const double inverse = 1.0 / condition;
    const double scale = -inverse * inverse;
    d[0] *= scale;
    d[1] *= scale;
    d[2] *= scale;
    return inverse;
  }
};

/// Writes F(e_0, e_1, e_2) of each of the 8 corners to values, where F is
/// one of CornerJacobian, CornerScaledJacobian, CornerCondition,
/// CornerInverseCondition.
template <typename F>
inline void HexCornerValues(const Hex& hex, double* values) {
  for (int k = 0; k < 8; ++k) {
    const auto& n = kHexCornerNeighbors[k];
    values[k] = F::Value(hex[n[0]] - hex[k], hex[n[1]] - hex[k], hex[n[2]] - hex[k]);
  }
}

/// The 8 corner values and their gradients with respect to the position of
/// corner `free_corner` (0..7). Corners that are neither the free corner nor
/// one of its three neighbors get a zero gradient.
template <typename F>
inline void HexCornerValuesAndGradients(const Hex& hex, int free_corner, double* values,
                                        Eigen::Vector3d* gradients) {
  for (int k = 0; k < 8; ++k) {
    const auto& n = kHexCornerNeighbors[k];
    Eigen::Vector3d d[3];
    values[k] = F::ValueAndPartials(hex[n[0]] - hex[k], hex[n[1]] - hex[k],
                                    hex[n[2]] - hex[k], d);
    // Moving the corner itself moves all three edge vectors by -dx; moving
    // a neighbor moves that one edge vector by +dx.
    if (k == free_corner) {
      gradients[k] = -(d[0] + d[1] + d[2]);
    } else if (n[0] == free_corner) {
      gradients[k] = d[0];
    } else if (n[1] == free_corner) {
      gradients[k] = d[1];
    } else if (n[2] == free_corner) {
      gradients[k] = d[2];
    } else {
      gradients[k].setZero();
    }
  }
}

/// The 8 corner Jacobian determinants (length^3).
inline void HexCornerJacobians(const Hex& hex, double* values) {
  HexCornerValues<CornerJacobian>(hex, values);
}
/// The 8 corner Jacobians and their gradients with respect to free_corner.
inline void HexCornerJacobiansAndGradients(const Hex& hex, int free_corner, double* values,
                                           Eigen::Vector3d* gradients) {
  HexCornerValuesAndGradients<CornerJacobian>(hex, free_corner, values, gradients);
}

/// The 8 corner scaled Jacobians (unitless, 1 for a box).
inline void HexCornerScaledJacobians(const Hex& hex, double* values) {
  HexCornerValues<CornerScaledJacobian>(hex, values);
}
/// The 8 corner scaled Jacobians and their gradients (1 / length) with
/// respect to free_corner.
inline void HexCornerScaledJacobiansAndGradients(const Hex& hex, int free_corner,
                                                 double* values, Eigen::Vector3d* gradients) {
  HexCornerValuesAndGradients<CornerScaledJacobian>(hex, free_corner, values, gradients);
}

/// The 8 corner condition numbers (unitless, 1 for a cube).
inline void HexCornerConditions(const Hex& hex, double* values) {
  HexCornerValues<CornerCondition>(hex, values);
}
/// The 8 corner condition numbers and their gradients (1 / length) with
/// respect to free_corner.
inline void HexCornerConditionsAndGradients(const Hex& hex, int free_corner, double* values,
                                            Eigen::Vector3d* gradients) {
  HexCornerValuesAndGradients<CornerCondition>(hex, free_corner, values, gradients);
}

/// The 8 inverse corner condition numbers (unitless, 1 for a cube, 0 when inverted).
inline void HexCornerInverseConditions(const Hex& hex, double* values) {
  HexCornerValues<CornerInverseCondition>(hex, values);
}
/// The 8 inverse corner condition numbers and their gradients (1 / length)
/// with respect to free_corner.
inline void HexCornerInverseConditionsAndGradients(const Hex& hex, int free_corner, double* values,
                                                   Eigen::Vector3d* gradients) {
  HexCornerValuesAndGradients<CornerInverseCondition>(hex, free_corner, values, gradients);
}

}  // namespace tetopt::quality
