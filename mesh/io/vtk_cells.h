// What the legacy (.vtk) and XML (.vtu) VTK readers and writers share
// (internal to mesh/): cell types, the names of the tag arrays, and the
// assembly of MeshData from a VTK cell list.
//
// Cell type 10 is the linear tet, 5 the triangle, 12 the hexahedron (VTK
// corner order, mesh/core/hex_mesh.h), 9 the quad. These are kept; volume cells
// we cannot represent (voxels, wedges, pyramids, quadratic cells) are
// rejected; other cells (vertices, lines, polygons, ...) are skipped. The
// region of a tet or hex and the tag of a triangle or quad come from an
// integer cell-data array, the first found of kRegionArrays /
// kTagArrays; vertex tags from the point-data array kVertexTagArray.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/core/tet_mesh.h"

namespace tetopt {

inline constexpr int kVtkTriangle = 5;
inline constexpr int kVtkQuad = 9;
inline constexpr int kVtkTet = 10;
inline constexpr int kVtkHex = 12;

inline constexpr std::string_view kRegionArrays[] = {"region", "tag", "gmsh:physical", "medit:ref",
                                                     "CellEntityIds"};
inline constexpr std::string_view kTagArrays[] = {"tag", "region", "gmsh:physical", "medit:ref",
                                                  "CellEntityIds"};
/// The array the writers put both tet regions and triangle tags in.
inline constexpr std::string_view kWrittenTagArray = "tag";
inline constexpr std::string_view kVertexTagArray = "vertex_tag";

/// True if cell-data arrays with this name are read (as integers).
bool IsVtkTagArray(std::string_view name);

/// An empty string if cells of this type are kept or skipped; otherwise
/// why the type is rejected (e.g. "hexahedra are not supported yet").
std::string VtkRejectedCellType(int type);

/// A VTK cell list with 0-based point indices already range-checked.
struct VtkCells {
  std::vector<std::int64_t> offsets{0};  ///< cell c is connectivity[offsets[c] .. offsets[c+1])
  std::vector<Index> connectivity;
  std::vector<int> types;
  std::size_t NumCells() const { return offsets.size() - 1; }
};

/// A named integer cell-data array.
struct VtkIntArray {
  std::string name;
  std::vector<int> values;
};

/// Appends the tets, hexes, triangles and quads of `cells` to `out`, with
/// point indices shifted by `point_offset`, regions and tags from the
/// preferred arrays of `cell_arrays` (which have one value per cell).
/// `fail(cell, message)` must throw; it is called for a kept cell with the
/// wrong number of points.
void AppendVtkCells(const VtkCells& cells, const std::vector<VtkIntArray>& cell_arrays,
                    Index point_offset, MeshData& out,
                    const std::function<void(std::size_t, const std::string&)>& fail);

/// The writers' cell list: tets, hexes, triangles, then quads.
VtkCells MakeVtkCells(const MeshData& data);

/// One value per written cell (tets, hexes, triangles, quads) of
/// `volume_values`, one per tet then one per hex; triangle i takes the value
/// of tet triangle_tet[i], quad j that of hex quad_hex[j].
template <typename T>
std::vector<T> PerVtkCell(const std::vector<T>& volume_values, const std::vector<Index>& triangle_tet,
                          const std::vector<Index>& quad_hex = {}, std::size_t num_tets = 0) {
  std::vector<T> v(volume_values);
  v.reserve(volume_values.size() + triangle_tet.size() + quad_hex.size());
  for (Index t : triangle_tet) v.push_back(volume_values[t]);
  for (Index h : quad_hex) v.push_back(volume_values[num_tets + h]);
  return v;
}

/// A name safe for the legacy format (no whitespace).
std::string VtkLegacyName(std::string_view name);

}  // namespace tetopt
