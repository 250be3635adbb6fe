// What every tetopt operation must leave unchanged in a tet mesh, as
// Catch2 checks shared by the swapping, smoothing, limits and property
// tests, and the measures they compare.
#pragma once

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "mesh/core/tet_mesh.h"

namespace tetopt::test {

/// True when a and b are the same doubles bit for bit.
inline bool BitEqual(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), sizeof a) == 0;
}

/// The boundary triangles as sorted vertex triples with their tags, sorted.
inline std::vector<std::pair<std::array<Index, 3>, int>> BoundaryFaces(const TetMesh& m) {
  std::vector<std::pair<std::array<Index, 3>, int>> faces;
  for (Index b = 0; b < m.NumBoundaryFaces(); ++b) {
    const FaceRef f = m.Boundary(b).face;
    Triangle v = m.FaceVertices(FaceTet(f), FaceCorner(f));
    std::sort(v.begin(), v.end());
    faces.emplace_back(v, m.Boundary(b).tag);
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

/// The boundary area of each face tag.
inline std::map<int, double> BoundaryAreaByTag(const TetMesh& m) {
  std::map<int, double> area;
  for (Index b = 0; b < m.NumBoundaryFaces(); ++b) {
    const FaceRef f = m.Boundary(b).face;
    const Triangle v = m.FaceVertices(FaceTet(f), FaceCorner(f));
    area[m.Boundary(b).tag] += 0.5 * (m.Point(v[1]) - m.Point(v[0])).cross(m.Point(v[2]) - m.Point(v[0])).norm();
  }
  return area;
}

/// The volume of each region.
inline std::map<int, double> RegionVolumes(const TetMesh& m) {
  std::map<int, double> volume;
  for (Index t = 0; t < m.NumTetSlots(); ++t)
    if (m.IsLive(t)) volume[m.Region(t)] += m.TetVolume(t);
  return volume;
}

/// The guarantees of every swap and smoothing run: consistent adjacency, no
/// tet of zero or negative exact orientation, the same vertices, the same
/// total volume (to `volume_tolerance`, relative), the same boundary
/// vertices, each bit-identical.
inline void CheckMeshInvariants(const TetMesh& before, const TetMesh& after, double volume_tolerance = 1e-12) {
  CHECK(after.CheckConsistency().empty());
  CHECK(after.CountNonPositive() == 0);
  REQUIRE(after.NumVertices() == before.NumVertices());
  CHECK(after.Volume() == Approx(before.Volume()).epsilon(volume_tolerance));
  const std::vector<char> flags = before.BoundaryVertexFlags();
  CHECK(after.BoundaryVertexFlags() == flags);
  Index moved = 0;
  for (Index v = 0; v < before.NumVertices(); ++v) moved += flags[v] && !BitEqual(before.Point(v), after.Point(v));
  CHECK(moved == 0);
}

/// Each face tag's boundary area is the same to `tolerance` (relative).
inline void CheckBoundaryAreas(const TetMesh& before, const TetMesh& after, double tolerance = 1e-12) {
  const auto area_before = BoundaryAreaByTag(before), area_after = BoundaryAreaByTag(after);
  REQUIRE(area_after.size() == area_before.size());
  for (const auto& [tag, area] : area_before) {
    INFO("face tag " << tag);
    CHECK(area_after.at(tag) == Approx(area).epsilon(tolerance));
  }
}

/// Tets of `after` that an operation created (their vertex set is not a tet
/// of `before`, or one of their vertices moved) whose volume by
/// TetMesh::TetVolume, in plain doubles, is zero or negative. A solver that
/// reads the mesh sees those as inverted, whatever the exact predicates say.
inline Index CountCreatedNotPositiveInDoubles(const TetMesh& before, const TetMesh& after) {
  std::vector<Tet> old;
  for (Index t = 0; t < before.NumTetSlots(); ++t) {
    if (!before.IsLive(t)) continue;
    Tet v = before.TetVertices(t);
    std::sort(v.begin(), v.end());
    old.push_back(v);
  }
  std::sort(old.begin(), old.end());
  Index bad = 0;
  for (Index t = 0; t < after.NumTetSlots(); ++t) {
    if (!after.IsLive(t) || after.TetVolume(t) > 0.0) continue;
    Tet v = after.TetVertices(t);
    std::sort(v.begin(), v.end());
    bool moved = false;
    for (Index x : v) moved = moved || !BitEqual(before.Point(x), after.Point(x));
    if (moved || !std::binary_search(old.begin(), old.end(), v)) ++bad;
  }
  return bad;
}

}  // namespace tetopt::test
