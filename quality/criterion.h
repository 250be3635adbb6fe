// The optimization criteria the smoother and the CLI choose by name.
//
// Each criterion is a set of functions per tet whose minimum is maximized:
//
//   name            functions per tet
//   maxmin-angle    the 6 dihedral angles (radians)
//   minmax-angle    minus each of the 6 dihedral angles (radians)
//   maxmin-cosine   the 6 dihedral cosines
//   minmax-cosine   minus each of the 6 dihedral cosines
//   maxmin-sine     the 6 dihedral sines
//   maxmin-aspect   1 aspect ratio 3 r_in / R_circ
//
// The first five are the objectives of Freitag & Ollivier-Gooch; the aspect
// ratio is the sixth. Note that maxmin-cosine maximizes the smallest cosine,
// i.e. it shrinks the largest angle, and minmax-cosine grows the smallest.
// The functions use the free-vertex tet (x, a, b, c) of quality/tet_normals.h,
// in the edge order of kTetEdgeCorners; gradients are with respect to x.
#pragma once

#include <algorithm>
#include <array>
#include <string_view>

#include <Eigen/Core>

#include "quality/tet_aspect.h"
#include "quality/tet_dihedral.h"

namespace tetopt::quality {

enum class Criterion {
  kMaxMinAngle,   ///< maximize the smallest dihedral angle
  kMinMaxAngle,   ///< minimize the largest dihedral angle
  kMaxMinCosine,  ///< maximize the smallest dihedral cosine (shrinks the largest angle)
  kMinMaxCosine,  ///< minimize the largest dihedral cosine (grows the smallest angle)
  kMaxMinSine,    ///< maximize the smallest dihedral sine (avoids angles near 0 and 180)
  kMaxMinAspect,  ///< maximize the smallest aspect ratio 3 r_in / R_circ
};

/// Every criterion, in declaration order (for help texts and tests).
inline constexpr std::array<Criterion, 6> kAllCriteria = {
    Criterion::kMaxMinAngle,  Criterion::kMinMaxAngle, Criterion::kMaxMinCosine,
    Criterion::kMinMaxCosine, Criterion::kMaxMinSine,  Criterion::kMaxMinAspect};

/// The criterion's name as the CLI spells it, e.g. "maxmin-angle".
constexpr const char* ToString(Criterion criterion) {
  switch (criterion) {
    case Criterion::kMaxMinAngle: return "maxmin-angle";
    case Criterion::kMinMaxAngle: return "minmax-angle";
    case Criterion::kMaxMinCosine: return "maxmin-cosine";
    case Criterion::kMinMaxCosine: return "minmax-cosine";
    case Criterion::kMaxMinSine: return "maxmin-sine";
    case Criterion::kMaxMinAspect: return "maxmin-aspect";
  }
  return "unknown";
}

/// Parses a name written by ToString. Returns false (and leaves *criterion
/// unchanged) for an unknown name.
constexpr bool FromString(std::string_view name, Criterion* criterion) {
  for (const Criterion c : kAllCriteria) {
    if (name == ToString(c)) {
      *criterion = c;
      return true;
    }
  }
  return false;
}

/// Number of functions per tet: 6 for the per-edge criteria, 1 for aspect.
constexpr int NumFunctionsPerTet(Criterion criterion) {
  return criterion == Criterion::kMaxMinAspect ? 1 : 6;
}

/// The most functions any criterion has per tet (for stack buffers).
inline constexpr int kMaxFunctionsPerTet = 6;

namespace detail {

/// Negates six values and, when g is not null, their gradients.
inline void Negate(double* f, Eigen::Vector3d* g) {
  for (int e = 0; e < 6; ++e) f[e] = -f[e];
  if (g != nullptr) {
    for (int e = 0; e < 6; ++e) g[e] = -g[e];
  }
}

}  // namespace detail

/// The criterion's functions for tet (x, a, b, c): writes
/// NumFunctionsPerTet(criterion) values to f. Angles are in radians.
inline void TetCriterionValues(Criterion criterion, const Eigen::Vector3d& x,
                               const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c, double* f) {
  switch (criterion) {
    case Criterion::kMaxMinAngle:
      DihedralAngles(x, a, b, c, f);
      return;
    case Criterion::kMinMaxAngle:
      DihedralAngles(x, a, b, c, f);
      detail::Negate(f, nullptr);
      return;
    case Criterion::kMaxMinCosine:
      DihedralCosines(x, a, b, c, f);
      return;
    case Criterion::kMinMaxCosine:
      DihedralCosines(x, a, b, c, f);
      detail::Negate(f, nullptr);
      return;
    case Criterion::kMaxMinSine:
      DihedralSines(x, a, b, c, f);
      return;
    case Criterion::kMaxMinAspect:
      f[0] = TetAspect(x, a, b, c);
      return;
  }
}

/// TetCriterionValues with the fixed face's quantities precomputed (frame =
/// MakeFaceFrame(a, b, c)): the same values, bit for bit. The sine criterion
/// reads the frame; the others do not need it.
inline void TetCriterionValues(Criterion criterion, const Eigen::Vector3d& x,
                               const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c, const FaceFrame& frame, double* f) {
  if (criterion == Criterion::kMaxMinSine) {
    DihedralSines(x, a, b, c, frame, f);
  } else {
    TetCriterionValues(criterion, x, a, b, c, f);
  }
}

/// The criterion's functions for tet (x, a, b, c) and their gradients with
/// respect to x: writes NumFunctionsPerTet(criterion) entries to f and g.
inline void TetCriterionValuesAndGradients(Criterion criterion, const Eigen::Vector3d& x,
                                           const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                           const Eigen::Vector3d& c, double* f,
                                           Eigen::Vector3d* g) {
  switch (criterion) {
    case Criterion::kMaxMinAngle:
      DihedralAnglesAndGradients(x, a, b, c, f, g);
      return;
    case Criterion::kMinMaxAngle:
      DihedralAnglesAndGradients(x, a, b, c, f, g);
      detail::Negate(f, g);
      return;
    case Criterion::kMaxMinCosine:
      DihedralCosinesAndGradients(x, a, b, c, f, g);
      return;
    case Criterion::kMinMaxCosine:
      DihedralCosinesAndGradients(x, a, b, c, f, g);
      detail::Negate(f, g);
      return;
    case Criterion::kMaxMinSine:
      DihedralSinesAndGradients(x, a, b, c, f, g);
      return;
    case Criterion::kMaxMinAspect:
      f[0] = TetAspectAndGradient(x, a, b, c, g);
      return;
  }
}

/// The quality of a whole tet (p0, p1, p2, p3) under a criterion, for
/// reporting: the smallest of its functions, so larger is better for every
/// criterion. Angle criteria report radians (minmax-angle gives minus the
/// largest angle).
inline double TetCriterionQuality(Criterion criterion, const Eigen::Vector3d& p0,
                                  const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                  const Eigen::Vector3d& p3) {
  double f[kMaxFunctionsPerTet] = {};
  TetCriterionValues(criterion, p0, p1, p2, p3, f);
  return *std::min_element(f, f + NumFunctionsPerTet(criterion));
}

}  // namespace tetopt::quality
