// The per-format readers and writers behind mesh_io.h (internal to mesh/).
//
// Readers parse the text of a file (held in memory) into raw MeshData and
// throw Error("FILE:LINE: ...") on bad syntax, counts, index ranges or
// non-finite coordinates; they do not validate the mesh (TetMesh::Build
// does). Indices in MeshData are 0-based whatever the file uses. Writers
// return the text of the file; mesh_io.cpp writes it atomically.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/io/mesh_io.h"
#include "mesh/core/tet_mesh.h"

namespace tetopt {

/// What the writers get: the raw data of a mesh (live tets in slot order,
/// then boundary faces and interface triangles as `triangles`; or hexes,
/// boundary quads and interface quads), and for
/// each triangle the index in data.tets of one tet it is a face of (the
/// VTK writers give a triangle the cell-field values of that tet).
struct MeshOutput {
  MeshData data;
  std::vector<Index> triangle_tet;
  std::vector<Index> quad_hex;  ///< the same for quads and data.hexes
};

MeshData ReadMedit(const std::string& path, std::string_view text);
std::string WriteMedit(const MeshData& data);

/// Reads MSH 2.2 (also 2.0 and 2.1) and 4.1 ASCII, chosen by $MeshFormat.
MeshData ReadGmsh(const std::string& path, std::string_view text);
/// Writes MSH 4.1, or 2.2 if `v22`.
std::string WriteGmsh(const MeshData& data, bool v22);

MeshData ReadVtkLegacy(const std::string& path, std::string_view text);
std::string WriteVtkLegacy(const MeshOutput& mesh, const std::vector<CellField>& fields);

MeshData ReadVtu(const std::string& path, std::string_view text);
std::string WriteVtu(const MeshOutput& mesh, const std::vector<CellField>& fields);

/// The file names of a TetGen mesh: `path` may name the .node or the .ele.
struct TetGenPaths {
  std::string node, ele, face;
};
TetGenPaths TetGenPathsOf(const std::string& path);

/// Reads base.node and base.ele, and base.face if it exists.
MeshData ReadTetGen(const TetGenPaths& paths);
/// Parses the texts of a TetGen mesh held in memory (no .face if `face` is
/// empty); `paths` only name the files in error messages.
MeshData ReadTetGen(const TetGenPaths& paths, std::string_view node, std::string_view ele,
                    std::optional<std::string_view> face);

struct TetGenTexts {
  std::string node, ele, face;
};
TetGenTexts WriteTetGen(const MeshData& data);

}  // namespace tetopt
