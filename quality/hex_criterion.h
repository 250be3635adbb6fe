// The named optimization criteria of hex-mesh smoothing, the hex
// counterpart of Criterion (quality/criterion.h), both served by
// HexVertexPatch (quality/hex_patch.h), and a hex's quality by each.
#pragma once

#include <algorithm>
#include <string_view>

#include "quality/hex_corner.h"

namespace tetopt::quality {

enum class HexCriterion {
  kMaxMinScaledJacobian,     ///< maximize the smallest corner scaled Jacobian (blind to edge length)
  kMaxMinInverseCondition,  ///< maximize the smallest inverse corner condition number (1 for a cube corner)
};

/// The CLI name: "maxmin-scaled-jacobian" or "maxmin-inverse-condition".
constexpr const char* ToString(HexCriterion criterion) {
  switch (criterion) {
    case HexCriterion::kMaxMinScaledJacobian: return "maxmin-scaled-jacobian";
    case HexCriterion::kMaxMinInverseCondition: return "maxmin-inverse-condition";
  }
  return "unknown";
}

/// Parses a name written by ToString. Returns false (and leaves *criterion
/// unchanged) for anything else.
constexpr bool FromString(std::string_view name, HexCriterion* criterion) {
  for (const HexCriterion c : {HexCriterion::kMaxMinScaledJacobian, HexCriterion::kMaxMinInverseCondition}) {
    if (name == ToString(c)) {
      *criterion = c;
      return true;
    }
  }
  return false;
}

/// The criterion's value at one corner, from the corner's edge vectors.
inline double HexCornerCriterionValue(HexCriterion criterion, const Eigen::Vector3d& e0,
                                      const Eigen::Vector3d& e1, const Eigen::Vector3d& e2) {
  return criterion == HexCriterion::kMaxMinScaledJacobian ? CornerScaledJacobian::Value(e0, e1, e2)
                                                          : CornerInverseCondition::Value(e0, e1, e2);
}

/// The same with the partials d[i] = d value / d e_i.
inline double HexCornerCriterionValueAndPartials(HexCriterion criterion, const Eigen::Vector3d& e0,
                                                 const Eigen::Vector3d& e1, const Eigen::Vector3d& e2,
                                                 Eigen::Vector3d* d) {
  return criterion == HexCriterion::kMaxMinScaledJacobian
             ? CornerScaledJacobian::ValueAndPartials(e0, e1, e2, d)
             : CornerInverseCondition::ValueAndPartials(e0, e1, e2, d);
}

/// The smallest value of the criterion over the 8 corners of a hex (larger
/// is better), the hex counterpart of TetCriterionQuality.
inline double HexCriterionQuality(HexCriterion criterion, const Hex& hex) {
  double values[8];
  if (criterion == HexCriterion::kMaxMinScaledJacobian) {
    HexCornerScaledJacobians(hex, values);
  } else {
    HexCornerInverseConditions(hex, values);
  }
  return *std::min_element(values, values + 8);
}

}  // namespace tetopt::quality
