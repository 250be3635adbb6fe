// The mesh core: building, validation errors, local replacement, incidence.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/core/cavity.h"
#include "mesh/core/error.h"
#include "mesh/core/predicates.h"
#include "mesh/core/spatial_order.h"
#include "mesh/generate/random_mesh.h"
#include "mesh/core/tet_mesh.h"
#include "placement.h"

using namespace tetopt;

namespace {

std::string BuildError(MeshData d) {
  try {
    TetMesh::Build(std::move(d));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("unit cube builds with tagged boundary and consistent adjacency") {
  BuildReport rep;
  const TetMesh m = TetMesh::Build(UnitCubeData(), &rep);
  CHECK(m.NumVertices() == 8);
  CHECK(m.NumTets() == 6);
  CHECK(m.NumBoundaryFaces() == 12);
  CHECK_FALSE(rep.flipped_all);
  CHECK(rep.untagged_boundary_faces == 0);
  CHECK(m.CheckConsistency().empty());
  CHECK(m.CountNonPositive() == 0);
  CHECK(m.Volume() == Approx(1.0).epsilon(1e-15));
  std::array<int, 7> per_tag{};
  for (Index b = 0; b < m.NumBoundaryFaces(); ++b) {
    const int tag = m.Boundary(b).tag;
    REQUIRE(tag >= 1);
    REQUIRE(tag <= 6);
    ++per_tag[tag];
  }
  for (int tag = 1; tag <= 6; ++tag) CHECK(per_tag[tag] == 2);
  const auto flags = m.BoundaryVertexFlags();
  CHECK(std::count(flags.begin(), flags.end(), 1) == 8);
}

TEST_CASE("all-negative input is flipped once and reported") {
  MeshData d = UnitCubeData();
  for (Tet& t : d.tets) std::swap(t[0], t[1]);
  BuildReport rep;
  const TetMesh m = TetMesh::Build(d, &rep);
  CHECK(rep.flipped_all);
  CHECK(m.CountNonPositive() == 0);
  CHECK(m.Volume() == Approx(1.0));
}

TEST_CASE("invalid raw meshes are rejected with a message naming the element") {
  SECTION("empty") { CHECK_THAT(BuildError(MeshData{}), Catch::Contains("empty mesh")); }
  SECTION("mixed orientation") {
    MeshData d = UnitCubeData();
    std::swap(d.tets[3][0], d.tets[3][1]);
    CHECK_THAT(BuildError(d), Catch::Contains("mixed orientation: tet 3"));
  }
  SECTION("flat tet") {
    MeshData d = UnitCubeData();
    d.points.emplace_back(0.5, 0.5, 0.0);
    d.tets.push_back({0, 1, 3, 8});
    d.regions.push_back(1);
    CHECK_THAT(BuildError(d), Catch::Contains("tet 6") && Catch::Contains("flat"));
  }
  SECTION("duplicate") {
    MeshData d = UnitCubeData();
    d.tets.push_back(d.tets[2]);
    d.regions.push_back(1);
    CHECK_THAT(BuildError(d), Catch::Contains("duplicates"));
  }
  SECTION("out of range") {
    MeshData d = UnitCubeData();
    d.tets[4][2] = 99;
    CHECK_THAT(BuildError(d), Catch::Contains("tet 4") && Catch::Contains("out of range"));
  }
  SECTION("repeated vertex") {
    MeshData d = UnitCubeData();
    d.tets[1][3] = d.tets[1][0];
    CHECK_THAT(BuildError(d), Catch::Contains("tet 1") && Catch::Contains("repeats"));
  }
  SECTION("non-finite coordinate") {
    MeshData d = UnitCubeData();
    d.points[5].y() = std::numeric_limits<double>::quiet_NaN();
    CHECK_THAT(BuildError(d), Catch::Contains("vertex 5") && Catch::Contains("non-finite"));
  }
  SECTION("face shared by three tets") {
    MeshData d;
    d.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}, {0.3, 0.3, 2}};
    d.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}, {0, 1, 2, 5}};
    CHECK_THAT(BuildError(d), Catch::Contains("overlap") || Catch::Contains("non-manifold"));
  }
  SECTION("stray triangle") {
    MeshData d = UnitCubeData();
    d.triangles.push_back({{0, 1, 6}, 9});
    CHECK_THAT(BuildError(d), Catch::Contains("not a face"));
  }
}

