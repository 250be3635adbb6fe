// What every fuzz target does with one input (see scripts/fuzz.sh).
//
// The input goes through a reader and, if it parses, TetMesh::Build, the
// quality report, a writer and the same reader again. A tetopt::Error is
// the expected answer to a bad file. A finding is anything else: any other
// exception, a sanitizer report, a timeout, a NaN in the quality report, or
// a round trip that does not give back the same mesh. libFuzzer then stops
// and saves the input.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>
#include <vector>

#include "mesh/core/error.h"
#include "mesh/measure/quality_report.h"
#include "mesh/core/tet_mesh.h"

namespace tetopt::fuzz {

/// Stops the fuzzer: a broken guarantee, not a bad input.
[[noreturn]] inline void Finding(const char* what, const char* detail = "") {
  std::fprintf(stderr, "fuzz finding: %s %s\n", what, detail);
  std::abort();
}

/// (tet, region) pairs, sorted: writers may group tets by region.
inline std::vector<std::pair<Tet, int>> TetsWithRegions(const TetMesh& m) {
  std::vector<std::pair<Tet, int>> v;
  for (Index t = 0; t < m.NumTetSlots(); ++t)
    if (m.IsLive(t)) v.emplace_back(m.TetVertices(t), m.Region(t));
  std::sort(v.begin(), v.end());
  return v;
}

/// (sorted vertices, tag) of the boundary faces, then of the interfaces.
inline std::vector<std::pair<Triangle, int>> TaggedFaces(const TetMesh& m) {
  std::vector<std::pair<Triangle, int>> v;
  auto add = [&v](Triangle t, int tag) {
    std::sort(t.begin(), t.end());
    v.emplace_back(t, tag);
  };
  for (Index b = 0; b < m.NumBoundaryFaces(); ++b) {
    const FaceRef f = m.Boundary(b).face;
    add(m.FaceVertices(FaceTet(f), FaceCorner(f)), m.Boundary(b).tag);
  }
  std::sort(v.begin(), v.end());
  const std::size_t boundary = v.size();
  for (const TaggedTriangle& t : m.Interfaces()) add(t.v, t.tag);
  std::sort(v.begin() + static_cast<std::ptrdiff_t>(boundary), v.end());
  return v;
}

/// The first difference between a and b, or nullptr if b is a itself: the
/// same points (bit for bit, in order), the same tets with their regions and
/// the same tagged boundary faces and interfaces (in any order).
inline const char* MeshDifference(const TetMesh& a, const TetMesh& b) {
  if (a.NumVertices() != b.NumVertices()) return "vertex count";
  if (a.NumTets() != b.NumTets()) return "tet count";
  if (a.NumBoundaryFaces() != b.NumBoundaryFaces()) return "boundary face count";
  if (a.Interfaces().size() != b.Interfaces().size()) return "interface count";
  for (Index v = 0; v < a.NumVertices(); ++v)
    if (std::memcmp(a.Point(v).data(), b.Point(v).data(), 3 * sizeof(double)) != 0) return "points";
  if (TetsWithRegions(a) != TetsWithRegions(b)) return "tets or regions";
  if (TaggedFaces(a) != TaggedFaces(b)) return "boundary or interface tags";
  return nullptr;
}

/// No NaN anywhere in the report (infinite volume is allowed: it overflows).
inline bool ReportIsClean(const QualityReport& r) {
  const double values[] = {r.min_dihedral, r.max_dihedral, r.pct_below_6,  r.pct_below_12, r.pct_below_18,
                           r.pct_above_162, r.pct_above_168, r.pct_above_174, r.volume};
  for (double v : values)
    if (std::isnan(v)) return false;
  return r.min_dihedral >= 0.0 && r.max_dihedral <= 180.0;
}

/// One fuzz input. `parse(input)` returns MeshData and throws Error on a bad
/// file; `write(mesh)` returns something `parse` reads back.
template <typename Input, typename Parse, typename Write>
int FuzzReader(const Input& input, Parse parse, Write write) {
  TetMesh mesh;
  try {
    mesh = TetMesh::Build(parse(input));
  } catch (const Error&) {
    return 0;  // rejected with a message: the right answer to a bad file
  }
  if (const QualityReport report = ComputeQualityReport(mesh); !ReportIsClean(report))
    Finding("NaN or out-of-range angle in the quality report:", QualityReportJson(report, -1).c_str());
  const auto written = write(mesh);
  TetMesh again;
  try {
    again = TetMesh::Build(parse(written));
  } catch (const Error& e) {
    Finding("a written mesh does not read back:", e.what());
  }
  if (const char* what = MeshDifference(mesh, again)) Finding("the round trip through the writer changed the", what);
  return 0;
}

}  // namespace tetopt::fuzz
