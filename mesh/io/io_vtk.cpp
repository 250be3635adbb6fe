// VTK legacy ASCII unstructured grids (.vtk).
//
//   # vtk DataFile Version 3.0
//   title line
//   ASCII
//   DATASET UNSTRUCTURED_GRID
//   POINTS n double          3n coordinates
//   CELLS n size             n lines "k i1..ik" (size = sum of k + 1), or,
//                            from version 5.1, OFFSETS and CONNECTIVITY arrays
//   CELL_TYPES n             n cell types
//   CELL_DATA n / POINT_DATA n, then SCALARS, FIELD, VECTORS, ... sections
//
// Point indices are 0-based. See vtk_cells.h for the cells and tag arrays.
// The writer writes version 3.0 (readable by every VTK), tets, hexes,
// triangles, quads, an int cell array "tag" (cell region / face tag), the
// cell fields as double SCALARS, and "vertex_tag" point data if any tag is
// set.
#include <string>
#include <vector>

#include "mesh/io/mesh_formats.h"
#include "mesh/io/text_reader.h"
#include "mesh/io/text_writer.h"
#include "mesh/io/vtk_cells.h"

namespace tetopt {
namespace {

struct VtkState {
  MeshData data;
  bool have_points = false;
  VtkCells cells;
  bool have_cells = false;
  bool have_types = false;
  int types_line = 0;
  std::vector<VtkIntArray> cell_arrays;
};

// An integer array value, written as an int or an integral float.
int ReadIntValue(TextReader& in, std::string_view what) {
  const std::string_view token = in.PeekToken();
  const double v = in.Double(what);
  if (!(v >= INT32_MIN && v <= INT32_MAX) || v != static_cast<double>(static_cast<int>(v)))
    in.Fail(TextReader::Expected(what, token));
  return static_cast<int>(v);
}

void ReadPoints(TextReader& in, VtkState& s) {
  if (s.have_points) in.Fail("duplicate POINTS section");
  s.have_points = true;
  const int n = in.Count("points", 3);
  in.Token("a data type");
  s.data.points.resize(n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) s.data.points[i][k] = in.Coordinate("3 point coordinates");
}

// Reads `n` point indices into cells.connectivity.
void ReadConnectivity(TextReader& in, VtkState& s, std::int64_t n, std::string_view what) {
  const std::int64_t np = static_cast<std::int64_t>(s.data.points.size());
  for (std::int64_t i = 0; i < n; ++i) s.cells.connectivity.push_back(in.VertexIndex(what, np, 0));
}

void ReadCells(TextReader& in, VtkState& s) {
  if (s.have_cells) in.Fail("duplicate CELLS section");
  if (!s.have_points) in.Fail("CELLS section before the POINTS section");
  s.have_cells = true;
  const std::int64_t a = in.Int64("a number of cells");
  const std::int64_t b = in.Int64("a cell list size");
  if (a < 0 || b < 0) in.Fail("negative CELLS counts");
  if (EqualsIgnoreCase(in.PeekToken(), "OFFSETS")) {  // version 5.1
    in.CheckFits(a, 1, "cell offsets");  // each alone first: a + b could overflow
    in.CheckFits(b, 1, "point indices");
    in.CheckFits(a + b, 1, "cell offsets and point indices");
    if (a < 1) in.Fail("CELLS needs at least one offset");
    in.Token("OFFSETS");
    in.Token("a data type");
    s.cells.offsets.resize(a);
    for (std::int64_t i = 0; i < a; ++i) {
      s.cells.offsets[i] = in.Int64("a cell offset");
      if ((i == 0 && s.cells.offsets[0] != 0) || (i > 0 && s.cells.offsets[i] < s.cells.offsets[i - 1]) ||
          s.cells.offsets[i] > b)
        in.Fail("bad cell offset " + std::to_string(s.cells.offsets[i]));
    }
    if (s.cells.offsets.back() != b)
      in.Fail("the last cell offset is " + std::to_string(s.cells.offsets.back()) + ", expected " +
              std::to_string(b));
    const std::string_view key = in.Token("CONNECTIVITY");
    if (!EqualsIgnoreCase(key, "CONNECTIVITY")) in.Fail(TextReader::Expected("CONNECTIVITY", key));
    in.Token("a data type");
    s.cells.connectivity.reserve(b);
    ReadConnectivity(in, s, b, "a point index");
    return;
  }
  in.CheckFits(b, 1, "cell list entries");
  if (a > b) in.Fail("CELLS claims " + std::to_string(a) + " cells in a list of " + std::to_string(b));
  s.cells.offsets.reserve(a + 1);
  s.cells.connectivity.reserve(b - a);
  std::int64_t used = 0;
  for (std::int64_t c = 0; c < a; ++c) {
    const int k = in.Int("a cell size", 0, INT32_MAX);
    used += k + 1;
    if (used > b) in.Fail("cells use more than the " + std::to_string(b) + " list entries of the header");
    ReadConnectivity(in, s, k, std::to_string(k) + " point indices");
    s.cells.offsets.push_back(static_cast<std::int64_t>(s.cells.connectivity.size()));
  }
  if (used != b)
    in.Fail("cells use " + std::to_string(used) + " list entries, the header says " + std::to_string(b));
}

void ReadCellTypes(TextReader& in, VtkState& s) {
  if (s.have_types) in.Fail("duplicate CELL_TYPES section");
  if (!s.have_cells) in.Fail("CELL_TYPES section before the CELLS section");
  s.have_types = true;
  const int n = in.Count("cell types", 1);
  s.types_line = in.Line();
  if (static_cast<std::size_t>(n) != s.cells.NumCells())
    in.Fail("CELL_TYPES has " + std::to_string(n) + " entries for " + std::to_string(s.cells.NumCells()) +
            " cells");
  s.cells.types.resize(n);
  for (int c = 0; c < n; ++c) {
    s.cells.types[c] = in.Int("a cell type");
    const std::string why = VtkRejectedCellType(s.cells.types[c]);
    if (!why.empty()) in.Fail("cell " + std::to_string(c) + ": " + why);
  }
}

// Reads or skips `count` values of an attribute array.
void ReadArrayValues(TextReader& in, std::int64_t count, VtkIntArray* keep) {
  in.CheckFits(count, 1, "array values");
  if (keep) keep->values.resize(count);
  for (std::int64_t i = 0; i < count; ++i) {
    if (keep) {
      keep->values[i] = ReadIntValue(in, "an integer " + keep->name + " value");
    } else {
      in.Token("an array value");
    }
  }
}

// Skips "METADATA" and its lines, up to a blank line or the end of the file
// (version 5.1 files may put it after any array).
void SkipMetadata(TextReader& in) {
  in.Token("METADATA");
  in.SkipLine();
  for (std::string_view line = in.RestOfLine(); line.find_first_not_of(" \t") != std::string_view::npos;
       line = in.RestOfLine()) {
  }
}

// "FIELD name k" then k arrays "name components tuples type values...".
// Integer tag arrays of n tuples are kept in `arrays` if it is not null.
void ReadFieldArrays(TextReader& in, std::int64_t n, std::vector<VtkIntArray>* arrays) {
  in.Token("a field name");
  const int narrays = in.Count("field arrays", 4);
  for (int a = 0; a < narrays; ++a) {
    const std::string name(in.Token("an array name"));
    const int components = in.Int("a number of components", 1, 1 << 20);
    const std::int64_t tuples = in.Int64("a number of tuples");
    in.Token("a data type");
    if (tuples < 0) in.Fail("negative number of tuples");
    in.CheckFits(tuples, components, "array tuples");
    VtkIntArray* keep = nullptr;
    if (arrays && tuples == n && components == 1 && IsVtkTagArray(name)) {
      arrays->push_back({name, {}});
      keep = &arrays->back();
    }
    ReadArrayValues(in, tuples * components, keep);
    if (EqualsIgnoreCase(in.PeekToken(), "METADATA")) SkipMetadata(in);
  }
}

// The data sections after CELL_DATA n or POINT_DATA n (n values each).
// Integer tag arrays are kept in `arrays`; everything else is skipped.
void ReadAttributes(TextReader& in, std::int64_t n, std::vector<VtkIntArray>& arrays) {
  for (;;) {
    const std::string_view key = in.PeekToken();
    auto keep = [&](std::string_view name, std::int64_t components) -> VtkIntArray* {
      if (components != 1 || !IsVtkTagArray(name)) return nullptr;
      arrays.push_back({std::string(name), {}});
      return &arrays.back();
    };
    if (EqualsIgnoreCase(key, "SCALARS")) {
      in.Token("SCALARS");
      const std::string name(in.Token("an array name"));
      in.Token("a data type");
      const int components = in.AtLineEnd() ? 1 : in.Int("a number of components", 1, 4);
      if (EqualsIgnoreCase(in.PeekToken(), "LOOKUP_TABLE")) {
        in.Token("LOOKUP_TABLE");
        in.Token("a lookup table name");
      }
      ReadArrayValues(in, n * components, keep(name, components));
    } else if (EqualsIgnoreCase(key, "FIELD")) {
      in.Token("FIELD");
      ReadFieldArrays(in, n, &arrays);
    } else if (EqualsIgnoreCase(key, "VECTORS") || EqualsIgnoreCase(key, "NORMALS") ||
               EqualsIgnoreCase(key, "TENSORS") || EqualsIgnoreCase(key, "TENSORS6")) {
      const int per = EqualsIgnoreCase(key, "TENSORS") ? 9 : EqualsIgnoreCase(key, "TENSORS6") ? 6 : 3;
      in.Token("a section");
      in.Token("an array name");
      in.Token("a data type");
      ReadArrayValues(in, n * per, nullptr);
    } else if (EqualsIgnoreCase(key, "COLOR_SCALARS")) {
      in.Token("COLOR_SCALARS");
      in.Token("an array name");
      ReadArrayValues(in, n * in.Int("a number of values", 1, 4), nullptr);
    } else if (EqualsIgnoreCase(key, "TEXTURE_COORDINATES")) {
      in.Token("TEXTURE_COORDINATES");
      in.Token("an array name");
      const int dim = in.Int("a dimension", 1, 3);
      in.Token("a data type");
      ReadArrayValues(in, n * dim, nullptr);
    } else if (EqualsIgnoreCase(key, "LOOKUP_TABLE")) {
      in.Token("LOOKUP_TABLE");
      in.Token("a lookup table name");
      ReadArrayValues(in, 4 * static_cast<std::int64_t>(in.Count("lookup table entries", 4)), nullptr);
    } else if (EqualsIgnoreCase(key, "METADATA")) {
      SkipMetadata(in);
    } else {
      return;
    }
  }
}

// Attribute sections of the dataset level or after POINT_DATA / CELL_DATA.
void ReadDataSection(TextReader& in, VtkState& s, bool cell_data) {
  const std::int64_t n = in.Int64("a number of values");
  const std::int64_t expected = cell_data ? static_cast<std::int64_t>(s.cells.NumCells())
                                          : static_cast<std::int64_t>(s.data.points.size());
  if ((cell_data && !s.have_cells) || (!cell_data && !s.have_points))
    in.Fail(cell_data ? "CELL_DATA section before the CELLS section" : "POINT_DATA section before the POINTS section");
  if (n != expected)
    in.Fail(std::string(cell_data ? "CELL_DATA" : "POINT_DATA") + " has " + std::to_string(n) +
            " values, expected " + std::to_string(expected));
  if (cell_data) {
    ReadAttributes(in, n, s.cell_arrays);
  } else {
    std::vector<VtkIntArray> arrays;
    ReadAttributes(in, n, arrays);
    for (VtkIntArray& a : arrays)
      if (a.name == kVertexTagArray) s.data.vertex_tags = std::move(a.values);
  }
}

void ReadHeader(TextReader& in) {
  const std::string_view first = in.RestOfLine();
  constexpr std::string_view kMagic = "# vtk DataFile Version";
  if (first.size() < kMagic.size() || !EqualsIgnoreCase(first.substr(0, kMagic.size()), kMagic))
    in.Fail("not a VTK legacy file: " + TextReader::Expected("\"# vtk DataFile Version x.y\"", first));
  std::string_view version = first.substr(kMagic.size());
  while (!version.empty() && (version.front() == ' ' || version.front() == '\t')) version.remove_prefix(1);
  while (!version.empty() && (version.back() == ' ' || version.back() == '\t')) version.remove_suffix(1);
  static constexpr std::string_view kVersions[] = {"1.0", "2.0", "3.0", "4.0", "4.1", "4.2", "5.0", "5.1"};
  bool known = false;
  for (std::string_view v : kVersions) known = known || version == v;
  if (!known) in.Fail("unsupported VTK legacy version " + TextReader::Quote(version) + " (expected 1.0 to 5.1)");
  in.RestOfLine();  // title
  const std::string_view format = in.Token("ASCII");
  if (EqualsIgnoreCase(format, "BINARY")) in.Fail("binary VTK files are not supported");
  if (!EqualsIgnoreCase(format, "ASCII")) in.Fail(TextReader::Expected("ASCII", format));
  const std::string_view dataset = in.Token("DATASET");
  if (!EqualsIgnoreCase(dataset, "DATASET")) in.Fail(TextReader::Expected("DATASET", dataset));
  const std::string_view type = in.Token("a dataset type");
  if (!EqualsIgnoreCase(type, "UNSTRUCTURED_GRID"))
    in.Fail("only UNSTRUCTURED_GRID datasets are supported, got " + TextReader::Quote(type));
}

}  // namespace

MeshData ReadVtkLegacy(const std::string& path, std::string_view text) {
  TextReader in(path, text);
  ReadHeader(in);
  VtkState s;
  while (!in.AtEnd()) {
    const std::string_view key = in.Token("a section");
    if (EqualsIgnoreCase(key, "POINTS")) {
      ReadPoints(in, s);
    } else if (EqualsIgnoreCase(key, "CELLS")) {
      ReadCells(in, s);
    } else if (EqualsIgnoreCase(key, "CELL_TYPES")) {
      ReadCellTypes(in, s);
    } else if (EqualsIgnoreCase(key, "CELL_DATA")) {
      ReadDataSection(in, s, true);
    } else if (EqualsIgnoreCase(key, "POINT_DATA")) {
      ReadDataSection(in, s, false);
    } else if (EqualsIgnoreCase(key, "FIELD")) {
      ReadFieldArrays(in, -1, nullptr);  // dataset-level field data, e.g. TIME
    } else {
      in.Fail("unknown VTK section " + TextReader::Quote(key));
    }
  }
  if (s.have_cells && !s.have_types) in.Fail("CELLS section without a CELL_TYPES section");
  if (!s.data.vertex_tags.empty() && s.data.vertex_tags.size() != s.data.points.size())
    s.data.vertex_tags.clear();
  MeshData d = std::move(s.data);
  AppendVtkCells(s.cells, s.cell_arrays, 0, d, [&](std::size_t cell, const std::string& message) {
    throw Error(path + ":" + std::to_string(s.types_line) + ": cell " + std::to_string(cell) + ": " + message);
  });
  return d;
}

std::string WriteVtkLegacy(const MeshOutput& m, const std::vector<CellField>& fields) {
  const MeshData& d = m.data;
  const VtkCells cells = MakeVtkCells(d);
  const std::size_t nc = cells.NumCells();
  TextWriter out;
  out.Reserve(64 * d.points.size() + 48 * nc * (1 + fields.size()) + 1024);
  out << "# vtk DataFile Version 3.0\ntetopt mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << d.points.size() << " double\n";
  for (const Eigen::Vector3d& p : d.points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  out << "CELLS " << nc << ' ' << nc + cells.connectivity.size() << '\n';
  for (std::size_t c = 0; c < nc; ++c) {
    out << cells.offsets[c + 1] - cells.offsets[c];
    for (std::int64_t i = cells.offsets[c]; i < cells.offsets[c + 1]; ++i) out << ' ' << cells.connectivity[i];
    out << '\n';
  }
  out << "CELL_TYPES " << nc << '\n';
  for (int t : cells.types) out << t << '\n';

  out << "CELL_DATA " << nc << "\nSCALARS " << kWrittenTagArray << " int 1\nLOOKUP_TABLE default\n";
  for (std::size_t t = 0; t < d.tets.size(); ++t) out << (d.regions.empty() ? 0 : d.regions[t]) << '\n';
  for (std::size_t h = 0; h < d.hexes.size(); ++h) out << (d.hex_regions.empty() ? 0 : d.hex_regions[h]) << '\n';
  for (const TaggedTriangle& t : d.triangles) out << t.tag << '\n';
  for (const TaggedQuad& q : d.quads) out << q.tag << '\n';
  for (const CellField& f : fields) {
    out << "SCALARS " << VtkLegacyName(f.name) << " double 1\nLOOKUP_TABLE default\n";
    for (double v : PerVtkCell(f.values, m.triangle_tet, m.quad_hex, d.tets.size())) out << v << '\n';
  }
  bool any_vertex_tag = false;
  for (int t : d.vertex_tags) any_vertex_tag = any_vertex_tag || t != 0;
  if (any_vertex_tag) {
    out << "POINT_DATA " << d.points.size() << "\nSCALARS " << kVertexTagArray << " int 1\nLOOKUP_TABLE default\n";
    for (int t : d.vertex_tags) out << t << '\n';
  }
  return out.Take();
}

}  // namespace tetopt
