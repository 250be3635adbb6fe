// Mesh file formats: reading the sample files, round trips through every
// writer, cell fields, atomic output, and the hostile corpus in
// tests/data/bad (driven by its manifest EXPECTED.txt).
#include <catch2/catch.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "mesh/core/error.h"
#include "mesh/io/mesh_io.h"
#include "mesh/core/tet_mesh.h"
#include "mesh/io/text_reader.h"
#include "mesh/io/text_writer.h"

#include "mesh_invariants.h"

namespace fs = std::filesystem;
using namespace tetopt;

namespace {

const std::string kData = TETOPT_TEST_DATA;

// A fresh empty directory under the system temporary directory.
fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tetopt_test_io_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> FileNames(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Sorted vertex triple: identifies a face regardless of orientation.
std::array<Index, 3> Key(Triangle t) {
  std::sort(t.begin(), t.end());
  return t;
}

// Boundary faces as (sorted vertices -> tag).
std::map<std::array<Index, 3>, int> BoundaryTags(const TetMesh& m) {
  std::map<std::array<Index, 3>, int> tags;
  for (Index b = 0; b < m.NumBoundaryFaces(); ++b) {
    const FaceRef f = m.Boundary(b).face;
    tags[Key(m.FaceVertices(FaceTet(f), FaceCorner(f)))] = m.Boundary(b).tag;
  }
  return tags;
}

std::map<std::array<Index, 3>, int> InterfaceTags(const TetMesh& m) {
  std::map<std::array<Index, 3>, int> tags;
  for (const TaggedTriangle& t : m.Interfaces()) tags[Key(t.v)] = t.tag;
  return tags;
}

// Live tets with their regions, as a sorted list (order-independent).
std::vector<std::pair<Tet, int>> TetsWithRegions(const TetMesh& m) {
  std::vector<std::pair<Tet, int>> v;
  for (Index t = 0; t < m.NumTetSlots(); ++t)
    if (m.IsLive(t)) v.emplace_back(m.TetVertices(t), m.Region(t));
  std::sort(v.begin(), v.end());
  return v;
}

// The side of the unit cube a boundary face lies on: 1 + 2 * axis + (coordinate).
int CubeSide(const TetMesh& m, const Triangle& t) {
  for (int axis = 0; axis < 3; ++axis) {
    const double c = m.Point(t[0])[axis];
    if (m.Point(t[1])[axis] == c && m.Point(t[2])[axis] == c) return 1 + 2 * axis + static_cast<int>(c);
  }
  return -1;
}

// A jittered n^3 grid of cubes, each split into 6 tets around its main
// diagonal; regions by the x half, boundary tags by side, interfaces
// between the regions, vertex tags by height.
TetMesh JitteredGrid(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.08, 0.08);
  MeshData d;
  auto id = [n](int i, int j, int k) { return static_cast<Index>(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        Eigen::Vector3d p(i, j, k);
        for (int a = 0; a < 3; ++a) {
          const int c = a == 0 ? i : a == 1 ? j : k;
          if (c > 0 && c < n) p[a] += jitter(rng);  // keep the box faces flat
        }
        d.points.push_back(p / 3.0);
        d.vertex_tags.push_back(k == 0 ? 7 : k);
      }
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& perm : perms) {
          int c[3] = {i, j, k};
          Tet t;
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[perm[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          const Eigen::Vector3d& a = d.points[t[0]];
          if ((d.points[t[1]] - a).cross(d.points[t[2]] - a).dot(d.points[t[3]] - a) < 0) std::swap(t[2], t[3]);
          d.tets.push_back(t);
          d.regions.push_back(2 * i < n ? 1 : 2);
        }
  TetMesh m = TetMesh::Build(d);
  MeshData tagged = m.ToData();
  for (TaggedTriangle& t : tagged.triangles) t.tag = 0;
  for (TaggedTriangle& t : tagged.triangles) {
    for (int axis = 0; axis < 3; ++axis) {
      const double c = tagged.points[t.v[0]][axis];
      if (tagged.points[t.v[1]][axis] == c && tagged.points[t.v[2]][axis] == c)
        t.tag = 1 + 2 * axis + (c > 0 ? 1 : 0);
    }
  }
  // Interfaces: faces between the two regions, tagged 10.
  for (Index t = 0; t < m.NumTetSlots(); ++t)
    for (int f = 0; f < 4; ++f)
      if (!m.IsBoundaryFace(t, f)) {
        const Index u = FaceTet(m.Neighbor(t, f));
        if (m.Region(t) == 1 && m.Region(u) == 2) tagged.triangles.push_back({m.FaceVertices(t, f), 10});
      }
  return TetMesh::Build(tagged);
}

struct Manifest {
  std::string file, expected;
};

std::vector<Manifest> ReadManifest() {
  std::ifstream in(kData + "/bad/EXPECTED.txt");
  std::vector<Manifest> entries;
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t tab = line.find('\t');
    if (line.empty() || tab == std::string::npos) continue;
    entries.push_back({line.substr(0, tab), line.substr(tab + 1)});
  }
  return entries;
}

}  // namespace

TEST_CASE("FormatFromPath and ToString", "[io]") {
  CHECK(FormatFromPath("a/b.mesh") == MeshFormat::kMedit);
  CHECK(FormatFromPath("x.MSH") == MeshFormat::kGmsh41);
  CHECK(FormatFromPath("x.vtk") == MeshFormat::kVtkLegacy);
  CHECK(FormatFromPath("x.vtu") == MeshFormat::kVtu);
  CHECK(FormatFromPath("x.node") == MeshFormat::kTetGen);
  CHECK(FormatFromPath("x.ele") == MeshFormat::kTetGen);
  CHECK_THROWS_AS(FormatFromPath("x.stl"), Error);
  CHECK_THROWS_WITH(FormatFromPath("dir/x"), Catch::Contains("dir/x") && Catch::Contains("unknown mesh file extension"));
  std::set<std::string> names;
  for (MeshFormat f : {MeshFormat::kMedit, MeshFormat::kGmsh22, MeshFormat::kGmsh41, MeshFormat::kVtkLegacy,
                       MeshFormat::kVtu, MeshFormat::kTetGen})
    names.insert(ToString(f));
  CHECK(names.size() == 6);
}

TEST_CASE("text layer: doubles round trip bit-exactly", "[io]") {
  const double values[] = {0.1, -0.0, 1.0 / 3.0, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308,
                           -123456789.123456789, 1e21, 6.02214076e23, std::nextafter(1.0, 2.0)};
  TextWriter out;
  for (double v : values) out << v << ' ';
  const std::string text = out.Take();
  TextReader in("mem", text);
  for (double v : values) {
    const double r = in.Double("a number");
    CHECK(std::memcmp(&r, &v, sizeof v) == 0);
  }
  CHECK(in.AtEnd());
}

TEST_CASE("text layer: errors name the file and line", "[io]") {
  const std::string text = "1 2\n# comment\n  3 x4\n";
  TextReader in("f.txt", text);
  in.SetCommentChar('#');
  CHECK(in.Int("a") == 1);
  CHECK(in.Int("a") == 2);
  CHECK(in.Int("a") == 3);
  CHECK(in.Line() == 3);
  CHECK_THROWS_WITH(in.Int("4 vertex indices"), "f.txt:3: expected 4 vertex indices, got \"x4\"");
  CHECK_THROWS_WITH(in.Token("more"), Catch::StartsWith("f.txt:") && Catch::Contains("unexpected end of file"));
}

TEST_CASE("reads the sample cube in every format", "[io]") {
  struct Sample {
    const char* file;
    bool tags, vertex_tags;
  };
  const Sample samples[] = {{"cube.mesh", true, true},   {"cube22.msh", true, false}, {"cube41.msh", true, false},
                            {"cube.vtk", true, true},    {"cube51.vtk", true, false}, {"cube.vtu", true, true},
                            {"cube.node", true, true},   {"cube.ele", true, true},    {"cube0.ele", false, false}};
  for (const Sample& s : samples) {
    INFO(s.file);
    BuildReport report;
    const TetMesh m = ReadMesh(kData + "/" + s.file, &report);
    CHECK(m.CheckConsistency().empty());
    CHECK(m.NumVertices() == 8);
    CHECK(m.NumTets() == 6);
    CHECK(m.Volume() == Approx(1.0));
    CHECK_FALSE(report.flipped_all);
    CHECK(m.NumBoundaryFaces() == 12);
    // Region 1 is the half x > y of the cube.
    for (Index t = 0; t < m.NumTets(); ++t) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const auto& p : m.TetPoints(t)) c += p / 4;
      CHECK(m.Region(t) == (c.x() > c.y() ? 1 : 2));
    }
    for (Index b = 0; b < m.NumBoundaryFaces(); ++b) {
      const FaceRef f = m.Boundary(b).face;
      CHECK(m.Boundary(b).tag == (s.tags ? CubeSide(m, m.FaceVertices(FaceTet(f), FaceCorner(f))) : 0));
    }
    CHECK(m.Interfaces().size() == (s.tags ? 2u : 0u));
    for (const TaggedTriangle& t : m.Interfaces()) {
      CHECK(t.tag == 10);
      for (Index v : t.v) CHECK(m.Point(v).x() == m.Point(v).y());
    }
    for (Index v = 0; v < m.NumVertices(); ++v)
      CHECK(m.VertexTag(v) == (s.vertex_tags ? (m.Point(v).z() == 0 ? 1 : 2) : 0));
  }
}

