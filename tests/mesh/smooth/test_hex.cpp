// Hex meshes: validation at build, the grid generator, round trips through
// every format, mixed-file selection, the quality report, and smoothing with
// the shared driver (invariants after every accepted move, lap against opt).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <string>

#include "mesh/core/error.h"
#include "mesh/generate/hex_grid.h"
#include "mesh/core/hex_mesh.h"
#include "mesh/measure/hex_quality_report.h"
#include "mesh/io/mesh_io.h"
#include "mesh/smooth/smooth.h"
#include "mesh/smooth/vertex_smoother.h"

using namespace tetopt;
namespace fs = std::filesystem;

namespace {

fs::path Scratch() {
  const fs::path dir = fs::temp_directory_path() / ("tetopt_hex_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

/// One unit cube: 8 points, 1 hex in VTK order.
MeshData UnitCube() {
  MeshData d;
  d.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  d.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}};
  return d;
}

std::string BuildError(MeshData d, const HexBuildOptions& o = {}) {
  try {
    HexMesh::Build(std::move(d), o);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::set<std::pair<std::array<Index, 4>, int>> SortedQuads(const HexMesh& m) {
  std::set<std::pair<std::array<Index, 4>, int>> s;
  for (const TaggedQuad& q : m.BoundaryQuads()) {
    Quad k = q.v;
    std::sort(k.begin(), k.end());
    s.insert({k, q.tag});
  }
  return s;
}

bool AllCornersPositive(const HexMesh& m, Index h) { return m.NonPositiveCorners(h) == 0; }

}  // namespace

TEST_CASE("a unit cube builds with six boundary quads and positive corners") {
  const HexMesh m = HexMesh::Build(UnitCube());
  CHECK(m.NumHexes() == 1);
  CHECK(m.BoundaryQuads().size() == 6);
  CHECK(m.CountInverted() == 0);
  CHECK(m.Incidence().Of(6).size() == 1);
  const std::vector<char> flags = m.BoundaryVertexFlags();
  CHECK(std::count(flags.begin(), flags.end(), 1) == 8);
  // Boundary quads point outward: their normal has a positive dot product
  // with the direction from the centre.
  for (const TaggedQuad& q : m.BoundaryQuads()) {
    const Eigen::Vector3d a = m.Point(q.v[0]), b = m.Point(q.v[1]), c = m.Point(q.v[2]);
    const Eigen::Vector3d centre = 0.25 * (a + b + c + m.Point(q.v[3]));
    CHECK((b - a).cross(c - a).dot(centre - Eigen::Vector3d(0.5, 0.5, 0.5)) > 0);
  }
}

TEST_CASE("hex validation names the bad element") {
  CHECK_THAT(BuildError(MeshData{}), Catch::Contains("empty mesh: no hexahedra"));
  MeshData nan = UnitCube();
  nan.points[2].x() = std::nan("");
  CHECK_THAT(BuildError(nan), Catch::Contains("vertex 2 (0-based) has a non-finite coordinate"));
  MeshData range = UnitCube();
  range.hexes[0][5] = 8;
  CHECK_THAT(BuildError(range), Catch::Contains("hex 0 (0-based) has vertex index 8 out of range [0, 8)"));
  MeshData repeat = UnitCube();
  repeat.hexes[0][7] = 0;
  CHECK_THAT(BuildError(repeat), Catch::Contains("hex 0 (0-based) repeats vertex 0"));
  MeshData duplicate = UnitCube();
  duplicate.hexes.push_back({1, 2, 3, 0, 5, 6, 7, 4});
  CHECK_THAT(BuildError(duplicate), Catch::Contains("hexes 0 and 1 (0-based) are duplicates"));

  SECTION("inverted hexes") {
    MeshData mirrored = UnitCube();
    mirrored.hexes[0] = {4, 5, 6, 7, 0, 1, 2, 3};  // top and bottom swapped
    CHECK_THAT(BuildError(mirrored), Catch::Contains("hex 0 (0-based): corner 0 has a non-positive Jacobian"));
    MeshData dented = UnitCube();
    dented.points[3] = {0.9, 0.9, 0.0};  // corner 3 folds in past the diagonal 0-2
    CHECK_THAT(BuildError(dented), Catch::Contains("hex 0 (0-based): corner") &&
                                       Catch::Contains("has a non-positive Jacobian"));
    HexBuildOptions allow;
    allow.allow_inverted = true;
    HexBuildReport report;
    const HexMesh m = HexMesh::Build(dented, allow, &report);
    CHECK(report.inverted_hexes == 1);
    CHECK(m.CountInverted() == 1);
    CHECK(ComputeQualityReport(m).inverted == 1);
  }

  SECTION("three hexes on one face, and two on the same side of it") {
    MeshData d = UnitCube();
    for (int layer = 1; layer <= 2; ++layer) {
      const Index base = static_cast<Index>(d.points.size());
      for (int k = 4; k < 8; ++k) d.points.push_back(d.points[k] + Eigen::Vector3d(0, 0, layer));
      d.hexes.push_back({4, 5, 6, 7, base, base + 1, base + 2, base + 3});
    }
    CHECK_THAT(BuildError(d), Catch::Contains("non-manifold: face (4, 5, 6, 7) is shared by 3 hexes"));
  }

  SECTION("a quad that is not a face") {
    MeshData d = UnitCube();
    d.quads.push_back({{0, 1, 6, 7}, 3});
    CHECK_THAT(BuildError(d), Catch::Contains("is not a face of any hex"));
  }
}

TEST_CASE("the hex grid is valid, keeps its boundary on the cube and has no inverted hex") {
  for (const double perturb : {0.0, 0.2, 0.45}) {
    HexGridOptions o;
    o.n = 5;
    o.perturb = perturb;
    o.seed = 3;
    HexGridSummary s;
    const HexMesh m = GenerateHexGrid(o, &s);
    CHECK(m.NumHexes() == 125);
    CHECK(m.NumVertices() == 216);
    CHECK(s.interior_vertices == 64);
    CHECK(m.CountInverted() == 0);
    CHECK(m.BoundaryQuads().size() == 150);
    const std::vector<char> boundary = m.BoundaryVertexFlags();
    for (Index v = 0; v < m.NumVertices(); ++v) {
      const Eigen::Vector3d p = m.Point(v);
      const Eigen::Vector3d grid = (5.0 * p).array().round() / 5.0;
      if (boundary[v]) {
        CHECK((p - grid).cwiseAbs().maxCoeff() < 1e-15);
      }
      CHECK((p - grid).cwiseAbs().maxCoeff() <= perturb / 5.0 + 1e-15);
    }
    const HexQualityReport q = ComputeQualityReport(m);
    CHECK(q.inverted == 0);
    if (perturb == 0.0) {
      CHECK(q.min_scaled_jacobian == Approx(1.0));
      CHECK(q.pct_below_0_8 == 0.0);
    } else {
      CHECK(q.min_scaled_jacobian < 0.95);
    }
    std::int64_t total = 0;
    for (std::int64_t c : q.histogram) total += c;
    CHECK(total == 8 * 125);
  }
  CHECK_THROWS_AS(GenerateHexGrid({0, 0.1, 1, 100}), Error);
  CHECK_THROWS_AS(GenerateHexGrid({4, 0.5, 1, 100}), Error);
}

TEST_CASE("hex meshes round-trip through every format with tags and regions") {
  HexGridOptions o;
  o.n = 3;
  o.perturb = 0.3;
  MeshData d = GenerateHexGrid(o).ToData();
  for (std::size_t i = 0; i < d.quads.size(); ++i) d.quads[i].tag = 1 + static_cast<int>(i % 4);
  for (std::size_t h = 0; h < d.hexes.size(); ++h) d.hex_regions[h] = h < 9 ? 7 : 8;
  const HexMesh mesh = HexMesh::Build(d);
  const std::vector<char> boundary = mesh.BoundaryVertexFlags();
  struct Case {
    std::string name;
    bool gmsh22;
  };
  for (const Case& c : {Case{"rt.mesh", false}, Case{"rt41.msh", false}, Case{"rt22.msh", true},
                        Case{"rt.vtk", false}, Case{"rt.vtu", false}}) {
    INFO(c.name);
    const fs::path path = Scratch() / c.name;
    WriteOptions w;
    w.gmsh22 = c.gmsh22;
    w.cell_fields.push_back({"min_scaled_jacobian", MinScaledJacobianPerHex(mesh)});
    WriteMesh(mesh, path.string(), w);
    const HexMesh back = ReadHexMesh(path.string());
    REQUIRE(back.NumVertices() == mesh.NumVertices());
    REQUIRE(back.NumHexes() == mesh.NumHexes());
    for (Index v = 0; v < mesh.NumVertices(); ++v) CHECK(back.Point(v) == mesh.Point(v));
    for (Index h = 0; h < mesh.NumHexes(); ++h) {
      CHECK(back.HexVertices(h) == mesh.HexVertices(h));
      CHECK(back.Region(h) == mesh.Region(h));
    }
    CHECK(SortedQuads(back) == SortedQuads(mesh));
    CHECK(back.BoundaryVertexFlags() == boundary);
    // A hex file is not a tet mesh.
    CHECK_THROWS_WITH(ReadMesh(path.string()), Catch::Contains("hexahedra and no tetrahedra"));
  }
  CHECK_THROWS_WITH(WriteMesh(mesh, (Scratch() / "x.node").string()), Catch::Contains("TetGen files hold tetrahedra only"));
}

TEST_CASE("a file with tets and hexes is rejected unless a type is chosen") {
  for (const char* name : {"medit_hexahedra.mesh", "gmsh22_hexahedron.msh", "vtk_hexahedron.vtk"}) {
    const std::string path = std::string(TETOPT_TEST_DATA) + "/bad/" + name;
    INFO(path);
    CHECK_THROWS_WITH(ReadAnyMesh(path), Catch::Contains(name) && Catch::Contains("6 tetrahedra and 1 hexahedra") &&
                                             Catch::Contains("--element tet or --element hex"));
    CHECK_THROWS_WITH(ReadMesh(path), Catch::Contains("6 tetrahedra and 1 hexahedra"));
    const AnyMesh tets = ReadAnyMesh(path, ElementKind::kTet);
    CHECK(tets.kind == ElementKind::kTet);
    CHECK(tets.tets.NumTets() == 6);
    const AnyMesh hexes = ReadAnyMesh(path, ElementKind::kHex);
    CHECK(hexes.kind == ElementKind::kHex);
    CHECK(hexes.hexes.NumHexes() == 1);
    CHECK(hexes.hexes.CountInverted() == 0);
  }
  // A tet-only file with --element hex names what it holds.
  CHECK_THROWS_WITH(ReadAnyMesh(std::string(TETOPT_TEST_DATA) + "/cube.mesh", ElementKind::kHex),
                    Catch::Contains("tetrahedra and 0 hexahedra, so no hex mesh"));
}

namespace {

HexMesh PerturbedGrid(int n, double perturb, std::uint64_t seed) {
  HexGridOptions o;
  o.n = n;
  o.perturb = perturb;
  o.seed = seed;
  return GenerateHexGrid(o);
}

/// Smallest corner value of the criterion over the hexes around v.
double StarMinimum(const HexMesh& m, Index v, quality::HexCriterion criterion) {
  double s = 1.0;
  for (const Index h : m.Incidence().Of(v)) s = std::min(s, HexElement::CellQuality(m, h, criterion));
  return s;
}

}  // namespace

TEST_CASE("every accepted hex move keeps corners positive and raises the local minimum") {
  struct Case {
    const char* spec;
    OptStart start;
  };
  for (const Case c : {Case{"lap", OptStart::kCurrent}, Case{"smartlap:maxmin-scaled-jacobian", OptStart::kCurrent},
                       Case{"opt:maxmin-scaled-jacobian", OptStart::kCurrent},
                       Case{"opt:maxmin-scaled-jacobian", OptStart::kLaplacian},
                       Case{"ceres:maxmin-scaled-jacobian", OptStart::kCurrent},
                       Case{"smartlap:maxmin-inverse-condition", OptStart::kCurrent},
                       Case{"opt:maxmin-inverse-condition", OptStart::kCurrent},
                       Case{"ceres:maxmin-inverse-condition", OptStart::kCurrent}}) {
    INFO(c.spec << " from " << ToString(c.start));
    HexMesh mesh = PerturbedGrid(5, 0.4, 2);
    const std::vector<Eigen::Vector3d> start = mesh.Points();
    HexSmoothOptions options;
    REQUIRE(FromString(c.spec, &options.spec));
    options.opt_start = c.start;
    const SmoothTopology topology = SmoothTopology::Build(mesh);
    const auto smoother = MakeVertexSmoother(options, mesh, topology);
    std::int64_t applied = 0;
    for (int pass = 0; pass < 2; ++pass) {
      for (Index v = 0; v < mesh.NumVertices(); ++v) {
        const double before = smoother->LocalMinimum(v);
        const double star_before = StarMinimum(mesh, v, options.spec.criterion);
        const MoveResult r = smoother->Move(v);
        if (topology.boundary[v]) CHECK(r == MoveResult::kConstrained);
        if (r != MoveResult::kApplied) continue;
        ++applied;
        for (const Index h : mesh.Incidence().Of(v)) REQUIRE(AllCornersPositive(mesh, h));
        if (options.spec.RequiresImprovement()) {
          CHECK(smoother->LocalMinimum(v) > before);
          CHECK(StarMinimum(mesh, v, options.spec.criterion) >= star_before);
        }
      }
    }
    CHECK(applied > 0);
    CHECK(mesh.CountInverted() == 0);
    for (Index v = 0; v < mesh.NumVertices(); ++v)
      if (topology.boundary[v]) CHECK(mesh.Point(v) == start[v]);
  }
}

// On a grid whose boundary lies on the regular grid, the Laplacian fixed
// point is the regular grid itself (the discrete harmonic map of a regular
// boundary): Gauss-Seidel sweeps converge to it geometrically, so enough
// passes of lap reach it to rounding (docs/HEX.md has the numbers). The
// optimizing smoothers promise what their criterion guarantees: no inverted
// corner, a minimum that never falls from pass to pass and that rises from
// the input. The inverse condition number bounds each corner's shortest
// edge against its longest (kappa^-1 <= 3 min|e| / max|e|), so keeping its
// minimum keeps every corner's edge ratio above a third of it.
TEST_CASE("hex smoothers on a perturbed grid: lap recovers the grid, opt and smartlap raise the minimum") {
  const HexMesh initial = PerturbedGrid(8, 0.4, 1);
  const HexQualityReport initial_report = ComputeQualityReport(initial);
  const double initial_min = initial_report.min_scaled_jacobian;
  auto run = [&](const char* spec, int passes) {
    HexMesh m = initial;
    HexSmoothOptions o;
    REQUIRE(FromString(spec, &o.spec));
    o.passes = passes;
    const HexSmoothSummary s = SmoothMesh(m, o);
    INFO(spec << ": minimum " << s.criterion_minimum_before << " -> " << s.criterion_minimum_after);
    CHECK(m.NumVertices() == initial.NumVertices());
    CHECK(s.after.inverted == 0);
    CHECK(m.CountInverted() == 0);
    CHECK(s.interior_vertices == 7 * 7 * 7);
    CHECK(s.counters.Accepted() > 0);
    if (o.spec.RequiresImprovement()) {
      for (std::size_t p = 1; p < s.passes.size(); ++p)
        CHECK(s.passes[p].criterion_minimum >= s.passes[p - 1].criterion_minimum);
      CHECK(s.criterion_minimum_after > s.criterion_minimum_before);
    }
    const auto flags = m.BoundaryVertexFlags();
    for (Index v = 0; v < m.NumVertices(); ++v)
      if (flags[v]) CHECK(m.Point(v) == initial.Point(v));
    return std::make_pair(m, s);
  };
  // 300 sweeps: the Gauss-Seidel error factor on an 8^3 grid is about
  // cos^2(pi / 8) = 0.85 per sweep, 0.85^300 ~ 1e-21.
  const auto [lap, lap_summary] = run("lap", 300);
  double off_grid = 0.0;
  for (Index v = 0; v < lap.NumVertices(); ++v) {
    const Eigen::Vector3d p = lap.Point(v);
    off_grid = std::max(off_grid, (p - (8.0 * p).array().round().matrix() / 8.0).cwiseAbs().maxCoeff());
  }
  CHECK(off_grid < 1e-12);
  CHECK(lap_summary.after.min_scaled_jacobian == Approx(1.0).epsilon(1e-9));

  for (const char* spec : {"smartlap:maxmin-scaled-jacobian", "opt:maxmin-scaled-jacobian"}) {
    const auto [m, s] = run(spec, 6);
    CHECK(s.after.min_scaled_jacobian > initial_min);
  }
  const auto [condition, condition_summary] = run("opt:maxmin-inverse-condition", 6);
  const double kappa = condition_summary.criterion_minimum_after;
  static constexpr int kCornerEdges[8][3] = {{1, 3, 4}, {0, 2, 5}, {1, 3, 6}, {0, 2, 7},
                                             {0, 5, 7}, {1, 4, 6}, {2, 5, 7}, {3, 4, 6}};
  for (Index h = 0; h < condition.NumHexes(); ++h) {
    const auto v = condition.HexVertices(h);
    for (int c = 0; c < 8; ++c) {
      double shortest = std::numeric_limits<double>::infinity(), longest = 0.0;
      for (const int o : kCornerEdges[c]) {
        const double length = (condition.Point(v[o]) - condition.Point(v[c])).norm();
        shortest = std::min(shortest, length);
        longest = std::max(longest, length);
      }
      INFO("hex " << h << " corner " << c);
      CHECK(shortest >= kappa / 3.0 * longest * (1 - 1e-12));
    }
  }
}

// Bent into an annulus sector, the grid is no longer lap's fixed point, and
// opt, run after lap, raises lap's minimum (docs/HEX.md has the 20^3
// figures) without moving the boundary or lowering any pass.
TEST_CASE("on a bent grid, opt after lap raises lap's minimum") {
  HexGridOptions g;
  g.n = 8;
  g.perturb = 0.4;
  g.bend = 1.0;
  const HexMesh initial = GenerateHexGrid(g);
  HexMesh m = initial;
  HexSmoothOptions o;
  REQUIRE(FromString("lap", &o.spec));
  const double lap = SmoothMesh(m, o).after.min_scaled_jacobian;
  REQUIRE(FromString("opt:maxmin-scaled-jacobian", &o.spec));
  const HexSmoothSummary s = SmoothMesh(m, o);
  INFO("lap " << lap << ", lap then opt " << s.after.min_scaled_jacobian);
  CHECK(s.after.min_scaled_jacobian > lap);
  CHECK(s.after.inverted == 0);
  for (std::size_t p = 1; p < s.passes.size(); ++p)
    CHECK(s.passes[p].criterion_minimum >= s.passes[p - 1].criterion_minimum);
  const auto flags = m.BoundaryVertexFlags();
  for (Index v = 0; v < m.NumVertices(); ++v)
    if (flags[v]) CHECK(m.Point(v) == initial.Point(v));
}

TEST_CASE("hex smoothing specs parse only the hex criterion") {
  HexSmoothSpec spec;
  CHECK(FromString("opt:maxmin-scaled-jacobian", &spec));
  CHECK(ToString(spec) == "opt:maxmin-scaled-jacobian");
  CHECK(FromString("smartlap:maxmin-inverse-condition", &spec));
  CHECK(spec.criterion == quality::HexCriterion::kMaxMinInverseCondition);
  CHECK(ToString(spec) == "smartlap:maxmin-inverse-condition");
  CHECK(FromString("lap", &spec));
  CHECK(ToString(spec) == "lap");
  CHECK_FALSE(FromString("opt:maxmin-sine", &spec));
  SmoothSpec tet;
  CHECK_FALSE(FromString("opt:maxmin-scaled-jacobian", &tet));
}

