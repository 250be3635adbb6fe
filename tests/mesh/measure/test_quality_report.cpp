// The quality report against known answers and an independent computation.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "mesh/measure/quality_report.h"
#include "mesh/generate/random_mesh.h"

using namespace tetopt;

namespace {

// Independent dihedral angles: from the angle between the two faces'
// in-plane perpendiculars to the edge, by acos (a different formula from
// the library's normals-and-atan2).
std::array<double, 6> IndependentAngles(const std::array<Eigen::Vector3d, 4>& p) {
  std::array<double, 6> out{};
  const int pairs[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (int e = 0; e < 6; ++e) {
    const int i = pairs[e][0], j = pairs[e][1];
    int k = -1, l = -1;
    for (int c = 0; c < 4; ++c)
      if (c != i && c != j) (k < 0 ? k : l) = c;
    const Eigen::Vector3d d = (p[j] - p[i]).normalized();
    Eigen::Vector3d u = p[k] - p[i];
    Eigen::Vector3d w = p[l] - p[i];
    u -= u.dot(d) * d;
    w -= w.dot(d) * d;
    out[e] = std::acos(std::clamp(u.normalized().dot(w.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
  }
  return out;
}

}  // namespace

TEST_CASE("regular and right-corner tets give the known angles") {
  MeshData d;
  d.points = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  d.tets = {{0, 1, 2, 3}};
  const QualityReport r = ComputeQualityReport(TetMesh::Build(d));
  CHECK(r.min_dihedral == Approx(70.5287793655).epsilon(1e-9));
  CHECK(r.max_dihedral == Approx(70.5287793655).epsilon(1e-9));
  CHECK(r.histogram[70] == 6);
  MeshData c;
  c.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  c.tets = {{0, 1, 2, 3}};
  const QualityReport rc = ComputeQualityReport(TetMesh::Build(c));
  CHECK(rc.min_dihedral == Approx(54.7356103172).epsilon(1e-9));
  CHECK(rc.max_dihedral == Approx(90.0).epsilon(1e-12));
  CHECK(rc.histogram[54] == 3);
  CHECK(rc.histogram[89] + rc.histogram[90] == 3);
  CHECK(rc.volume == Approx(1.0 / 6.0));
}

TEST_CASE("report on rand1 agrees with an independent computation") {
  const TetMesh m = GenerateRandomMesh({});
  const QualityReport r = ComputeQualityReport(m);
  double mn = 180, mx = 0;
  std::int64_t below6 = 0, below18 = 0, above162 = 0, above174 = 0, n = 0;
  for (Index t = 0; t < m.NumTetSlots(); ++t) {
    if (!m.IsLive(t)) continue;
    for (double a : IndependentAngles(m.TetPoints(t))) {
      mn = std::min(mn, a);
      mx = std::max(mx, a);
      below6 += a < 6;
      below18 += a < 18;
      above162 += a > 162;
      above174 += a > 174;
      ++n;
    }
  }
  CHECK(r.tets * 6 == n);
  CHECK(r.min_dihedral == Approx(mn).margin(1e-6));
  CHECK(r.max_dihedral == Approx(mx).margin(1e-6));
  // Angles within rounding of a threshold may fall either side: allow one.
  CHECK(std::abs(r.pct_below_6 - 100.0 * below6 / n) <= 100.0 / n + 1e-12);
  CHECK(std::abs(r.pct_below_18 - 100.0 * below18 / n) <= 100.0 / n + 1e-12);
  CHECK(std::abs(r.pct_above_162 - 100.0 * above162 / n) <= 100.0 / n + 1e-12);
  CHECK(std::abs(r.pct_above_174 - 100.0 * above174 / n) <= 100.0 / n + 1e-12);
  std::int64_t total = 0;
  for (auto c : r.histogram) total += c;
  CHECK(total == n);
  CHECK(r.inverted == 0);
}

TEST_CASE("JSON report has exactly the documented keys") {
  const QualityReport r = ComputeQualityReport(TetMesh::Build(UnitCubeData()));
  const auto j = nlohmann::json::parse(QualityReportJson(r));
  std::set<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.insert(it.key());
  const std::set<std::string> expected{"vertices",      "tets",          "inverted",      "min_dihedral",
                                       "max_dihedral",  "pct_below_6",   "pct_below_12",  "pct_below_18",
                                       "pct_above_162", "pct_above_168", "pct_above_174", "volume",
                                       "boundary_faces", "histogram"};
  CHECK(keys == expected);
  CHECK(j["histogram"].size() == 180);
  CHECK(j["tets"] == 6);
  CHECK(j["boundary_faces"] == 12);
}
