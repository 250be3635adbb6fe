// Nearly degenerate inputs: tets of volume near 1e-300 and below, huge
// (1e200) and tiny (1e-200) coordinates, and grids whose cubes give many
// exactly cospherical 5-point sets. Exact predicates must decide Build and
// swapping the same way at every scale, the quality report must be scale
// invariant and free of NaN, and no writer may write "nan" or "inf".
//
// Scales are powers of two (ldexp), so a scaled mesh holds exactly the
// scaled doubles: any difference between scales is the code's, not the data's.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/core/cavity.h"
#include "mesh/core/error.h"
#include "mesh/io/mesh_io.h"
#include "mesh/core/predicates.h"
#include "mesh/measure/quality_report.h"
#include "mesh/swap/swap.h"
#include "mesh/core/tet_mesh.h"

#include "exact_dihedral.h"
#include "mesh_invariants.h"

namespace fs = std::filesystem;
using namespace tetopt;
using Eigen::Vector3d;

namespace {

// Power-of-two exponents: 2^-664 ~ 1e-200, 2^-330 ~ 5e-100 (grid tets of
// volume ~ 2e-299), 2^330 ~ 2e99, 2^664 ~ 1e200.
constexpr int kExponents[] = {-664, -330, 0, 330, 664};

Vector3d Ldexp(const Vector3d& p, int e) { return {std::ldexp(p[0], e), std::ldexp(p[1], e), std::ldexp(p[2], e)}; }

MeshData Scaled(MeshData d, int e) {
  for (Vector3d& p : d.points) p = Ldexp(p, e);
  return d;
}

// Puts a tet in positive orientation (exact predicate).
void Orient(const std::vector<Vector3d>& points, Tet& t) {
  if (Orient3d(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0) std::swap(t[2], t[3]);
}

enum class CubeSplit {
  kSix,   ///< 6 tets around the main diagonal, every cube alike
  kFive,  ///< a central tet and 4 corner tets, alternating with the cube's parity
};

// An n^3 grid of unit cubes with integer corners, each cube split into tets
// (conforming either way). The 8 corners of a cube are cospherical, so the
// grid is full of 5-point sets with InSphere == 0. `jitter` moves interior
// points by multiples of 1/64 (exact doubles) to make the angles varied.
MeshData Grid(int n, CubeSplit split, double jitter = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> step(-static_cast<int>(64 * jitter), static_cast<int>(64 * jitter));
  MeshData d;
  auto id = [n](int i, int j, int k) { return static_cast<Index>(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        Vector3d p(i, j, k);
        const bool interior = i > 0 && j > 0 && k > 0 && i < n && j < n && k < n;
        if (interior && jitter > 0)
          for (int a = 0; a < 3; ++a) p[a] += step(rng) / 64.0;
        d.points.push_back(p);
      }
  auto add = [&d](Tet t) {
    Orient(d.points, t);
    d.tets.push_back(t);
  };
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        // Corner b of the cube: bit 0 is x, bit 1 is y, bit 2 is z.
        auto corner = [&](int b) { return id(i + (b & 1), j + (b >> 1 & 1), k + (b >> 2 & 1)); };
        if (split == CubeSplit::kSix) {
          for (const auto& perm : perms) {
            int b = 0;
            Tet t;
            t[0] = corner(0);
            for (int s = 0; s < 3; ++s) t[s + 1] = corner(b |= 1 << perm[s]);
            add(t);
          }
          continue;
        }
        // Central tet on the corners of odd global parity, so that the
        // face diagonals of neighbouring cubes agree.
        const int parity = (i + j + k) & 1;
        Tet central;
        int c = 0;
        for (int b = 0; b < 8; ++b) {
          const int bits = (b & 1) + (b >> 1 & 1) + (b >> 2 & 1);
          if (((bits + parity) & 1) == 1) {
            central[c++] = corner(b);
          } else {
            add({corner(b), corner(b ^ 1), corner(b ^ 2), corner(b ^ 4)});
          }
        }
        add(central);
      }
  return d;
}

// Makes the grid non-Delaunay with random 2-3 flips (each only where the
// segment between the two apexes crosses the shared face, so the three new
// tets are positive), and returns the raw data of the result.
MeshData ScrambledGrid(int n, int flips, unsigned seed) {
  TetMesh m = TetMesh::Build(Grid(n, CubeSplit::kFive));
  std::mt19937 rng(seed);
  int done = 0;
  for (int attempt = 0; attempt < 50 * flips && done < flips; ++attempt) {
    const Index t = std::uniform_int_distribution<Index>(0, m.NumTetSlots() - 1)(rng);
    const int f = std::uniform_int_distribution<int>(0, 3)(rng);
    if (!m.IsLive(t) || m.IsBoundaryFace(t, f)) continue;
    const FaceRef across = m.Neighbor(t, f);
    const Index u = FaceTet(across);
    const Index p = m.TetVertices(t)[f], q = m.TetVertices(u)[FaceCorner(across)];
    const Triangle abc = m.FaceVertices(t, f);
    Tet fresh[3];
    int sign = 0;
    bool ok = true;
    for (int e = 0; e < 3 && ok; ++e) {
      fresh[e] = {p, abc[e], abc[(e + 1) % 3], q};
      const int s = Orient3d(m.Point(p), m.Point(abc[e]), m.Point(abc[(e + 1) % 3]), m.Point(q));
      ok = s != 0 && (sign == 0 || s == sign);
      sign = s;
    }
    if (!ok) continue;
    if (sign < 0)
      for (Tet& x : fresh) std::swap(x[2], x[3]);
    const Index old[2] = {t, u};
    const int regions[3] = {m.Region(t), m.Region(t), m.Region(t)};
    if (ReplaceTets(m, old, fresh, regions) == ReplaceResult::kApplied) ++done;
  }
  REQUIRE(done == flips);
  REQUIRE(m.CountNonPositive() == 0);
  REQUIRE(m.CheckConsistency().empty());
  return m.ToData();
}

bool NoNaN(const QualityReport& r) {
  for (double v : {r.min_dihedral, r.max_dihedral, r.pct_below_6, r.pct_below_12, r.pct_below_18, r.pct_above_162,
                   r.pct_above_168, r.pct_above_174, r.volume})
    if (std::isnan(v)) return false;
  return true;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

double BoundaryArea(const TetMesh& m) {
  double area = 0;
  for (const auto& [tag, tag_area] : test::BoundaryAreaByTag(m)) area += tag_area;
  return area;
}

}  // namespace

TEST_CASE("exact predicates decide at every scale: cube corners are cospherical", "[degenerate]") {
  for (int e : kExponents) {
    CAPTURE(e);
    const double s = std::ldexp(1.0, e);
    const Vector3d a(0, 0, 0), b(s, 0, 0), c(0, s, 0), d(0, 0, s);
    REQUIRE(Orient3d(a, b, c, d) == 1);
    CHECK(Orient3d(a, b, c, Vector3d(s, s, 0)) == 0);
    // One ulp above and below the plane z = 0: the volume (~ s^3 * 2^-1074
    // or s^3 * 2^-52) is far below what a double can hold, the sign is not.
    CHECK(Orient3d(a, b, c, Vector3d(s, s, std::nextafter(0.0, 1.0))) == 1);
    CHECK(Orient3d(a, b, c, Vector3d(s, s, std::nextafter(0.0, -1.0))) == -1);
    CHECK(Orient3d(a, b, c, Vector3d(s, s, std::ldexp(1.0, e - 52))) == 1);
    // The eighth corner lies on the circumsphere of the corner tet; one ulp
    // inwards it is inside, one ulp outwards outside.
    CHECK(InSphere(a, b, c, d, Vector3d(s, s, s)) == 0);
    CHECK(InSphere(a, b, c, d, Vector3d(s, s, std::nextafter(s, 0.0))) == 1);
    CHECK(InSphere(a, b, c, d, Vector3d(s, s, std::nextafter(s, 2 * s))) == -1);
    CHECK(InSphere(a, b, c, d, Vector3d(0, s, s)) == 0);
  }
}

TEST_CASE("Build accepts, flips and rejects grids the same way at every scale", "[degenerate]") {
  const MeshData grid = Grid(3, CubeSplit::kSix);
  for (int e : kExponents) {
    CAPTURE(e);
    const MeshData d = Scaled(grid, e);
    BuildReport report;
    const TetMesh m = TetMesh::Build(d, &report);
    CHECK_FALSE(report.flipped_all);
    CHECK(m.NumTets() == 6 * 27);
    CHECK(m.NumBoundaryFaces() == 2 * 6 * 9);
    CHECK(m.CountNonPositive() == 0);
    CHECK(m.CheckConsistency().empty());

    MeshData reversed = d;
    for (Tet& t : reversed.tets) std::swap(t[0], t[1]);
    BuildReport flipped;
    const TetMesh r = TetMesh::Build(reversed, &flipped);
    CHECK(flipped.flipped_all);
    CHECK(r.CountNonPositive() == 0);

    MeshData mixed = d;
    std::swap(mixed.tets[40][0], mixed.tets[40][1]);
    CHECK_THROWS_WITH(TetMesh::Build(mixed), Catch::Contains("mixed orientation"));
  }
}

TEST_CASE("single tets of volume near 1e-300 and below, and flat ones", "[degenerate]") {
  // Corner tets with legs 2^-330 (volume ~ 2.6e-299) and 2^-664 (~ 1e-600,
  // below the smallest double): positive by the exact predicate.
  for (int e : {-330, -350, -664}) {
    CAPTURE(e);
    const double h = std::ldexp(1.0, e);
    MeshData d;
    d.points = {{0, 0, 0}, {h, 0, 0}, {0, h, 0}, {0, 0, h}};
    d.tets = {{0, 1, 2, 3}};
    const TetMesh m = TetMesh::Build(d);
    CHECK(m.CountNonPositive() == 0);
    const QualityReport r = ComputeQualityReport(m);
    REQUIRE(NoNaN(r));
    CHECK(r.inverted == 0);
    CHECK(r.min_dihedral == Approx(std::acos(1 / std::sqrt(3.0)) * 180 / M_PI).epsilon(1e-12));
    CHECK(r.max_dihedral == Approx(90.0).epsilon(1e-12));
    CHECK(r.volume >= 0.0);
    if (3 * e > -1074) CHECK(r.volume == Approx(std::ldexp(1.0 / 6, 3 * e)).epsilon(1e-12));
  }
  // A sliver with unit edges and height 1e-300: angles near 0 and 180.
  MeshData sliver;
  sliver.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1e-300}};
  sliver.tets = {{0, 1, 2, 3}};
  Orient(sliver.points, sliver.tets[0]);
  const TetMesh m = TetMesh::Build(sliver);
  const QualityReport r = ComputeQualityReport(m);
  REQUIRE(NoNaN(r));
  CHECK(r.min_dihedral >= 0.0);
  CHECK(r.min_dihedral < 1e-6);
  CHECK(r.max_dihedral <= 180.0);
  CHECK(r.max_dihedral > 180.0 - 1e-6);
  CHECK(r.pct_above_174 > 0);
  // The same four points exactly coplanar: rejected as flat.
  sliver.points[3][2] = 0.0;
  CHECK_THROWS_WITH(TetMesh::Build(sliver), Catch::Contains("is flat"));
}