TEST_CASE("interior tagged triangles are kept as interfaces") {
  MeshData d = UnitCubeData();
  // The two tets sharing a face: find any interior face.
  const TetMesh probe = TetMesh::Build(d);
  Triangle inner{};
  bool found = false;
  for (Index t = 0; t < probe.NumTetSlots() && !found; ++t)
    for (int f = 0; f < 4 && !found; ++f)
      if (!probe.IsBoundaryFace(t, f)) {
        inner = probe.FaceVertices(t, f);
        found = true;
      }
  REQUIRE(found);
  d.triangles.push_back({inner, 42});
  BuildReport rep;
  const TetMesh m = TetMesh::Build(d, &rep);
  CHECK(rep.interface_triangles == 1);
  REQUIRE(m.Interfaces().size() == 1);
  CHECK(m.Interfaces()[0].tag == 42);
}

TEST_CASE("ReplaceTets splits a boundary tet and keeps tags, volume and consistency") {
  TetMesh m = TetMesh::Build(UnitCubeData());
  // Split tet 0 at its centroid (1 -> 4).
  const auto p = m.TetPoints(0);
  const Eigen::Vector3d c = 0.25 * (p[0] + p[1] + p[2] + p[3]);
  const Index q = m.AddVertex(c);
  const Tet old = m.TetVertices(0);
  std::vector<Tet> nt;
  for (int k = 0; k < 4; ++k) {
    Tet t = old;
    t[k] = q;
    nt.push_back(t);
  }
  const std::vector<int> regions(4, m.Region(0));
  const Index old_ids[] = {0};
  REQUIRE(ReplaceTets(m, old_ids, nt, regions) == ReplaceResult::kApplied);
  CHECK(m.NumTets() == 9);
  CHECK(m.NumBoundaryFaces() == 12);
  CHECK(m.CheckConsistency().empty());
  CHECK(m.CountNonPositive() == 0);
  CHECK(m.Volume() == Approx(1.0));
  m.Compact();
  CHECK(m.CheckConsistency().empty());
  std::vector<Index> star;
  m.VertexStar(q, star);
  CHECK(star.size() == 4);
}

TEST_CASE("ReplaceTets refuses a set of tets that does not fill the cavity") {
  TetMesh m = TetMesh::Build(UnitCubeData());
  const Tet old = m.TetVertices(0);
  const Tet wrong{old[0], old[1], old[2], m.TetVertices(1)[0] == old[3] ? m.TetVertices(1)[1] : m.TetVertices(1)[0]};
  const std::vector<Tet> nt{wrong};
  const std::vector<int> regions{1};
  const Index old_ids[] = {0};
  const std::string before = m.CheckConsistency();
  CHECK(ReplaceTets(m, old_ids, nt, regions) == ReplaceResult::kNotConforming);
  CHECK(m.NumTets() == 6);
  CHECK(m.CheckConsistency() == before);
}

TEST_CASE("vertex star walk agrees with the CSR incidence") {
  RandomMeshOptions o;
  o.num_points = 300;
  const TetMesh m = GenerateRandomMesh(o);
  const VertexIncidence inc = BuildIncidence(m);
  std::vector<Index> star;
  for (Index v = 0; v < m.NumVertices(); ++v) {
    m.VertexStar(v, star);
    std::vector<Index> csr(inc.Of(v).begin(), inc.Of(v).end());
    std::sort(star.begin(), star.end());
    std::sort(csr.begin(), csr.end());
    REQUIRE(star == csr);
  }
}

TEST_CASE("edge star walk finds exactly the tets containing the edge, in rotation order") {
  RandomMeshOptions o;
  o.num_points = 300;
  const TetMesh m = GenerateRandomMesh(o);
  std::vector<Index> ring, star;
  const auto boundary = m.BoundaryVertexFlags();
  int closed = 0, open = 0;
  for (Index t = 0; t < m.NumTetSlots(); ++t) {
    for (const auto& e : kEdgeCorners) {
      const Index a = m.TetVertices(t)[e[0]], b = m.TetVertices(t)[e[1]];
      const bool is_closed = m.EdgeStar(t, a, b, ring);
      (is_closed ? closed : open)++;
      m.VertexStar(a, star);
      std::vector<Index> expected;
      for (Index u : star) {
        const Tet& uv = m.TetVertices(u);
        if (std::find(uv.begin(), uv.end(), b) != uv.end()) expected.push_back(u);
      }
      std::vector<Index> sorted = ring;
      std::sort(sorted.begin(), sorted.end());
      std::sort(expected.begin(), expected.end());
      REQUIRE(sorted == expected);
      // Consecutive tets share a face.
      for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
        bool adjacent = false;
        for (int f = 0; f < 4; ++f)
          adjacent = adjacent || (!m.IsBoundaryFace(ring[i], f) && FaceTet(m.Neighbor(ring[i], f)) == ring[i + 1]);
        REQUIRE(adjacent);
      }
      if (!is_closed) REQUIRE((boundary[a] && boundary[b]));
    }
  }
  CHECK(closed > 0);
  CHECK(open > 0);
}

