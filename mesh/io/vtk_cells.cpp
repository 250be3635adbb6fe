#include "mesh/io/vtk_cells.h"

#include <algorithm>

namespace tetopt {

bool IsVtkTagArray(std::string_view name) {
  return std::find(std::begin(kRegionArrays), std::end(kRegionArrays), name) != std::end(kRegionArrays) ||
         name == kVertexTagArray;
}

std::string VtkRejectedCellType(int type) {
  switch (type) {
    case 11:
      return "voxels (cell type 11) are not supported (write hexahedra, cell type 12)";
    case 25: case 29: case 33: case 72:
      return "higher-order hexahedra (cell type " + std::to_string(type) + ") are not supported";
    case 13: case 26: case 32: case 73:
      return "wedges (prisms) are not supported";
    case 14: case 27: case 74:
      return "pyramids are not supported";
    case 24: case 71:
      return "higher-order tetrahedra (cell type " + std::to_string(type) + ") are not supported";
    case 42:
      return "polyhedra are not supported";
    default:
      return "";
  }
}

namespace {

const std::vector<int>* FindArray(const std::vector<VtkIntArray>& arrays,
                                  const std::string_view (&names)[5]) {
  for (std::string_view name : names)
    for (const VtkIntArray& a : arrays)
      if (a.name == name) return &a.values;
  return nullptr;
}

}  // namespace

void AppendVtkCells(const VtkCells& cells, const std::vector<VtkIntArray>& cell_arrays,
                    Index point_offset, MeshData& out,
                    const std::function<void(std::size_t, const std::string&)>& fail) {
  const std::vector<int>* regions = FindArray(cell_arrays, kRegionArrays);
  const std::vector<int>* tags = FindArray(cell_arrays, kTagArrays);
  std::size_t num_tets = 0, num_triangles = 0, num_hexes = 0, num_quads = 0;
  for (int type : cells.types) {
    num_tets += type == kVtkTet;
    num_triangles += type == kVtkTriangle;
    num_hexes += type == kVtkHex;
    num_quads += type == kVtkQuad;
  }
  out.tets.reserve(out.tets.size() + num_tets);
  out.regions.reserve(out.regions.size() + num_tets);
  out.triangles.reserve(out.triangles.size() + num_triangles);
  out.hexes.reserve(out.hexes.size() + num_hexes);
  out.hex_regions.reserve(out.hex_regions.size() + num_hexes);
  out.quads.reserve(out.quads.size() + num_quads);
  for (std::size_t c = 0; c < cells.NumCells(); ++c) {
    const int type = cells.types[c];
    const char* name = type == kVtkTet ? "tetrahedron" : type == kVtkTriangle ? "triangle"
                     : type == kVtkHex ? "hexahedron" : type == kVtkQuad ? "quad" : nullptr;
    if (name == nullptr) continue;
    const std::int64_t begin = cells.offsets[c];
    const std::int64_t size = cells.offsets[c + 1] - begin;
    const int expected = type == kVtkTet || type == kVtkQuad ? 4 : type == kVtkHex ? 8 : 3;
    if (size != expected)
      fail(c, std::string(name) + " with " + std::to_string(size) + " points (expected " +
                  std::to_string(expected) + ")");
    const Index* v = cells.connectivity.data() + begin;
    if (type == kVtkTet) {
      out.tets.push_back({v[0] + point_offset, v[1] + point_offset, v[2] + point_offset, v[3] + point_offset});
      out.regions.push_back(regions ? (*regions)[c] : 0);
    } else if (type == kVtkTriangle) {
      out.triangles.push_back({{v[0] + point_offset, v[1] + point_offset, v[2] + point_offset},
                               tags ? (*tags)[c] : 0});
    } else if (type == kVtkHex) {
      HexCell h;
      for (int k = 0; k < 8; ++k) h[k] = v[k] + point_offset;
      out.hexes.push_back(h);
      out.hex_regions.push_back(regions ? (*regions)[c] : 0);
    } else {
      out.quads.push_back({{v[0] + point_offset, v[1] + point_offset, v[2] + point_offset, v[3] + point_offset},
                           tags ? (*tags)[c] : 0});
    }
  }
}

VtkCells MakeVtkCells(const MeshData& d) {
  VtkCells cells;
  const std::size_t n = d.tets.size() + d.triangles.size() + d.hexes.size() + d.quads.size();
  cells.offsets.reserve(n + 1);
  cells.connectivity.reserve(4 * d.tets.size() + 3 * d.triangles.size() + 8 * d.hexes.size() + 4 * d.quads.size());
  cells.types.reserve(n);
  auto add = [&cells](const auto& v, int type) {
    cells.connectivity.insert(cells.connectivity.end(), v.begin(), v.end());
    cells.offsets.push_back(static_cast<std::int64_t>(cells.connectivity.size()));
    cells.types.push_back(type);
  };
  for (const Tet& t : d.tets) add(t, kVtkTet);
  for (const HexCell& h : d.hexes) add(h, kVtkHex);
  for (const TaggedTriangle& t : d.triangles) add(t.v, kVtkTriangle);
  for (const TaggedQuad& q : d.quads) add(q.v, kVtkQuad);
  return cells;
}

std::string VtkLegacyName(std::string_view name) {
  std::string s(name.empty() ? "field" : name);
  for (char& c : s)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') c = '_';
  return s;
}

}  // namespace tetopt
