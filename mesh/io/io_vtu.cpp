// VTK XML unstructured grids (.vtu) with inline ASCII DataArrays.
//
//   <VTKFile type="UnstructuredGrid" version="0.1" ...>
//    <UnstructuredGrid>
//     <Piece NumberOfPoints="n" NumberOfCells="m">
//      <PointData>, <CellData>   named DataArrays, one value per point/cell
//      <Points>   one DataArray with NumberOfComponents="3"
//      <Cells>    DataArrays "connectivity", "offsets" (end of each cell),
//                 "types"
//
// Point indices are 0-based; several pieces are concatenated. Binary and
// appended data are rejected. See vtk_cells.h for the cells and tag
// arrays. The writer writes tets, hexes, triangles, quads, an Int32 cell
// array "tag" (cell region / face tag), the cell fields as Float64, and
// "vertex_tag" point data if any tag is set.
#include <algorithm>
#include <charconv>
#include <string>
#include <vector>

#include "mesh/io/mesh_formats.h"
#include "mesh/io/text_reader.h"
#include "mesh/io/text_writer.h"
#include "mesh/io/vtk_cells.h"
#include "mesh/io/xml_escape.h"
#include "mesh/io/xml_scanner.h"

namespace tetopt {
namespace {

struct Piece {
  std::int64_t num_points = 0, num_cells = 0;
  int line = 0;
  std::vector<Eigen::Vector3d> points;
  bool have_points = false;
  std::vector<std::int64_t> offsets;
  bool have_offsets = false;
  VtkCells cells;
  bool have_connectivity = false, have_types = false;
  std::vector<VtkIntArray> cell_arrays;
  std::vector<int> vertex_tags;
};

std::int64_t ReadCountAttribute(const XmlScanner& xml, const XmlTag& tag, std::string_view key,
                                std::size_t text_size) {
  const std::string_view s = tag.Attribute(key);
  std::int64_t v = -1;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || v < 0)
    xml.Fail(tag.line, "Piece needs a non-negative " + std::string(key) + ", got " + TextReader::Quote(s));
  // Every point or cell needs at least two bytes of text.
  if (v > static_cast<std::int64_t>(text_size / 2) || v > INT32_MAX)
    xml.Fail(tag.line, "header claims " + std::to_string(v) + " " + std::string(key == "NumberOfPoints" ? "points" : "cells") +
                           " but the file has only " + std::to_string(text_size) + " bytes");
  return v;
}

int ReadIntValue(TextReader& in, std::string_view what) {
  const std::string_view token = in.PeekToken();
  const double v = in.Double(what);
  if (!(v >= INT32_MIN && v <= INT32_MAX) || v != static_cast<double>(static_cast<int>(v)))
    in.Fail(TextReader::Expected(what, token));
  return static_cast<int>(v);
}

// Parses the ASCII content of a DataArray according to its place.
void ReadDataArray(const XmlScanner& xml, const XmlTag& array, std::string_view parent,
                   std::string_view content, int content_line, const std::string& path, Piece& p) {
  const std::string_view format = array.Attribute("format", "ascii");
  if (format != "ascii")
    xml.Fail(array.line, "only format=\"ascii\" DataArrays are supported, got " + TextReader::Quote(format));
  const std::string_view name = array.Attribute("Name");
  const std::string_view ncomp = array.Attribute("NumberOfComponents", "1");
  TextReader in(path, content, content_line);
  if (parent == "Points") {
    if (ncomp != "3") xml.Fail(array.line, "Points need NumberOfComponents=\"3\", got " + TextReader::Quote(ncomp));
    in.CheckFits(p.num_points, 3, "points");
    p.points.resize(p.num_points);
    for (Eigen::Vector3d& q : p.points)
      for (int k = 0; k < 3; ++k) q[k] = in.Coordinate("3 point coordinates");
    p.have_points = true;
  } else if (parent == "Cells" && name == "connectivity") {
    while (!in.AtEnd()) p.cells.connectivity.push_back(in.VertexIndex("a point index", p.num_points, 0));
    p.have_connectivity = true;
  } else if (parent == "Cells" && name == "offsets") {
    while (!in.AtEnd()) p.offsets.push_back(in.Int64("a cell offset"));
    p.have_offsets = true;
  } else if (parent == "Cells" && name == "types") {
    while (!in.AtEnd()) {
      const int type = in.Int("a cell type");
      const std::string why = VtkRejectedCellType(type);
      if (!why.empty()) in.Fail("cell " + std::to_string(p.cells.types.size()) + ": " + why);
      p.cells.types.push_back(type);
    }
    p.have_types = true;
  } else if ((parent == "CellData" || parent == "PointData") && ncomp == "1" && IsVtkTagArray(name)) {
    std::vector<int> values;
    while (!in.AtEnd()) values.push_back(ReadIntValue(in, "an integer " + std::string(name) + " value"));
    const std::int64_t expected = parent == "CellData" ? p.num_cells : p.num_points;
    if (static_cast<std::int64_t>(values.size()) != expected)
      xml.Fail(array.line, "DataArray " + std::string(name) + " has " + std::to_string(values.size()) +
                               " values, expected " + std::to_string(expected));
    if (parent == "CellData") {
      p.cell_arrays.push_back({std::string(name), std::move(values)});
    } else if (name == kVertexTagArray) {
      p.vertex_tags = std::move(values);
    }
  }
  if (parent == "Points" && !in.AtEnd()) in.Fail("more than " + std::to_string(p.num_points) + " points");
}

// Checks a finished piece and appends it to `out`.
void AppendPiece(const XmlScanner& xml, const std::string& path, Piece& p, MeshData& out, bool& any_vertex_tags) {
  if (!p.have_points && p.num_points > 0) xml.Fail(p.line, "Piece has no Points DataArray");
  if (!p.have_connectivity || !p.have_offsets || !p.have_types) {
    if (p.num_cells > 0) xml.Fail(p.line, "Piece needs connectivity, offsets and types DataArrays");
  }
  std::vector<std::int64_t>& off = p.offsets;
  if (static_cast<std::int64_t>(off.size()) == p.num_cells + 1 && !off.empty() && off[0] == 0) off.erase(off.begin());
  if (static_cast<std::int64_t>(off.size()) != p.num_cells || static_cast<std::int64_t>(p.cells.types.size()) != p.num_cells)
    xml.Fail(p.line, "Piece has " + std::to_string(p.num_cells) + " cells but " + std::to_string(off.size()) +
                         " offsets and " + std::to_string(p.cells.types.size()) + " types");
  std::int64_t prev = 0;
  for (std::size_t c = 0; c < off.size(); ++c) {
    if (off[c] < prev || off[c] > static_cast<std::int64_t>(p.cells.connectivity.size()))
      xml.Fail(p.line, "cell " + std::to_string(c) + " has a bad offset " + std::to_string(off[c]));
    prev = off[c];
  }
  if (prev != static_cast<std::int64_t>(p.cells.connectivity.size()))
    xml.Fail(p.line, "the last offset is " + std::to_string(prev) + " but connectivity has " +
                         std::to_string(p.cells.connectivity.size()) + " entries");
  p.cells.offsets.insert(p.cells.offsets.end(), off.begin(), off.end());
  const Index point_offset = static_cast<Index>(out.points.size());
  AppendVtkCells(p.cells, p.cell_arrays, point_offset, out, [&](std::size_t cell, const std::string& message) {
    throw Error(path + ":" + std::to_string(p.line) + ": cell " + std::to_string(cell) + ": " + message);
  });
  out.points.insert(out.points.end(), p.points.begin(), p.points.end());
  any_vertex_tags = any_vertex_tags || !p.vertex_tags.empty();
  if (p.vertex_tags.empty()) p.vertex_tags.assign(p.points.size(), 0);
  out.vertex_tags.insert(out.vertex_tags.end(), p.vertex_tags.begin(), p.vertex_tags.end());
}

}  // namespace

