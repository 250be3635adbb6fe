// TetGen .node / .ele / .face ASCII files. '#' starts a comment.
//
//   .node: "n 3 nattr nmarkers", then n lines "i x y z [attrs] [marker]"
//   .ele:  "m 4 nattr", then m lines "i a b c d [attrs]"
//   .face: "k nmarkers", then k lines "i a b c [marker] [anything]"
//
// Numbering starts at 0 or 1, as the first point of the .node says, and is
// consecutive. Point markers are vertex tags, the first tet attribute (an
// integral number) is the region, face markers are triangle tags. Faces
// with marker 0 are dropped: TetGen writes interior faces (-f) with 0, and
// an untagged boundary face gets tag 0 anyway.
#include <filesystem>
#include <optional>
#include <string>

#include "mesh/io/mesh_formats.h"
#include "mesh/io/text_reader.h"
#include "mesh/io/text_writer.h"

namespace tetopt {
namespace {

constexpr int kWriteBase = 1;  // TetGen's default numbering

// Reads an item number that must be `expected`.
void ExpectNumber(TextReader& in, std::int64_t expected, std::string_view what) {
  const std::int64_t i = in.Int64(what);
  if (i != expected)
    in.Fail(std::string(what) + " " + std::to_string(i) + " out of sequence, expected " + std::to_string(expected));
}

// Reads the .node file; returns the numbering base.
int ReadNode(const std::string& path, std::string_view text, MeshData& d) {
  TextReader in(path, text);
  in.SetCommentChar('#');
  const std::int64_t n = in.Int64("a number of points");
  const int dim = in.Int("a dimension");
  const int nattr = in.Int("a number of attributes", 0, 1 << 20);
  const int nmarkers = in.Int("a number of boundary markers", 0, 1);
  if (dim != 3) in.Fail("only 3-D points are supported, got dimension " + std::to_string(dim));
  if (n < 0) in.Fail("negative number of points: " + std::to_string(n));
  in.CheckFits(n, 4 + nattr + nmarkers, "points");
  d.points.resize(n);
  if (nmarkers) d.vertex_tags.resize(n);
  int base = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    if (i == 0) {
      const std::int64_t first = in.Int64("a point number");
      if (first != 0 && first != 1) in.Fail("the first point number must be 0 or 1, got " + std::to_string(first));
      base = static_cast<int>(first);
    } else {
      ExpectNumber(in, base + i, "point number");
    }
    for (int k = 0; k < 3; ++k) d.points[i][k] = in.Coordinate("3 point coordinates");
    for (int a = 0; a < nattr; ++a) in.Double("a point attribute");
    if (nmarkers) d.vertex_tags[i] = in.Int("a boundary marker");
  }
  if (!in.AtEnd()) in.Fail(TextReader::Expected("the end of the file", in.PeekToken()) + " (more points than the header says?)");
  return base;
}

// An attribute that must be an integer (TetGen writes region numbers as
// integers or as floating-point numbers with an integral value).
int IntegralAttribute(TextReader& in, std::string_view what) {
  const std::string_view token = in.PeekToken();
  const double v = in.Double(what);
  if (!(v >= INT32_MIN && v <= INT32_MAX) || v != static_cast<double>(static_cast<int>(v)))
    in.Fail(TextReader::Expected(what, token));
  return static_cast<int>(v);
}

void ReadEle(const std::string& path, std::string_view text, int base, MeshData& d) {
  TextReader in(path, text);
  in.SetCommentChar('#');
  const std::int64_t m = in.Int64("a number of tetrahedra");
  const int corners = in.Int("a number of nodes per tetrahedron");
  const int nattr = in.Int("a number of attributes", 0, 1 << 20);
  if (corners == 10) in.Fail("second-order tetrahedra (10 nodes) are not supported");
  if (corners != 4) in.Fail("expected 4 nodes per tetrahedron, got " + std::to_string(corners));
  if (m < 0) in.Fail("negative number of tetrahedra: " + std::to_string(m));
  in.CheckFits(m, 5 + nattr, "tetrahedra");
  const std::int64_t nv = static_cast<std::int64_t>(d.points.size());
  d.tets.resize(m);
  if (nattr) d.regions.resize(m);
  int tet_base = 0;
  for (std::int64_t i = 0; i < m; ++i) {
    if (i == 0) {
      const std::int64_t first = in.Int64("a tetrahedron number");
      if (first != 0 && first != 1) in.Fail("the first tetrahedron number must be 0 or 1, got " + std::to_string(first));
      tet_base = static_cast<int>(first);
    } else {
      ExpectNumber(in, tet_base + i, "tetrahedron number");
    }
    for (int k = 0; k < 4; ++k) d.tets[i][k] = in.VertexIndex("4 vertex indices", nv, base);
    for (int a = 0; a < nattr; ++a) {
      if (a == 0) {
        d.regions[i] = IntegralAttribute(in, "an integral region attribute");
      } else {
        in.Double("a tetrahedron attribute");
      }
    }
  }
  if (!in.AtEnd())
    in.Fail(TextReader::Expected("the end of the file", in.PeekToken()) + " (more tetrahedra than the header says?)");
}

void ReadFace(const std::string& path, std::string_view text, int base, MeshData& d) {
  TextReader in(path, text);
  in.SetCommentChar('#');
  const std::int64_t k = in.Int64("a number of faces");
  const int nmarkers = in.Int("a number of boundary markers", 0, 1);
  if (k < 0) in.Fail("negative number of faces: " + std::to_string(k));
  in.CheckFits(k, 4 + nmarkers, "faces");
  in.SkipLine();
  const std::int64_t nv = static_cast<std::int64_t>(d.points.size());
  for (std::int64_t i = 0; i < k; ++i) {
    in.Int64("a face number");
    TaggedTriangle t;
    for (int c = 0; c < 3; ++c) t.v[c] = in.VertexIndex("3 vertex indices", nv, base);
    if (nmarkers) t.tag = in.Int("a boundary marker");
    if (t.tag != 0) d.triangles.push_back(t);
    in.SkipLine();  // e.g. the adjacent tets written by -nn
  }
}

}  // namespace

