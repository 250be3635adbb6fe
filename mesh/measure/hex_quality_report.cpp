#include "mesh/measure/hex_quality_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

#include "quality/hex_corner.h"

namespace tetopt {

double HexMinScaledJacobian(const HexMesh& mesh, Index h) {
  double values[8];
  quality::HexCornerScaledJacobians(mesh.HexPoints(h), values);
  return *std::min_element(values, values + 8);
}

HexQualityReport ComputeQualityReport(const HexMesh& mesh) {
  HexQualityReport r;
  r.vertices = mesh.NumVertices();
  r.hexes = mesh.NumHexes();
  r.boundary_quads = static_cast<Index>(mesh.BoundaryQuads().size());
  r.min_scaled_jacobian = std::numeric_limits<double>::infinity();
  r.max_scaled_jacobian = -std::numeric_limits<double>::infinity();
  std::int64_t below[3] = {0, 0, 0};
  constexpr int kBins = HexQualityReport::kBins;
  for (Index h = 0; h < mesh.NumHexes(); ++h) {
    const int bad = mesh.NonPositiveCorners(h);
    r.inverted_corners += bad;
    r.inverted += bad > 0;
    double values[8];
    quality::HexCornerScaledJacobians(mesh.HexPoints(h), values);
    for (double x : values) {
      r.min_scaled_jacobian = std::min(r.min_scaled_jacobian, x);
      r.max_scaled_jacobian = std::max(r.max_scaled_jacobian, x);
      below[0] += x < 0.2;
      below[1] += x < 0.5;
      below[2] += x < 0.8;
      const int bin = std::clamp(static_cast<int>(std::floor((x + 1.0) * (kBins / 2.0))), 0, kBins - 1);
      ++r.histogram[bin];
    }
  }
  if (r.hexes == 0) {
    r.min_scaled_jacobian = r.max_scaled_jacobian = 0.0;
    return r;
  }
  const double total = 8.0 * static_cast<double>(r.hexes);
  r.pct_below_0_2 = 100.0 * below[0] / total;
  r.pct_below_0_5 = 100.0 * below[1] / total;
  r.pct_below_0_8 = 100.0 * below[2] / total;
  return r;
}

std::string QualityReportJson(const HexQualityReport& r, int indent) {
  nlohmann::ordered_json j;
  j["element"] = "hex";
  j["vertices"] = r.vertices;
  j["hexes"] = r.hexes;
  j["inverted"] = r.inverted;
  j["inverted_corners"] = r.inverted_corners;
  j["min_scaled_jacobian"] = r.min_scaled_jacobian;
  j["max_scaled_jacobian"] = r.max_scaled_jacobian;
  j["pct_below_0_2"] = r.pct_below_0_2;
  j["pct_below_0_5"] = r.pct_below_0_5;
  j["pct_below_0_8"] = r.pct_below_0_8;
  j["boundary_quads"] = r.boundary_quads;
  j["histogram_range"] = {-1.0, 1.0};
  j["histogram"] = r.histogram;
  return j.dump(indent);
}

std::string HexQualityTableHeader() {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-22s %8s %8s %9s %9s %7s %7s %7s %8s", "case", "vertices", "hexes",
                "min sJ", "max sJ", "<0.2", "<0.5", "<0.8", "inverted");
  return buf;
}

std::string QualityTableRow(const std::string& label, const HexQualityReport& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-22s %8d %8d %9.4g %9.4g %7.3g %7.3g %7.3g %8d", label.c_str(), r.vertices,
                r.hexes, r.min_scaled_jacobian, r.max_scaled_jacobian, r.pct_below_0_2, r.pct_below_0_5,
                r.pct_below_0_8, r.inverted);
  return buf;
}

std::vector<double> MinScaledJacobianPerHex(const HexMesh& mesh) {
  std::vector<double> out(mesh.NumHexes());
  for (Index h = 0; h < mesh.NumHexes(); ++h) out[h] = HexMinScaledJacobian(mesh, h);
  return out;
}

}  // namespace tetopt
