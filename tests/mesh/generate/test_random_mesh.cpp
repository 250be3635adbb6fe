// The paper's random meshes: validity, size and quality near the reference
// figures, determinism.
#include <catch2/catch.hpp>

#include <cmath>

#include "mesh/measure/quality_report.h"
#include "mesh/generate/random_mesh.h"

using namespace tetopt;

namespace {

// Boundary area per cube side tag must be exactly the side's area.
void CheckBoundary(const TetMesh& m) {
  std::array<double, 7> area{};
  for (Index b = 0; b < m.NumBoundaryFaces(); ++b) {
    const BoundaryFace& bf = m.Boundary(b);
    const Triangle v = m.FaceVertices(FaceTet(bf.face), FaceCorner(bf.face));
    REQUIRE(bf.tag >= 1);
    REQUIRE(bf.tag <= 6);
    const int axis = (bf.tag - 1) / 2;
    const double value = (bf.tag - 1) % 2;
    for (Index x : v) REQUIRE(m.Point(x)[axis] == value);
    area[bf.tag] += 0.5 * (m.Point(v[1]) - m.Point(v[0])).cross(m.Point(v[2]) - m.Point(v[0])).norm();
  }
  for (int tag = 1; tag <= 6; ++tag) CHECK(area[tag] == Approx(1.0).epsilon(1e-12));
}

}  // namespace

TEST_CASE("rand1 is valid and near the reference figures") {
  RandomMeshSummary s;
  const TetMesh m = GenerateRandomMesh({}, &s);
  CHECK(s.termination == RandomMeshTermination::kReachedPointCount);
  CHECK(m.NumVertices() == 1086);
  CHECK(m.CheckConsistency().empty());
  CHECK(m.CountNonPositive() == 0);
  CHECK(m.Volume() == Approx(1.0).epsilon(1e-12));
  CheckBoundary(m);
  const QualityReport q = ComputeQualityReport(m);
  INFO("tets " << q.tets << " min " << q.min_dihedral << " pct<6 " << q.pct_below_6);
  CHECK(q.tets > 5000);
  CHECK(q.tets < 7200);
  CHECK(q.min_dihedral < 2.0);
  CHECK(q.pct_below_6 > 0.8);
  CHECK(q.pct_below_6 < 8.0);
  CHECK(s.inserted_on_face > 0);
  CHECK(s.inserted_on_edge > 0);
}

TEST_CASE("rand2 is valid, clustered, and near the reference figures") {
  RandomMeshOptions o;
  o.kind = RandomMeshKind::kRand2;
  const TetMesh m = GenerateRandomMesh(o);
  CHECK(m.NumVertices() == 5086);
  CHECK(m.CheckConsistency().empty());
  CHECK(m.CountNonPositive() == 0);
  CHECK(m.Volume() == Approx(1.0).epsilon(1e-12));
  CheckBoundary(m);
  const QualityReport q = ComputeQualityReport(m);
  INFO("tets " << q.tets << " pct<6 " << q.pct_below_6);
  CHECK(q.tets > 25000);
  CHECK(q.tets < 36000);
  CHECK(q.pct_below_6 > 1.5);
  CHECK(q.pct_below_6 < 10.0);
  // Clustered: most vertices lie within 0.3 of the centre.
  int inner = 0;
  for (Index v = 0; v < m.NumVertices(); ++v)
    inner += (m.Point(v) - Eigen::Vector3d(0.5, 0.5, 0.5)).norm() < 0.3;
  CHECK(inner > m.NumVertices() / 2);
}

TEST_CASE("the same seed gives the same mesh; another seed another") {
  RandomMeshOptions o;
  o.num_points = 400;
  o.seed = 7;
  const TetMesh a = GenerateRandomMesh(o);
  const TetMesh b = GenerateRandomMesh(o);
  o.seed = 8;
  const TetMesh c = GenerateRandomMesh(o);
  REQUIRE(a.NumVertices() == b.NumVertices());
  REQUIRE(a.NumTetSlots() == b.NumTetSlots());
  bool same = true;
  for (Index v = 0; v < a.NumVertices(); ++v) same = same && a.Point(v) == b.Point(v);
  for (Index t = 0; t < a.NumTetSlots(); ++t) same = same && a.TetVertices(t) == b.TetVertices(t);
  CHECK(same);
  bool differs = false;
  for (Index v = 8; v < std::min(a.NumVertices(), c.NumVertices()); ++v) differs = differs || a.Point(v) != c.Point(v);
  CHECK(differs);
}