TEST_CASE("round trip through every writer", "[io]") {
  const TetMesh original = JitteredGrid(3, 42);
  REQUIRE(original.NumTets() == 6 * 27);
  REQUIRE(original.Interfaces().size() > 0);
  const fs::path dir = TempDir("roundtrip");
  struct Case {
    const char* name;
    bool gmsh22, vertex_tags, same_order;
  };
  const Case cases[] = {{"m.mesh", false, true, true}, {"m41.msh", false, false, false}, {"m22.msh", true, false, false},
                        {"m.vtk", false, true, true},  {"m.vtu", false, true, true},     {"m.node", false, true, true}};
  for (const Case& c : cases) {
    INFO(c.name);
    WriteOptions options;
    options.gmsh22 = c.gmsh22;
    const std::string path = (dir / c.name).string();
    WriteMesh(original, path, options);
    if (std::string(c.name).find(".msh") != std::string::npos)
      CHECK(Slurp(path).substr(0, 16) == std::string("$MeshFormat\n") + (c.gmsh22 ? "2.2 " : "4.1 "));
    const TetMesh back = ReadMesh(path);
    REQUIRE(back.NumVertices() == original.NumVertices());
    for (Index v = 0; v < back.NumVertices(); ++v) {
      REQUIRE(test::BitEqual(back.Point(v), original.Point(v)));
      CHECK(back.VertexTag(v) == (c.vertex_tags ? original.VertexTag(v) : 0));
    }
    CHECK(TetsWithRegions(back) == TetsWithRegions(original));
    if (c.same_order)
      for (Index t = 0; t < back.NumTets(); ++t) CHECK(back.TetVertices(t) == original.TetVertices(t));
    CHECK(BoundaryTags(back) == BoundaryTags(original));
    CHECK(InterfaceTags(back) == InterfaceTags(original));
  }
  // Gmsh 4.1 and 2.2 files describe the same mesh.
  const TetMesh a = ReadMesh((dir / "m41.msh").string());
  const TetMesh b = ReadMesh((dir / "m22.msh").string());
  CHECK(TetsWithRegions(a) == TetsWithRegions(b));
  CHECK(BoundaryTags(a) == BoundaryTags(b));
  // Nothing but the outputs is left in the directory.
  CHECK(FileNames(dir) == std::vector<std::string>{"m.ele", "m.face", "m.mesh", "m.node", "m.vtk", "m.vtu",
                                                   "m22.msh", "m41.msh"});
  fs::remove_all(dir);
}