namespace {

// The live tets as sorted vertex quadruples with their regions, and the
// boundary faces as sorted triangles with their tags: what a renumbering of
// the tets must keep.
struct MeshContent {
  std::vector<std::pair<Tet, int>> tets;
  std::vector<std::pair<Triangle, int>> boundary;
  bool operator==(const MeshContent&) const = default;
};

MeshContent ContentOf(const TetMesh& m) {
  MeshContent c;
  for (Index t = 0; t < m.NumTetSlots(); ++t) {
    if (!m.IsLive(t)) continue;
    Tet v = m.TetVertices(t);
    std::sort(v.begin(), v.end());
    c.tets.emplace_back(v, m.Region(t));
  }
  for (Index b = 0; b < m.NumBoundaryFaces(); ++b) {
    const FaceRef f = m.Boundary(b).face;
    Triangle tri = m.FaceVertices(FaceTet(f), FaceCorner(f));
    std::sort(tri.begin(), tri.end());
    c.boundary.emplace_back(tri, m.Boundary(b).tag);
  }
  std::sort(c.tets.begin(), c.tets.end());
  std::sort(c.boundary.begin(), c.boundary.end());
  return c;
}

// Mean distance in slots between face neighbours: how far apart in memory
// the tets that a walk visits one after the other are.
double MeanNeighbourSlotDistance(const TetMesh& m) {
  double sum = 0.0;
  std::int64_t count = 0;
  for (Index t = 0; t < m.NumTetSlots(); ++t) {
    if (!m.IsLive(t)) continue;
    for (int f = 0; f < 4; ++f) {
      if (m.IsBoundaryFace(t, f)) continue;
      sum += std::abs(static_cast<double>(FaceTet(m.Neighbor(t, f)) - t));
      ++count;
    }
  }
  return sum / static_cast<double>(count);
}

}  // namespace

TEST_CASE("Morton keys interleave the coordinates' bits, x first", "[spatial]") {
  CHECK(MortonKey({0.0, 0.0, 0.0}) == 0);
  CHECK(MortonKey({1.0, 1.0, 1.0}) == (std::uint64_t{1} << 63) - 1);
  std::uint64_t x_only = 0;
  for (int bit = 0; bit < 21; ++bit) x_only |= std::uint64_t{4} << (3 * bit);
  CHECK(MortonKey({1.0, 0.0, 0.0}) == x_only);
  CHECK(MortonKey({0.0, 1.0, 0.0}) == x_only >> 1);
  CHECK(MortonKey({0.0, 0.0, 1.0}) == x_only >> 2);
  CHECK(MortonKey({-3.0, 0.0, 7.0}) == MortonKey({0.0, 0.0, 1.0}));  // clamped
  // The first octant split is on x: every point with x >= 1/2 comes later.
  CHECK(MortonKey({0.49, 0.99, 0.99}) < MortonKey({0.51, 0.0, 0.0}));
}

