// LocatePoint: a point inside the mesh is found in a tet that contains it
// (exact Orient3d), from any start; a point outside ends at a boundary tet
// whose boundary face the point lies beyond; a step limit is honoured.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>

#include "mesh/core/predicates.h"
#include "mesh/generate/point_location.h"
#include "mesh/generate/random_mesh.h"

using namespace tetopt;
using Eigen::Vector3d;

namespace {

TetMesh Cube() {
  RandomMeshOptions o;
  o.kind = RandomMeshKind::kUniform;
  o.num_points = 300;
  o.seed = 5;
  return GenerateRandomMesh(o);
}

bool Contains(const TetMesh& m, Index t, const Vector3d& p) {
  const Tet& v = m.TetVertices(t);
  for (int f = 0; f < 4; ++f) {
    const int* c = kFaceCorners[f];
    if (Orient3d(m.Point(v[c[0]]), m.Point(v[c[1]]), m.Point(v[c[2]]), p) > 0) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("LocatePoint finds the tet of a point inside, from any start") {
  const TetMesh m = Cube();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<Index> any_tet(0, m.NumTetSlots() - 1);
  for (int k = 0; k < 200; ++k) {
    const Vector3d p(unit(random), unit(random), unit(random));
    const Index start = any_tet(random);
    Index tet = kNoIndex;
    std::uint64_t state = k;
    std::int64_t steps = 0;
    REQUIRE(LocatePoint(m, p, start, &tet, &state, &steps) == LocateResult::kInside);
    CHECK(Contains(m, tet, p));
    CHECK(steps >= 1);
  }
}

TEST_CASE("LocatePoint outside the mesh ends at a boundary face the point lies beyond") {
  const TetMesh m = Cube();
  int outside = 0;
  for (const Vector3d& p : {Vector3d(1.5, 0.5, 0.5), Vector3d(-0.25, 0.3, 0.6), Vector3d(0.5, 0.5, 2.0),
                            Vector3d(-1, -1, -1), Vector3d(0.5, 1.0 + 1e-12, 0.5)}) {
    INFO(p.transpose());
    for (Index start : {Index{0}, m.NumTetSlots() / 2, m.NumTetSlots() - 1}) {
      Index tet = kNoIndex;
      std::uint64_t state = 1;
      REQUIRE(LocatePoint(m, p, start, &tet, &state) == LocateResult::kOutside);
      REQUIRE(tet != kNoIndex);
      CHECK_FALSE(Contains(m, tet, p));
      // The walk left through a boundary face of `tet` that p lies beyond.
      const Tet& v = m.TetVertices(tet);
      bool beyond_boundary = false;
      for (int f = 0; f < 4; ++f) {
        const int* c = kFaceCorners[f];
        beyond_boundary |= m.IsBoundaryFace(tet, f) &&
                           Orient3d(m.Point(v[c[0]]), m.Point(v[c[1]]), m.Point(v[c[2]]), p) > 0;
      }
      CHECK(beyond_boundary);
      ++outside;
    }
  }
  CHECK(outside == 15);
}

TEST_CASE("LocatePoint stops at its step limit") {
  const TetMesh m = Cube();
  Index tet = kNoIndex;
  std::uint64_t state = 3;
  std::int64_t steps = 0;
  LocateOptions one;
  one.max_steps = 1;
  const Vector3d far(0.99, 0.99, 0.99);
  REQUIRE_FALSE(Contains(m, 0, far));
  CHECK(LocatePoint(m, far, 0, &tet, &state, &steps, one) == LocateResult::kWalkTooLong);
  CHECK(steps == 1);
}