TEST_CASE("cell fields are written as VTK cell data", "[io]") {
  const TetMesh mesh = JitteredGrid(2, 7);
  const fs::path dir = TempDir("fields");
  WriteOptions options;
  CellField field{"min dihedral", {}};
  for (Index t = 0; t < mesh.NumTets(); ++t) field.values.push_back(0.25 * t + 1.0 / 7.0);
  options.cell_fields.push_back(field);
  const std::size_t ncells = mesh.NumTets() + mesh.NumBoundaryFaces() + mesh.Interfaces().size();

  WriteMesh(mesh, (dir / "f.vtu").string(), options);
  const std::string vtu = Slurp(dir / "f.vtu");
  const std::size_t at = vtu.find("Name=\"min dihedral\"");
  REQUIRE(at != std::string::npos);
  {
    const std::size_t begin = vtu.find('>', at) + 1;
    const std::string body = vtu.substr(begin, vtu.find('<', begin) - begin);
    TextReader in("f.vtu", body);
    std::vector<double> values;
    while (!in.AtEnd()) values.push_back(in.Double("a value"));
    REQUIRE(values.size() == ncells);
    for (Index t = 0; t < mesh.NumTets(); ++t) CHECK(values[t] == field.values[t]);
    // A boundary triangle carries the value of its tet.
    const FaceRef f0 = mesh.Boundary(0).face;
    CHECK(values[mesh.NumTets()] == field.values[FaceTet(f0)]);
  }

  WriteMesh(mesh, (dir / "f.vtk").string(), options);
  const std::string vtk = Slurp(dir / "f.vtk");
  CHECK(vtk.find("SCALARS min_dihedral double 1") != std::string::npos);
  CHECK(vtk.find("CELL_DATA " + std::to_string(ncells) + "\n") != std::string::npos);
  // The fields do not disturb reading back.
  CHECK(TetsWithRegions(ReadMesh((dir / "f.vtk").string())) == TetsWithRegions(mesh));
  CHECK(TetsWithRegions(ReadMesh((dir / "f.vtu").string())) == TetsWithRegions(mesh));

  // A field of the wrong length is an error and writes nothing.
  options.cell_fields[0].values.pop_back();
  CHECK_THROWS_WITH(WriteMesh(mesh, (dir / "g.vtu").string(), options), Catch::Contains("min dihedral"));
  CHECK_FALSE(fs::exists(dir / "g.vtu"));
  fs::remove_all(dir);
}

