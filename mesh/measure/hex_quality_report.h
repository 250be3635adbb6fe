// Quality summary of a hex mesh: the corner scaled Jacobians
// (quality/hex_corner.h) of every hex, their extremes, the share of poor
// corners, the inverted hexes, and a histogram.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/core/hex_mesh.h"

namespace tetopt {

struct HexQualityReport {
  /// Histogram bins over [-1, 1]: bin k holds [-1 + k w, -1 + (k + 1) w)
  /// with w = 2 / kBins; the last bin also holds 1.
  static constexpr int kBins = 100;

  Index vertices = 0;
  Index hexes = 0;
  Index boundary_quads = 0;
  /// Hexes with at least one corner Jacobian <= 0 (exact predicate).
  Index inverted = 0;
  /// Corners with a Jacobian <= 0, over all hexes.
  std::int64_t inverted_corners = 0;
  double min_scaled_jacobian = 0.0;  ///< over all 8 corners of all hexes (unitless, 1 best)
  double max_scaled_jacobian = 0.0;
  double pct_below_0_2 = 0.0;  ///< percent of all corners with scaled Jacobian below 0.2
  double pct_below_0_5 = 0.0;
  double pct_below_0_8 = 0.0;
  std::array<std::int64_t, kBins> histogram{};
};

/// Computes the report over all hexes of mesh.
HexQualityReport ComputeQualityReport(const HexMesh& mesh);

/// The report as one JSON object with the keys element ("hex"), vertices,
/// hexes, inverted, inverted_corners, min_scaled_jacobian,
/// max_scaled_jacobian, pct_below_0_2, pct_below_0_5, pct_below_0_8,
/// boundary_quads, histogram_range ([-1, 1]) and histogram (kBins counts).
std::string QualityReportJson(const HexQualityReport& report, int indent = 2);

/// A table header and one row (for terminals and Markdown).
std::string HexQualityTableHeader();
std::string QualityTableRow(const std::string& label, const HexQualityReport& report);

/// Per-hex minimum corner scaled Jacobian, in hex order (for cell data).
std::vector<double> MinScaledJacobianPerHex(const HexMesh& mesh);

/// The smallest corner scaled Jacobian of hex h.
double HexMinScaledJacobian(const HexMesh& mesh, Index h);

}  // namespace tetopt
