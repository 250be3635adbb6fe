// The named optimization criteria of hex-mesh smoothing, the hex
// counterpart of Criterion (quality/criterion.h). There is one:
// maxmin-scaled-jacobian, served by HexVertexPatch (quality/hex_patch.h).
#pragma once

#include <string_view>

namespace tetopt::quality {

enum class HexCriterion {
  kMaxMinScaledJacobian,  ///< maximize the smallest corner scaled Jacobian
};

/// The CLI name: "maxmin-scaled-jacobian".
constexpr const char* ToString(HexCriterion criterion) {
  switch (criterion) {
    case HexCriterion::kMaxMinScaledJacobian: return "maxmin-scaled-jacobian";
  }
  return "unknown";
}

/// Parses a name written by ToString. Returns false (and leaves *criterion
/// unchanged) for anything else.
constexpr bool FromString(std::string_view name, HexCriterion* criterion) {
  if (name == ToString(HexCriterion::kMaxMinScaledJacobian)) {
    *criterion = HexCriterion::kMaxMinScaledJacobian;
    return true;
  }
  return false;
}

}  // namespace tetopt::quality
