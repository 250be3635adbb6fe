// The named optimization criteria of hex-mesh smoothing, the hex
// counterpart of Criterion (quality/criterion.h), both served by
// HexVertexPatch (quality/hex_patch.h).
#pragma once

#include <string_view>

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

}  // namespace tetopt::quality