TEST_CASE("ReorderTets in Morton order keeps the mesh and brings neighbours together", "[spatial]") {
  RandomMeshOptions o;
  o.num_points = 2000;
  TetMesh m = GenerateRandomMesh(o);
  // Dead slots too, which the renumbering drops: a 2-3 flip of a convex
  // pair and the 3-2 flip back leave one.
  bool flipped = false;
  for (Index t = 0; t < m.NumTetSlots() && !flipped; ++t) {
    for (int f = 0; f < 4 && !flipped; ++f) {
      if (m.IsBoundaryFace(t, f)) continue;
      const Index n = FaceTet(m.Neighbor(t, f));
      const Tet tv = m.TetVertices(t), nv = m.TetVertices(n);
      const Index p = tv[f], r = nv[FaceCorner(m.Neighbor(t, f))];
      const Triangle face = m.FaceVertices(t, f);
      std::vector<Tet> three;
      for (int k = 0; k < 3; ++k) three.push_back({p, r, face[k], face[(k + 1) % 3]});
      const auto positive = [&](const Tet& x) {
        return Orient3d(m.Point(x[0]), m.Point(x[1]), m.Point(x[2]), m.Point(x[3])) > 0;
      };
      if (!std::all_of(three.begin(), three.end(), positive)) continue;
      const Index pair[] = {t, n};
      const int region = m.Region(t);
      std::array<Index, 3> made;
      REQUIRE(ReplaceTets(m, pair, three, std::vector<int>(3, region), made.data()) == ReplaceResult::kApplied);
      REQUIRE(ReplaceTets(m, made, std::vector<Tet>{tv, nv}, std::vector<int>(2, region)) ==
              ReplaceResult::kApplied);
      flipped = true;
    }
  }
  REQUIRE(flipped);
  REQUIRE(m.CheckConsistency().empty());
  REQUIRE(m.NumTets() < m.NumTetSlots());
  const MeshContent before = ContentOf(m);
  const double spread_before = MeanNeighbourSlotDistance(m);
  const Index tets = m.NumTets();

  const std::vector<Index> order = SpatialTetOrder(m);
  REQUIRE(static_cast<Index>(order.size()) == tets);
  m.ReorderTets(order);
  CHECK(m.NumTetSlots() == tets);
  CHECK(m.NumTets() == tets);
  CHECK(m.CheckConsistency().empty());
  CHECK(m.CountNonPositive() == 0);
  CHECK(ContentOf(m) == before);
  for (Index w = 0; w < m.NumVertices(); ++w) {
    const Index t = m.VertexTet(w);
    REQUIRE(t != kNoIndex);
    const Tet& tv = m.TetVertices(t);
    CHECK(std::find(tv.begin(), tv.end(), w) != tv.end());
  }
  // In Morton order the slots follow space: face neighbours are near in
  // memory. The generator's insertion order scatters them.
  const double spread_after = MeanNeighbourSlotDistance(m);
  INFO("mean neighbour distance in slots: " << spread_before << " -> " << spread_after);
  CHECK(spread_after < 0.25 * spread_before);
  // A second sort finds the order already made.
  const std::vector<Index> again = SpatialTetOrder(m);
  for (Index i = 0; i < tets; ++i) CHECK(again[i] == i);
}

TEST_CASE("ReorderTets refuses an order that is not a list of the live slots", "[spatial]") {
  TetMesh m = TetMesh::Build(UnitCubeData());
  const std::string before = m.CheckConsistency();
  const auto refused = [&](std::vector<Index> order) {
    try {
      m.ReorderTets(order);
    } catch (const Error& e) {
      return std::string(e.what()).find("ReorderTets") != std::string::npos;
    }
    return false;
  };
  CHECK(refused({0, 1, 2, 3, 4}));         // too short
  CHECK(refused({0, 1, 2, 3, 4, 4}));      // a slot twice
  CHECK(refused({0, 1, 2, 3, 4, 6}));      // out of range
  CHECK(refused({0, 1, 2, 3, 4, -1}));     // negative
  CHECK(m.CheckConsistency() == before);   // untouched
  CHECK(m.NumTets() == 6);
  m.ReorderTets(std::vector<Index>{5, 4, 3, 2, 1, 0});
  CHECK(m.CheckConsistency().empty());
  CHECK(m.CountNonPositive() == 0);
}

TEST_CASE("the Morton order follows space on rotated, translated and scaled copies", "[spatial][placement]") {
  RandomMeshOptions o;
  o.num_points = 2000;
  const TetMesh unmoved = GenerateRandomMesh(o);
  // Far from the origin, or small: the order scales by the bounding box,
  // so the curve still resolves the mesh.
  for (const auto& [name, placed] :
       {std::pair{"rotated, 9 digits", test::Placed(unmoved, test::TiltedRotation(), Eigen::Vector3d::Zero(), 1.0, 9)},
        std::pair{"translated by 1e3, 17 digits",
                  test::Placed(unmoved, Eigen::Matrix3d::Identity(), {1000.0, -2000.0, 500.0}, 1.0, 17)},
        std::pair{"scaled by 1e-3, 9 digits",
                  test::Placed(unmoved, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 1e-3, 9)}}) {
    INFO(name);
    TetMesh m = placed;
    const MeshContent before = ContentOf(m);
    const double spread_before = MeanNeighbourSlotDistance(m);
    m.ReorderTets(SpatialTetOrder(m));
    CHECK(m.CheckConsistency().empty());
    CHECK(m.CountNonPositive() == 0);
    CHECK(ContentOf(m) == before);
    const double spread_after = MeanNeighbourSlotDistance(m);
    INFO("mean neighbour distance in slots: " << spread_before << " -> " << spread_after);
    CHECK(spread_after < 0.25 * spread_before);
  }
}