TEST_CASE("the quality report does not depend on the scale and holds no NaN", "[degenerate]") {
  const MeshData grid = Grid(4, CubeSplit::kSix, 0.3, 7);
  const TetMesh unit = TetMesh::Build(grid);
  const QualityReport ref = ComputeQualityReport(unit);
  const std::vector<double> ref_angles = MinDihedralPerTet(unit);
  REQUIRE(ref.min_dihedral > 0.0);
  for (int e : kExponents) {
    CAPTURE(e);
    const TetMesh m = TetMesh::Build(Scaled(grid, e));
    const QualityReport r = ComputeQualityReport(m);
    REQUIRE(NoNaN(r));
    CHECK(r.inverted == 0);
    // Power-of-two scaling is exact, so the angles are the same bits.
    CHECK(r.min_dihedral == ref.min_dihedral);
    CHECK(r.max_dihedral == ref.max_dihedral);
    CHECK(r.pct_below_18 == ref.pct_below_18);
    CHECK(r.pct_above_162 == ref.pct_above_162);
    CHECK(r.histogram == ref.histogram);
    CHECK(MinDihedralPerTet(m) == ref_angles);
    const double expected = std::ldexp(ref.volume, 3 * e);
    if (std::isfinite(expected) && std::fpclassify(expected) == FP_NORMAL) {
      CHECK(r.volume == Approx(expected).epsilon(1e-12));
    } else {
      CHECK(r.volume == expected);  // overflows to infinity or underflows to zero, like the true value
    }
    CHECK(Lower(QualityReportJson(r)).find("nan") == std::string::npos);
  }
}

