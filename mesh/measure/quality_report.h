// The paper's mesh quality summary: extreme dihedral angles and the share of
// dihedral angles near 0 and 180 degrees, plus a one-degree histogram.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "mesh/core/tet_mesh.h"

namespace tetopt {

struct QualityReport {
  Index vertices = 0;
  Index tets = 0;
  Index inverted = 0;         ///< live tets with exact orientation <= 0
  Index boundary_faces = 0;
  double min_dihedral = 0.0;  ///< degrees, over all dihedral angles of all tets
  double max_dihedral = 0.0;  ///< degrees
  double pct_below_6 = 0.0;   ///< percent of all dihedral angles below 6 degrees
  double pct_below_12 = 0.0;
  double pct_below_18 = 0.0;
  double pct_above_162 = 0.0;  ///< percent of all dihedral angles above 162 degrees
  double pct_above_168 = 0.0;
  double pct_above_174 = 0.0;
  double volume = 0.0;        ///< sum of signed tet volumes
  /// Dihedral angle counts in one-degree bins: bin k holds [k, k+1) degrees,
  /// bin 179 also holds 180.
  std::array<std::int64_t, 180> histogram{};
};

/// Computes the report over the live tets of mesh, on up to `threads`
/// threads (mesh/core/parallel_for.h); the result does not depend on the count.
QualityReport ComputeQualityReport(const TetMesh& mesh, int threads = 1);

/// The report as one JSON object with the keys vertices, tets, inverted,
/// min_dihedral, max_dihedral, pct_below_6, pct_below_12, pct_below_18,
/// pct_above_162, pct_above_168, pct_above_174, volume, boundary_faces and
/// histogram (180 counts). Scripts depend on these keys.
std::string QualityReportJson(const QualityReport& report, int indent = 2);

/// The paper's table row header and one row (for terminals and Markdown).
std::string QualityTableHeader();
std::string QualityTableRow(const std::string& label, const QualityReport& report);

/// Per-tet minimum dihedral angle in degrees, in slot order of live tets
/// (for writing as cell data).
std::vector<double> MinDihedralPerTet(const TetMesh& mesh);

}  // namespace tetopt
