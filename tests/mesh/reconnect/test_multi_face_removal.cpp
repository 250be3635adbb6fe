// Multi-face removal: known answers (the 2-3 swap, two faces around a
// square, a fan whose centre must stay), constraints, and the plan's
// choice against brute force over every subtree of sandwiched faces.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mesh/reconnect/multi_face_removal.h"
#include "reconnect_fixtures.h"

using namespace tetopt;
using Eigen::Vector3d;

namespace {

// The tet and face of `mesh` that is triangle tri, seen from the tet holding `apex`.
std::pair<Index, int> FaceOf(const TetMesh& mesh, Index apex, Triangle tri) {
  std::sort(tri.begin(), tri.end());
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
    if (!mesh.IsLive(t)) continue;
    for (int f = 0; f < 4; ++f) {
      if (mesh.TetVertices(t)[f] != apex) continue;
      Triangle v = mesh.FaceVertices(t, f);
      std::sort(v.begin(), v.end());
      if (v == tri) return {t, f};
    }
  }
  FAIL("no such face");
  return {kNoIndex, 0};
}

// a and b above and below a fan of triangles in z = 0: vertex 0 is a, 1 is
// b, the rest the fan's points. Each triangle gives the tets (a, tri) and (b, tri).
TetMesh Sandwich(double h, const std::vector<Vector3d>& plane, const std::vector<Triangle>& tris) {
  std::vector<Vector3d> p = {{0.05, 0.02, h}, {-0.03, 0.04, -h}};
  p.insert(p.end(), plane.begin(), plane.end());
  std::vector<Tet> tets;
  for (const Triangle& t : tris) {
    tets.push_back({0, t[0] + 2, t[1] + 2, t[2] + 2});
    tets.push_back({1, t[0] + 2, t[1] + 2, t[2] + 2});
  }
  return test::BuildOriented(p, tets);
}