TEST_CASE("a needle 1e298 long keeps its true angles and a finite volume", "[degenerate]") {
  // Legs 1 along x and y, 2^990 ~ 1e298 along z: the dihedral angles are
  // 90 degrees at the three edges on the axes, tend to 90 at the slanted
  // base edge, and to 45 at the two slanted edges to the apex.
  MeshData d;
  d.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, std::ldexp(1.0, 990)}};
  d.tets = {{0, 1, 2, 3}};
  const TetMesh m = TetMesh::Build(d);
  const QualityReport r = ComputeQualityReport(m);
  REQUIRE(NoNaN(r));
  CHECK(r.min_dihedral == Approx(45.0).epsilon(1e-12));
  CHECK(r.max_dihedral == Approx(90.0).epsilon(1e-12));
  CHECK(r.volume == Approx(std::ldexp(1.0, 990) / 6).epsilon(1e-12));
}

// The original bug gave the needles exactly 0 and 180 degrees; the true
// angles, measured with exact rationals from the same coordinates, are the
// answer.
TEST_CASE("meshes found by fuzzing: the quality report holds no NaN and the true angles", "[degenerate]") {
  for (const char* name : {"vtk_needles_1e298.vtk", "tetgen_needles_1e298.node"}) {
    CAPTURE(name);
    const TetMesh m = ReadMesh(std::string(TETOPT_TEST_DATA) + "/fuzz/" + name);
    const QualityReport r = ComputeQualityReport(m);
    CHECK(NoNaN(r));
    double lowest = 180.0, highest = 0.0;
    std::vector<double> exact_minimum;
    for (Index t = 0; t < m.NumTetSlots(); ++t) {
      if (!m.IsLive(t)) continue;
      const auto p = m.TetPoints(t);
      const std::array<double, 6> a = test::ExactDihedralDegrees({p[0], p[1], p[2], p[3]});
      exact_minimum.push_back(*std::min_element(a.begin(), a.end()));
      lowest = std::min(lowest, exact_minimum.back());
      highest = std::max(highest, *std::max_element(a.begin(), a.end()));
    }
    INFO("exact extremes " << lowest << " and " << highest << " degrees");
    // Some true angles are below 1e-38 degrees, which doubles cannot resolve
    // from face normals: an absolute 1e-9 degrees, far below any bin, and
    // far above the bug's errors of 45 degrees (needles given 0 and 180).
    CHECK(r.min_dihedral == Approx(lowest).margin(1e-9));
    CHECK(r.max_dihedral == Approx(highest).margin(1e-9));
    const std::vector<double> per_tet = MinDihedralPerTet(m);
    REQUIRE(per_tet.size() == exact_minimum.size());
    int wide = 0;
    for (std::size_t t = 0; t < per_tet.size(); ++t) {
      CHECK(per_tet[t] == Approx(exact_minimum[t]).margin(1e-9));
      wide += exact_minimum[t] > 1.0;
    }
    CHECK(wide > 0);  // tets of true angles that the bug flattened
  }
}

