// Reading and writing tet and hex meshes. The format is chosen by the file
// extension:
//   .mesh        Medit ASCII (Vertices, Triangles, Tetrahedra, Quadrilaterals,
//                Hexahedra, with refs)
//   .msh         Gmsh ASCII 2.2 or 4.1 (detected from $MeshFormat);
//                physical tags of cells and faces are kept
//   .vtk         VTK legacy ASCII unstructured grid
//   .vtu         VTK XML ASCII unstructured grid
//   .node/.ele   TetGen (either name; .face is read when present), tets only
//
// A file may hold tets, hexes or both. A mesh holds one element type: the
// readers build the type chosen, or the only one the file has, and reject a
// file that holds both when none is chosen.
//
// Readers throw tetopt::Error with a one-line message that names the file
// and the line (or element). Writers write to a temporary file in the target
// directory and rename it into place, so a failed write leaves nothing.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/core/error.h"
#include "mesh/core/hex_mesh.h"
#include "mesh/core/tet_mesh.h"

namespace tetopt {

enum class MeshFormat { kMedit, kGmsh22, kGmsh41, kVtkLegacy, kVtu, kTetGen };

const char* ToString(MeshFormat format);
/// Parses a name written by ToString; false for an unknown name.
bool FromString(std::string_view name, MeshFormat* format);
/// Format from a path's extension; `.msh` gives kGmsh41 (writing default).
/// Throws Error for an unknown extension.
MeshFormat FormatFromPath(const std::string& path);

/// Reads the raw data of a mesh file without validating the mesh itself
/// (syntax, counts, index ranges and finiteness are checked here).
MeshData ReadMeshData(const std::string& path);

/// The element type of a mesh.
enum class ElementKind { kTet, kHex };
/// "tet" or "hex".
const char* ToString(ElementKind kind);
/// Parses a name written by ToString; false (and *kind unchanged) otherwise.
bool FromString(std::string_view name, ElementKind* kind);

/// The element type to build from a file's data: `choice` if given, else
/// the only type the data holds (tets for data without cells, so that an
/// empty file is reported as an empty tet mesh). Throws Error naming
/// `path` and both counts when the data holds tets and hexes and no choice
/// is made, and when the chosen type is absent.
ElementKind SelectElementKind(const MeshData& data, std::optional<ElementKind> choice,
                              const std::string& path);
/// Drops the cells and faces of the other element type from data.
void KeepOnly(MeshData& data, ElementKind kind);

/// Reads and validates a tet mesh (TetMesh::Build). Errors name the file.
/// `report` (if given) receives what Build did, e.g. whether all tets were flipped.
/// A file with hexes is rejected, with or without tets.
TetMesh ReadMesh(const std::string& path, BuildReport* report = nullptr);

/// Reads and validates a hex mesh (HexMesh::Build). Errors name the file;
/// a file with tets is rejected.
HexMesh ReadHexMesh(const std::string& path, const HexBuildOptions& options = {},
                    HexBuildReport* report = nullptr);

/// A mesh of either element type, as read from a file: `kind` says which
/// of `tets` and `hexes` holds it (the other is empty).
struct AnyMesh {
  ElementKind kind = ElementKind::kTet;
  TetMesh tets;
  HexMesh hexes;
  BuildReport tet_report;
  HexBuildReport hex_report;
};

/// Reads either type (SelectElementKind(data, choice, path)) and validates it.
AnyMesh ReadAnyMesh(const std::string& path, std::optional<ElementKind> choice = std::nullopt,
                    const HexBuildOptions& hex_options = {});

/// A per-tet scalar field written as cell data (VTK formats only).
struct CellField {
  std::string name;
  std::vector<double> values;  ///< one per live tet, in TetMesh slot order (or one per hex)
};

struct WriteOptions {
  /// For .msh: write 2.2 instead of 4.1.
  bool gmsh22 = false;
  /// Extra per-tet fields (e.g. the minimum dihedral angle, degrees).
  std::vector<CellField> cell_fields;
};

/// Writes mesh to path atomically (temporary file, then rename).
void WriteMesh(const TetMesh& mesh, const std::string& path,
               const WriteOptions& options = {});

/// Writes a hex mesh (cell fields: one value per hex). TetGen paths are
/// rejected: that format holds tets only.
void WriteMesh(const HexMesh& mesh, const std::string& path,
               const WriteOptions& options = {});

}  // namespace tetopt