TEST_CASE("writes are atomic", "[io]") {
  const TetMesh mesh = JitteredGrid(1, 3);
  const fs::path dir = TempDir("atomic");
  const std::string path = (dir / "a.mesh").string();
  {
    std::ofstream old(path);
    old << "old contents\n";
  }
  WriteMesh(mesh, path);
  CHECK(FileNames(dir) == std::vector<std::string>{"a.mesh"});
  CHECK(ReadMesh(path).NumTets() == mesh.NumTets());

  // A failed write leaves the old file as it was and no temporary file.
  WriteOptions bad;
  bad.cell_fields.push_back({"x", {1.0}});
  const std::string before = Slurp(path);
  CHECK_THROWS_AS(WriteMesh(mesh, (dir / "a.vtu").string(), bad), Error);
  CHECK(Slurp(path) == before);
  CHECK(FileNames(dir) == std::vector<std::string>{"a.mesh"});

  CHECK_THROWS_WITH(WriteMesh(mesh, (dir / "missing" / "b.mesh").string()),
                    Catch::Contains("missing/b.mesh") && Catch::Contains("cannot create"));
  CHECK(FileNames(dir) == std::vector<std::string>{"a.mesh"});
  fs::remove_all(dir);
}

TEST_CASE("every hostile file gives a one-line error naming the file", "[io][bad]") {
  const std::vector<Manifest> manifest = ReadManifest();
  REQUIRE(manifest.size() >= 40);
  for (const Manifest& e : manifest) {
    INFO(e.file << " should fail with: " << e.expected);
    const fs::path p = fs::path(kData) / "bad" / e.file;
    REQUIRE(fs::exists(p));
    const std::string ext = p.extension().string();
    // TetGen errors may name the companion .node/.ele/.face file.
    const std::string name = (ext == ".node" || ext == ".ele") ? p.stem().string() : p.filename().string();
    std::string message;
    try {
      ReadAnyMesh(p.string());
    } catch (const Error& err) {
      message = err.what();
    }
    INFO("message: " << message);
    CHECK_FALSE(message.empty());
    CHECK(message.find(name) != std::string::npos);
    CHECK(message.find(e.expected) != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);
  }
}

TEST_CASE("the hostile corpus manifest covers every file", "[io][bad]") {
  std::set<std::string> listed_stems, listed;
  for (const Manifest& e : ReadManifest()) {
    listed.insert(e.file);
    listed_stems.insert(fs::path(e.file).stem().string());
  }
  for (const std::string& name : FileNames(fs::path(kData) / "bad")) {
    if (name == "EXPECTED.txt") continue;
    const fs::path p(name);
    const std::string ext = p.extension().string();
    const bool tetgen_part = ext == ".node" || ext == ".ele" || ext == ".face";
    INFO(name);
    CHECK((listed.count(name) == 1 || (tetgen_part && listed_stems.count(p.stem().string()) == 1)));
  }
}