TetGenPaths TetGenPathsOf(const std::string& path) {
  std::filesystem::path p(path);
  p.replace_extension();
  const std::string base = p.string();
  return {base + ".node", base + ".ele", base + ".face"};
}

MeshData ReadTetGen(const TetGenPaths& paths) {
  const std::string node = ReadFileText(paths.node);
  const std::string ele = ReadFileText(paths.ele);
  std::optional<std::string> face;
  std::error_code ec;
  if (std::filesystem::exists(paths.face, ec)) face = ReadFileText(paths.face);
  return ReadTetGen(paths, node, ele, face);
}

MeshData ReadTetGen(const TetGenPaths& paths, std::string_view node, std::string_view ele,
                    std::optional<std::string_view> face) {
  MeshData d;
  const int base = ReadNode(paths.node, node, d);
  ReadEle(paths.ele, ele, base, d);
  if (face) ReadFace(paths.face, *face, base, d);
  return d;
}

TetGenTexts WriteTetGen(const MeshData& d) {
  TetGenTexts files;
  {
    TextWriter out;
    out.Reserve(72 * d.points.size() + 64);
    out << d.points.size() << " 3 0 1\n";
    for (std::size_t i = 0; i < d.points.size(); ++i) {
      const Eigen::Vector3d& p = d.points[i];
      out << i + kWriteBase << ' ' << p[0] << ' ' << p[1] << ' ' << p[2] << ' '
          << (d.vertex_tags.empty() ? 0 : d.vertex_tags[i]) << '\n';
    }
    files.node = out.Take();
  }
  {
    TextWriter out;
    out.Reserve(48 * d.tets.size() + 64);
    out << d.tets.size() << " 4 1\n";
    for (std::size_t i = 0; i < d.tets.size(); ++i) {
      const Tet& t = d.tets[i];
      out << i + kWriteBase << ' ' << t[0] + kWriteBase << ' ' << t[1] + kWriteBase << ' ' << t[2] + kWriteBase
          << ' ' << t[3] + kWriteBase << ' ' << (d.regions.empty() ? 0 : d.regions[i]) << '\n';
    }
    files.ele = out.Take();
  }
  {
    TextWriter out;
    out.Reserve(40 * d.triangles.size() + 64);
    out << d.triangles.size() << " 1\n";
    for (std::size_t i = 0; i < d.triangles.size(); ++i) {
      const TaggedTriangle& t = d.triangles[i];
      out << i + kWriteBase << ' ' << t.v[0] + kWriteBase << ' ' << t.v[1] + kWriteBase << ' '
          << t.v[2] + kWriteBase << ' ' << t.tag << '\n';
    }
    files.face = out.Take();
  }
  return files;
}

}  // namespace tetopt