TEST_CASE("writers write no nan and read back bit-exactly at 1e-200 and 1e200", "[degenerate]") {
  const fs::path dir = fs::temp_directory_path() / ("tetopt_test_degenerate_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const MeshData grid = Grid(3, CubeSplit::kFive, 0.3, 11);
  for (int e : {-664, 664}) {
    CAPTURE(e);
    const TetMesh m = TetMesh::Build(Scaled(grid, e));
    WriteOptions options;
    options.cell_fields = {{"min_dihedral", MinDihedralPerTet(m)}};
    for (const std::string name : {"m.mesh", "m.msh", "m22.msh", "m.vtk", "m.vtu", "m.node"}) {
      CAPTURE(name);
      const fs::path path = dir / name;
      WriteOptions o = name.ends_with(".vtk") || name.ends_with(".vtu") ? options : WriteOptions{};
      o.gmsh22 = name == "m22.msh";
      WriteMesh(m, path.string(), o);
      std::string text = Lower(Slurp(path));
      if (name == "m.node") text += Lower(Slurp(dir / "m.ele"));
      CHECK(text.find("nan") == std::string::npos);
      CHECK(text.find("inf") == std::string::npos);
      const TetMesh back = ReadMesh(path.string());
      REQUIRE(back.NumVertices() == m.NumVertices());
      CHECK(back.NumTets() == m.NumTets());
      bool same = true;
      for (Index v = 0; v < m.NumVertices(); ++v) same = same && test::BitEqual(back.Point(v), m.Point(v));
      CHECK(same);
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("in-sphere swapping on a scrambled cospherical grid: valid, and the same at every scale", "[degenerate]") {
  const MeshData scrambled = ScrambledGrid(4, 48, 3);
  std::vector<std::int64_t> ref_swaps;
  std::vector<Tet> ref_tets;
  // Unit scale first: the reference. At 2^-664 and 2^664 a tet's volume
  // underflows or overflows in doubles, so no swap there can create a tet
  // whose double-precision volume is certainly positive: those scales must
  // stay valid, and swap nothing.
  for (int e : {0, -664, -330, 330, 664}) {
    CAPTURE(e);
    TetMesh m = TetMesh::Build(Scaled(scrambled, e));
    const Index vertices = m.NumVertices();
    const double area = BoundaryArea(m);
    SwapOptions options;
    options.criteria = {SwapCriterion::kInSphere};
    const SwapSummary summary = SwapFaces(m, options);
    CHECK(summary.termination == SwapTermination::kConverged);
    CHECK(m.CountNonPositive() == 0);
    CHECK(m.CheckConsistency().empty());
    CHECK(m.NumVertices() == vertices);
    if (e == 0) {
      CHECK(m.Volume() == Approx(64.0).epsilon(1e-12));
      CHECK(BoundaryArea(m) == Approx(area).epsilon(1e-12));
    }
    std::vector<std::int64_t> swaps;
    for (const SwapStageSummary& stage : summary.stages)
      for (std::int64_t n : stage.swaps) swaps.push_back(n);
    const std::vector<Tet> tets = m.ToData().tets;
    if (ref_tets.empty()) {
      REQUIRE(summary.stages.at(0).TotalSwaps() > 0);  // the scrambling left work to do
      ref_swaps = swaps;
      ref_tets = tets;
    } else if (std::abs(e) > 600) {
      CHECK(summary.stages.at(0).TotalSwaps() == 0);
      CHECK(tets == TetMesh::Build(Scaled(scrambled, e)).ToData().tets);
    } else {
      // Only exact predicates decide: the same swaps at every scale.
      CHECK(swaps == ref_swaps);
      CHECK(tets == ref_tets);
    }
  }
}

TEST_CASE("in-sphere then minmax swapping on cospherical grids stays valid at every scale", "[degenerate]") {
  const MeshData jittered = Grid(4, CubeSplit::kSix, 0.3, 5);
  const MeshData scrambled = ScrambledGrid(4, 48, 9);
  for (const MeshData* base : {&jittered, &scrambled}) {
    for (int e : kExponents) {
      CAPTURE(e, base == &jittered);
      TetMesh m = TetMesh::Build(Scaled(*base, e));
      const Index vertices = m.NumVertices();
      const SwapSummary summary = SwapFaces(m);
      CHECK(summary.termination == SwapTermination::kConverged);
      CHECK(m.CountNonPositive() == 0);
      CHECK(m.CheckConsistency().empty());
      CHECK(m.NumVertices() == vertices);
      const QualityReport r = ComputeQualityReport(m);
      CHECK(NoNaN(r));
      CHECK(r.inverted == 0);
    }
  }
}
