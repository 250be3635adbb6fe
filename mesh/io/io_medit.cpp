// Medit .mesh ASCII: keyword sections, 1-based indices, an integer
// reference after every entity (vertex tag, triangle tag, tet region).
//
//   MeshVersionFormatted 2
//   Dimension 3
//   Vertices      n   then n lines  x y z ref
//   Triangles     n   then n lines  a b c ref
//   Tetrahedra    n   then n lines  a b c d ref
//   Quadrilaterals n  then n lines  a b c d ref
//   Hexahedra     n   then n lines  a..h ref (VTK corner order, mesh/core/hex_mesh.h)
//   End
//
// '#' starts a comment. Other keyword sections (Edges, Corners, Normals,
// ...) are skipped: their data are numbers up to the next keyword.
#include <string>

#include "mesh/io/mesh_formats.h"
#include "mesh/io/text_reader.h"
#include "mesh/io/text_writer.h"

namespace tetopt {
namespace {

constexpr int kBase = 1;  // Medit numbers vertices from 1

// Skips the numbers of a section we do not use, up to the next keyword.
void SkipSection(TextReader& in) {
  while (!in.AtEnd() && LooksNumeric(in.PeekToken())) in.Token("a number");
}

void ReadVertices(TextReader& in, MeshData& d) {
  const int n = in.Count("vertices", 4);
  d.points.resize(n);
  d.vertex_tags.resize(n);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d& p = d.points[i];
    for (int k = 0; k < 3; ++k) p[k] = in.Coordinate("3 vertex coordinates");
    d.vertex_tags[i] = in.Int("a vertex reference");
  }
}

void ReadTriangles(TextReader& in, MeshData& d) {
  const int n = in.Count("triangles", 4);
  const std::int64_t nv = static_cast<std::int64_t>(d.points.size());
  d.triangles.resize(n);
  for (int i = 0; i < n; ++i) {
    TaggedTriangle& t = d.triangles[i];
    for (int k = 0; k < 3; ++k) t.v[k] = in.VertexIndex("3 vertex indices", nv, kBase);
    t.tag = in.Int("a triangle reference");
  }
}

void ReadTetrahedra(TextReader& in, MeshData& d) {
  const int n = in.Count("tetrahedra", 5);
  const std::int64_t nv = static_cast<std::int64_t>(d.points.size());
  d.tets.resize(n);
  d.regions.resize(n);
  for (int i = 0; i < n; ++i) {
    Tet& t = d.tets[i];
    for (int k = 0; k < 4; ++k) t[k] = in.VertexIndex("4 vertex indices", nv, kBase);
    d.regions[i] = in.Int("a tetrahedron reference");
  }
}

void ReadQuadrilaterals(TextReader& in, MeshData& d) {
  const int n = in.Count("quadrilaterals", 5);
  const std::int64_t nv = static_cast<std::int64_t>(d.points.size());
  d.quads.resize(n);
  for (int i = 0; i < n; ++i) {
    TaggedQuad& q = d.quads[i];
    for (int k = 0; k < 4; ++k) q.v[k] = in.VertexIndex("4 vertex indices", nv, kBase);
    q.tag = in.Int("a quadrilateral reference");
  }
}

void ReadHexahedra(TextReader& in, MeshData& d) {
  const int n = in.Count("hexahedra", 9);
  const std::int64_t nv = static_cast<std::int64_t>(d.points.size());
  d.hexes.resize(n);
  d.hex_regions.resize(n);
  for (int i = 0; i < n; ++i) {
    HexCell& h = d.hexes[i];
    for (int k = 0; k < 8; ++k) h[k] = in.VertexIndex("8 vertex indices", nv, kBase);
    d.hex_regions[i] = in.Int("a hexahedron reference");
  }
}

}  // namespace