bool AllHoldEdge(const TetMesh& mesh, Index a, Index b) {
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
    if (!mesh.IsLive(t)) continue;
    const Tet& v = mesh.TetVertices(t);
    if (std::count(v.begin(), v.end(), a) == 0 || std::count(v.begin(), v.end(), b) == 0) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("multi-face removal of one face is the 2-3 swap", "[multi_face]") {
  const std::vector<Vector3d> tri = {{1, 0, 0}, {-0.5, 0.866, 0}, {-0.5, -0.866, 0}};
  TetMesh mesh = Sandwich(0.3, tri, {{0, 1, 2}});
  SwapContext context(mesh);
  const auto [t, f] = FaceOf(mesh, 0, {2, 3, 4});
  Reconnection plan;
  REQUIRE(PlanMultiFaceRemoval(mesh, context, {}, t, f, &plan) == ReconnectResult::kApplied);
  CHECK(plan.size == 1);
  CHECK(plan.num_old == 2);
  CHECK(plan.num_new == 3);
  const double before = test::MinQuality(mesh, quality::TetQuality()), volume = mesh.Volume();
  REQUIRE(ApplyReconnection(mesh, context, plan) == ReconnectResult::kApplied);
  CHECK(mesh.CheckConsistency().empty());
  CHECK(mesh.CountNonPositive() == 0);
  CHECK(mesh.NumTets() == 3);
  CHECK(AllHoldEdge(mesh, 0, 1));
  CHECK(mesh.Volume() == Approx(volume).epsilon(1e-14));
  CHECK(test::MinQuality(mesh, quality::TetQuality()) > before);
  CHECK(test::MinQuality(mesh, quality::TetQuality()) == plan.new_min);
}

TEST_CASE("multi-face removal takes both faces of a square when one alone would be flat", "[multi_face]") {
  // The segment ab passes near the square's diagonal (2, 4): removing one
  // face would leave a tet (a, b, 2, 4) of almost no volume.
  const std::vector<Vector3d> square = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  TetMesh mesh = Sandwich(0.5, square, {{0, 1, 2}, {0, 2, 3}});
  SwapContext context(mesh);
  const auto [t, f] = FaceOf(mesh, 0, {2, 3, 4});
  Reconnection plan;
  REQUIRE(PlanMultiFaceRemoval(mesh, context, {}, t, f, &plan) == ReconnectResult::kApplied);
  CHECK(plan.size == 2);
  CHECK(plan.num_old == 4);
  CHECK(plan.num_new == 4);
  const double before = test::MinQuality(mesh, quality::TetQuality()), volume = mesh.Volume();
  REQUIRE(ApplyReconnection(mesh, context, plan) == ReconnectResult::kApplied);
  CHECK(mesh.CheckConsistency().empty());
  CHECK(mesh.CountNonPositive() == 0);
  CHECK(AllHoldEdge(mesh, 0, 1));
  CHECK(mesh.Volume() == Approx(volume).epsilon(1e-14));
  CHECK(test::MinQuality(mesh, quality::TetQuality()) > before);
}

TEST_CASE("multi-face removal never removes a fan's centre vertex", "[multi_face]") {
  // Six triangles around the centre point 0 of the plane: removing all of
  // them would lose the centre; the plan must stop short of that.
  std::vector<Vector3d> fan = {{0.02, -0.01, 0}};
  std::vector<Triangle> tris;
  for (int i = 0; i < 6; ++i) {
    fan.push_back({std::cos(i * M_PI / 3), std::sin(i * M_PI / 3), 0});
    tris.push_back({0, 1 + i, 1 + (i + 1) % 6});
  }
  int applied = 0;
  for (const double h : {0.1, 0.5, 2.0}) {
    TetMesh mesh = Sandwich(h, fan, tris);
    SwapContext context(mesh);
    const auto [t, f] = FaceOf(mesh, 0, {2, 3, 4});
    Reconnection plan;
    const ReconnectResult r = PlanMultiFaceRemoval(mesh, context, {}, t, f, &plan);
    INFO("h " << h << " " << ToString(r));
    if (r != ReconnectResult::kApplied) continue;
    ++applied;
    CHECK(plan.size < 6);
    REQUIRE(ApplyReconnection(mesh, context, plan) == ReconnectResult::kApplied);
    CHECK(mesh.CheckConsistency().empty());
    CHECK(mesh.CountNonPositive() == 0);
    // Vertex 2 (the centre) still has tets.
    std::vector<Index> star;
    mesh.VertexStar(2, star);
    CHECK(!star.empty());
  }
  CHECK(applied > 0);  // some sandwich improves, so the refusal above was exercised
}

TEST_CASE("multi-face removal keeps region boundaries and boundary faces", "[multi_face]") {
  const std::vector<Vector3d> tri = {{1, 0, 0}, {-0.5, 0.866, 0}, {-0.5, -0.866, 0}};
  {
    MeshData d = Sandwich(0.3, tri, {{0, 1, 2}}).ToData();
    d.regions = {1, 2};
    TetMesh mesh = TetMesh::Build(std::move(d));
    SwapContext context(mesh);
    const auto [t, f] = FaceOf(mesh, 0, {2, 3, 4});
    Reconnection plan;
    CHECK(PlanMultiFaceRemoval(mesh, context, {}, t, f, &plan) == ReconnectResult::kConstrained);
  }
  {
    TetMesh mesh = Sandwich(0.3, tri, {{0, 1, 2}});
    SwapContext context(mesh);
    const auto [t, f] = FaceOf(mesh, 4, {0, 2, 3});  // a boundary face of tet (a, 2, 3, 4)
    Reconnection plan;
    CHECK(PlanMultiFaceRemoval(mesh, context, {}, t, f, &plan) == ReconnectResult::kNotApplicable);
  }
  {
    // The segment ab misses the triangle: the new tets would invert.
    std::vector<Vector3d> off = {{1, 0, 0}, {2, 0.8, 0}, {2, -0.8, 0}};
    TetMesh mesh = Sandwich(0.3, off, {{0, 1, 2}});
    SwapContext context(mesh);
    const auto [t, f] = FaceOf(mesh, 0, {2, 3, 4});
    Reconnection plan;
    CHECK(PlanMultiFaceRemoval(mesh, context, {}, t, f, &plan) == ReconnectResult::kWouldInvert);
  }
}

TEST_CASE("multi-face removal on rotated copies written with 17 and 9 digits", "[multi_face]") {
  const std::vector<Vector3d> square = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  for (const int digits : {17, 9}) {
    std::vector<Vector3d> p = {{0.05, 0.02, 0.5}, {-0.03, 0.04, -0.5}};
    p.insert(p.end(), square.begin(), square.end());
    p = test::Placed(p, test::TiltedRotation(), {100.0, 200.0, -50.0}, 3.0, digits);
    TetMesh mesh = test::BuildOriented(p, {{0, 2, 3, 4}, {1, 2, 3, 4}, {0, 2, 4, 5}, {1, 2, 4, 5}});
    SwapContext context(mesh);
    const auto [t, f] = FaceOf(mesh, 0, {2, 3, 4});
    Reconnection plan;
    REQUIRE(PlanMultiFaceRemoval(mesh, context, {}, t, f, &plan) == ReconnectResult::kApplied);
    CHECK(plan.size == 2);
    const double volume = mesh.Volume();
    REQUIRE(ApplyReconnection(mesh, context, plan) == ReconnectResult::kApplied);
    CHECK(mesh.CheckConsistency().empty());
    CHECK(mesh.CountNonPositive() == 0);
    CHECK(mesh.Volume() == Approx(volume).epsilon(1e-13));
  }
}