MeshData ReadVtu(const std::string& path, std::string_view text) {
  XmlScanner xml(path, text);
  XmlTag tag;
  std::vector<std::string_view> stack;
  MeshData out;
  bool any_vertex_tags = false, have_root = false;
  Piece piece;
  XmlTag array;  // the open DataArray, if stack.back() == "DataArray"
  std::string_view array_parent;
  while (xml.Next(tag)) {
    if (tag.kind == XmlTag::Kind::kEnd) {
      if (stack.empty() || stack.back() != tag.name)
        xml.Fail(tag.line, "unexpected </" + std::string(tag.name) + ">");
      stack.pop_back();
      if (tag.name == "DataArray") {
        ReadDataArray(xml, array, array_parent, xml.Text(), xml.TextLine(), path, piece);
      } else if (tag.name == "Piece") {
        AppendPiece(xml, path, piece, out, any_vertex_tags);
      }
      continue;
    }
    if (!have_root) {
      if (tag.name != "VTKFile") xml.Fail(tag.line, "not a VTK XML file: expected <VTKFile>, got <" + std::string(tag.name) + ">");
      have_root = true;
      const std::string_view type = tag.Attribute("type");
      if (type != "UnstructuredGrid")
        xml.Fail(tag.line, "only UnstructuredGrid VTK files are supported, got type=" + TextReader::Quote(type));
      const std::string_view version = tag.Attribute("version", "0.1");
      if (version != "0.1" && version != "1.0" && version != "2.0" && version != "2.1" && version != "2.2")
        xml.Fail(tag.line, "unsupported VTKFile version " + TextReader::Quote(version));
    }
    if (tag.name == "AppendedData") xml.Fail(tag.line, "appended data is not supported (use ascii DataArrays)");
    if (tag.name == "Piece") {
      // A nested Piece would reset the open one, which its end tag then appends twice.
      if (std::find(stack.begin(), stack.end(), "Piece") != stack.end())
        xml.Fail(tag.line, "<Piece> inside another <Piece>");
      piece = Piece{};
      piece.line = tag.line;
      piece.num_points = ReadCountAttribute(xml, tag, "NumberOfPoints", text.size());
      piece.num_cells = ReadCountAttribute(xml, tag, "NumberOfCells", text.size());
    }
    if (tag.name == "DataArray") {
      array_parent = stack.empty() ? std::string_view() : stack.back();
      array = tag;
      if (tag.kind == XmlTag::Kind::kEmpty)
        ReadDataArray(xml, array, array_parent, {}, tag.line, path, piece);
    }
    if (tag.kind == XmlTag::Kind::kStart) stack.push_back(tag.name);
  }
  if (!have_root) xml.Fail(1, "not a VTK XML file: no <VTKFile> element");
  if (!stack.empty()) xml.Fail(tag.line, "unexpected end of file inside <" + std::string(stack.back()) + ">");
  if (!any_vertex_tags) out.vertex_tags.clear();
  return out;
}