MeshData ReadMedit(const std::string& path, std::string_view text) {
  TextReader in(path, text);
  in.SetCommentChar('#');
  const std::string_view first = in.Token("MeshVersionFormatted");
  if (!EqualsIgnoreCase(first, "MeshVersionFormatted"))
    in.Fail("not a Medit ASCII file: " + TextReader::Expected("MeshVersionFormatted", first));
  const int version = in.Int("a format version");
  if (version < 1 || version > 4)
    in.Fail("unsupported MeshVersionFormatted " + std::to_string(version) + " (expected 1 to 4)");

  MeshData d;
  bool have_vertices = false, have_triangles = false, have_tets = false;
  bool have_quads = false, have_hexes = false;
  auto once = [&in](bool& seen, std::string_view name) {
    if (seen) in.Fail("duplicate " + std::string(name) + " section");
    seen = true;
  };
  auto need_vertices = [&](std::string_view name) {
    if (!have_vertices) in.Fail(std::string(name) + " section before the Vertices section");
  };
  while (!in.AtEnd()) {
    const std::string_view key = in.Token("a keyword");
    if (EqualsIgnoreCase(key, "Dimension")) {
      const int dim = in.Int("a dimension");
      if (dim != 3) in.Fail("only 3-D meshes are supported, got Dimension " + std::to_string(dim));
    } else if (EqualsIgnoreCase(key, "Vertices")) {
      once(have_vertices, "Vertices");
      ReadVertices(in, d);
    } else if (EqualsIgnoreCase(key, "Triangles")) {
      once(have_triangles, "Triangles");
      need_vertices("Triangles");
      ReadTriangles(in, d);
    } else if (EqualsIgnoreCase(key, "Tetrahedra")) {
      once(have_tets, "Tetrahedra");
      need_vertices("Tetrahedra");
      ReadTetrahedra(in, d);
    } else if (EqualsIgnoreCase(key, "End")) {
      break;
    } else if (EqualsIgnoreCase(key, "Quadrilaterals")) {
      once(have_quads, "Quadrilaterals");
      need_vertices("Quadrilaterals");
      ReadQuadrilaterals(in, d);
    } else if (EqualsIgnoreCase(key, "Hexahedra")) {
      once(have_hexes, "Hexahedra");
      need_vertices("Hexahedra");
      ReadHexahedra(in, d);
    } else if (EqualsIgnoreCase(key, "Prisms") || EqualsIgnoreCase(key, "Pyramids")) {
      in.Fail(std::string(key) + " are not supported");
    } else if (LooksNumeric(key)) {
      in.Fail(TextReader::Expected("a keyword", key) + " (does a section hold more entries than its count?)");
    } else {
      SkipSection(in);
    }
  }
  return d;
}

std::string WriteMedit(const MeshData& d) {
  TextWriter out;
  out.Reserve(64 * d.points.size() + 40 * d.tets.size() + 32 * d.triangles.size() + 256);
  out << "MeshVersionFormatted 2\nDimension 3\n";
  out << "Vertices\n" << d.points.size() << '\n';
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    const Eigen::Vector3d& p = d.points[i];
    out << p[0] << ' ' << p[1] << ' ' << p[2] << ' ' << (d.vertex_tags.empty() ? 0 : d.vertex_tags[i])
        << '\n';
  }
  // A hex mesh gets no empty tet sections; a tet mesh is written as before.
  const bool tet_sections = !d.tets.empty() || !d.triangles.empty() || d.hexes.empty();
  if (tet_sections) {
    out << "Triangles\n" << d.triangles.size() << '\n';
    for (const TaggedTriangle& t : d.triangles)
      out << t.v[0] + kBase << ' ' << t.v[1] + kBase << ' ' << t.v[2] + kBase << ' ' << t.tag << '\n';
    out << "Tetrahedra\n" << d.tets.size() << '\n';
    for (std::size_t i = 0; i < d.tets.size(); ++i) {
      const Tet& t = d.tets[i];
      out << t[0] + kBase << ' ' << t[1] + kBase << ' ' << t[2] + kBase << ' ' << t[3] + kBase << ' '
          << (d.regions.empty() ? 0 : d.regions[i]) << '\n';
    }
  }
  if (!d.hexes.empty() || !d.quads.empty()) {
    out << "Quadrilaterals\n" << d.quads.size() << '\n';
    for (const TaggedQuad& q : d.quads) {
      for (Index v : q.v) out << v + kBase << ' ';
      out << q.tag << '\n';
    }
    out << "Hexahedra\n" << d.hexes.size() << '\n';
    for (std::size_t i = 0; i < d.hexes.size(); ++i) {
      for (Index v : d.hexes[i]) out << v + kBase << ' ';
      out << (d.hex_regions.empty() ? 0 : d.hex_regions[i]) << '\n';
    }
  }
  out << "End\n";
  return out.Take();
}

}  // namespace tetopt