namespace {

void Open(TextWriter& out, std::string_view type, std::string_view name, int components) {
  out << "        <DataArray type=\"" << type << '"';
  if (!name.empty()) {
    out << " Name=\"" << XmlEscape(name) << '"';
  }
  if (components != 1) out << " NumberOfComponents=\"" << components << '"';
  out << " format=\"ascii\">\n";
}

constexpr std::string_view kClose = "        </DataArray>\n";

}  // namespace

std::string WriteVtu(const MeshOutput& m, const std::vector<CellField>& fields) {
  const MeshData& d = m.data;
  const VtkCells cells = MakeVtkCells(d);
  const std::size_t nc = cells.NumCells();
  TextWriter out;
  out.Reserve(64 * d.points.size() + 48 * nc * (1 + fields.size()) + 1024);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << d.points.size() << "\" NumberOfCells=\"" << nc << "\">\n";
  bool any_vertex_tag = false;
  for (int t : d.vertex_tags) any_vertex_tag = any_vertex_tag || t != 0;
  if (any_vertex_tag) {
    out << "      <PointData Scalars=\"" << kVertexTagArray << "\">\n";
    Open(out, "Int32", kVertexTagArray, 1);
    for (int t : d.vertex_tags) out << t << '\n';
    out << kClose << "      </PointData>\n";
  }
  out << "      <CellData Scalars=\"" << kWrittenTagArray << "\">\n";
  Open(out, "Int32", kWrittenTagArray, 1);
  for (std::size_t t = 0; t < d.tets.size(); ++t) out << (d.regions.empty() ? 0 : d.regions[t]) << '\n';
  for (std::size_t h = 0; h < d.hexes.size(); ++h) out << (d.hex_regions.empty() ? 0 : d.hex_regions[h]) << '\n';
  for (const TaggedTriangle& t : d.triangles) out << t.tag << '\n';
  for (const TaggedQuad& q : d.quads) out << q.tag << '\n';
  out << kClose;
  for (const CellField& f : fields) {
    Open(out, "Float64", f.name, 1);
    for (double v : PerVtkCell(f.values, m.triangle_tet, m.quad_hex, d.tets.size())) out << v << '\n';
    out << kClose;
  }
  out << "      </CellData>\n      <Points>\n";
  Open(out, "Float64", "", 3);
  for (const Eigen::Vector3d& p : d.points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  out << kClose << "      </Points>\n      <Cells>\n";
  Open(out, "Int64", "connectivity", 1);
  for (std::size_t c = 0; c < nc; ++c) {
    for (std::int64_t i = cells.offsets[c]; i < cells.offsets[c + 1]; ++i) {
      if (i > cells.offsets[c]) out << ' ';
      out << cells.connectivity[i];
    }
    out << '\n';
  }
  out << kClose;
  Open(out, "Int64", "offsets", 1);
  for (std::size_t c = 1; c <= nc; ++c) out << cells.offsets[c] << '\n';
  out << kClose;
  Open(out, "UInt8", "types", 1);
  for (int t : cells.types) out << t << '\n';
  out << kClose << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return out.Take();
}

}  // namespace tetopt
