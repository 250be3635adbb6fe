// Format dispatch for mesh_io.h.
#include "mesh/io/mesh_io.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "mesh/io/atomic_file.h"
#include "mesh/core/enum_names.h"
#include "mesh/core/error.h"
#include "mesh/io/mesh_formats.h"
#include "mesh/io/text_reader.h"

namespace tetopt {

namespace {

std::string LowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return ext;
}

// The writers' input: live tets in slot order, boundary faces, interfaces,
// and for each triangle the (live) tet it is a face of.
MeshOutput MakeOutput(const TetMesh& mesh) {
  MeshOutput out;
  out.data = mesh.ToData();
  std::vector<Index> live(mesh.NumTetSlots(), kNoIndex);
  Index next = 0;
  for (Index t = 0; t < mesh.NumTetSlots(); ++t)
    if (mesh.IsLive(t)) live[t] = next++;
  out.triangle_tet.reserve(out.data.triangles.size());
  for (Index b = 0; b < mesh.NumBoundaryFaces(); ++b) out.triangle_tet.push_back(live[FaceTet(mesh.Boundary(b).face)]);
  std::vector<Index> star;
  for (const TaggedTriangle& tri : mesh.Interfaces()) {
    Index found = 0;
    mesh.VertexStar(tri.v[0], star);
    for (Index t : star) {
      const Tet& v = mesh.TetVertices(t);
      int shared = 0;
      for (Index a : v) shared += (a == tri.v[1] || a == tri.v[2]);
      if (shared == 2) {
        found = live[t];
        break;
      }
    }
    out.triangle_tet.push_back(found);
  }
  return out;
}

void CheckFields(Index cells, const char* what, const std::string& path, const std::vector<CellField>& fields) {
  for (const CellField& f : fields)
    if (static_cast<Index>(f.values.size()) != cells)
      throw Error(path + ": cell field \"" + f.name + "\" has " + std::to_string(f.values.size()) +
                  " values for " + std::to_string(cells) + " " + what);
}

// The writers' input for a hex mesh: for each quad the hex it is a face of.
MeshOutput MakeOutput(const HexMesh& mesh) {
  MeshOutput out;
  out.data = mesh.ToData();
  out.quad_hex.reserve(out.data.quads.size());
  for (const TaggedQuad& q : out.data.quads) {
    Index found = 0;
    for (const Index h : mesh.Incidence().Of(q.v[0])) {
      const HexCell& c = mesh.HexVertices(h);
      if (std::all_of(q.v.begin(), q.v.end(), [&c](Index v) { return std::find(c.begin(), c.end(), v) != c.end(); })) {
        found = h;
        break;
      }
    }
    out.quad_hex.push_back(found);
  }
  return out;
}

}  // namespace

const char* ToString(MeshFormat format) {
  switch (format) {
    case MeshFormat::kMedit: return "medit";
    case MeshFormat::kGmsh22: return "gmsh22";
    case MeshFormat::kGmsh41: return "gmsh41";
    case MeshFormat::kVtkLegacy: return "vtk";
    case MeshFormat::kVtu: return "vtu";
    case MeshFormat::kTetGen: return "tetgen";
  }
  return "unknown";
}

bool FromString(std::string_view name, MeshFormat* format) {
  return FromStringAmong(name,
                         {MeshFormat::kMedit, MeshFormat::kGmsh22, MeshFormat::kGmsh41,
                          MeshFormat::kVtkLegacy, MeshFormat::kVtu, MeshFormat::kTetGen},
                         format);
}

MeshFormat FormatFromPath(const std::string& path) {
  const std::string ext = LowerExtension(path);
  if (ext == ".mesh") return MeshFormat::kMedit;
  if (ext == ".msh") return MeshFormat::kGmsh41;
  if (ext == ".vtk") return MeshFormat::kVtkLegacy;
  if (ext == ".vtu") return MeshFormat::kVtu;
  if (ext == ".node" || ext == ".ele") return MeshFormat::kTetGen;
  throw Error(path + ": unknown mesh file extension \"" + ext +
              "\" (expected .mesh, .msh, .vtk, .vtu, .node or .ele)");
}

MeshData ReadMeshData(const std::string& path) {
  const MeshFormat format = FormatFromPath(path);
  if (format == MeshFormat::kTetGen) return ReadTetGen(TetGenPathsOf(path));
  const std::string text = ReadFileText(path);
  switch (format) {
    case MeshFormat::kMedit: return ReadMedit(path, text);
    case MeshFormat::kGmsh22:
    case MeshFormat::kGmsh41: return ReadGmsh(path, text);
    case MeshFormat::kVtkLegacy: return ReadVtkLegacy(path, text);
    case MeshFormat::kVtu: return ReadVtu(path, text);
    case MeshFormat::kTetGen: break;
  }
  throw Error(path + ": unsupported format");
}

const char* ToString(ElementKind kind) { return kind == ElementKind::kHex ? "hex" : "tet"; }

bool FromString(std::string_view name, ElementKind* kind) {
  return FromStringAmong(name, {ElementKind::kTet, ElementKind::kHex}, kind);
}

ElementKind SelectElementKind(const MeshData& data, std::optional<ElementKind> choice,
                              const std::string& path) {
  const std::string counts = std::to_string(data.tets.size()) + " tetrahedra and " +
                             std::to_string(data.hexes.size()) + " hexahedra";
  if (!choice) {
    if (!data.tets.empty() && !data.hexes.empty())
      throw Error(path + ": the file holds " + counts + "; choose one type with --element tet or --element hex");
    return data.hexes.empty() ? ElementKind::kTet : ElementKind::kHex;
  }
  const bool absent = *choice == ElementKind::kTet ? data.tets.empty() : data.hexes.empty();
  if (absent && !(data.tets.empty() && data.hexes.empty()))
    throw Error(path + ": the file holds " + counts + ", so no " +
                (*choice == ElementKind::kTet ? "tet" : "hex") + " mesh");
  return *choice;
}

void KeepOnly(MeshData& data, ElementKind kind) {
  if (kind == ElementKind::kTet) {
    data.hexes.clear();
    data.hex_regions.clear();
    data.quads.clear();
  } else {
    data.tets.clear();
    data.regions.clear();
    data.triangles.clear();
  }
}

namespace {

TetMesh BuildTets(MeshData data, const std::string& path, BuildReport* report) {
  KeepOnly(data, ElementKind::kTet);
  try {
    return TetMesh::Build(std::move(data), report);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
}

HexMesh BuildHexes(MeshData data, const std::string& path, const HexBuildOptions& options,
                   HexBuildReport* report) {
  KeepOnly(data, ElementKind::kHex);
  try {
    return HexMesh::Build(std::move(data), options, report);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
}

}  // namespace

TetMesh ReadMesh(const std::string& path, BuildReport* report) {
  MeshData data = ReadMeshData(path);
  if (SelectElementKind(data, std::nullopt, path) != ElementKind::kTet)
    throw Error(path + ": the file holds " + std::to_string(data.hexes.size()) +
                " hexahedra and no tetrahedra; this needs a tet mesh");
  return BuildTets(std::move(data), path, report);
}

HexMesh ReadHexMesh(const std::string& path, const HexBuildOptions& options, HexBuildReport* report) {
  MeshData data = ReadMeshData(path);
  if (SelectElementKind(data, std::nullopt, path) != ElementKind::kHex)
    throw Error(path + ": the file holds " + std::to_string(data.tets.size()) +
                " tetrahedra and no hexahedra; this needs a hex mesh");
  return BuildHexes(std::move(data), path, options, report);
}

AnyMesh ReadAnyMesh(const std::string& path, std::optional<ElementKind> choice,
                    const HexBuildOptions& hex_options) {
  MeshData data = ReadMeshData(path);
  AnyMesh any;
  any.kind = SelectElementKind(data, choice, path);
  if (any.kind == ElementKind::kTet) {
    any.tets = BuildTets(std::move(data), path, &any.tet_report);
  } else {
    any.hexes = BuildHexes(std::move(data), path, hex_options, &any.hex_report);
  }
  return any;
}

namespace {

// Writes a tet or hex mesh in the format of the path's extension.
template <typename M>
void WriteCells(const M& mesh, Index cells, const char* cell_name, const std::string& path,
                const WriteOptions& options) {
  const MeshFormat format = FormatFromPath(path);
  CheckFields(cells, cell_name, path, options.cell_fields);
  switch (format) {
    case MeshFormat::kMedit:
      WriteFileAtomically(path, WriteMedit(mesh.ToData()));
      return;
    case MeshFormat::kGmsh22:
    case MeshFormat::kGmsh41:
      WriteFileAtomically(path, WriteGmsh(mesh.ToData(), options.gmsh22));
      return;
    case MeshFormat::kVtkLegacy:
      WriteFileAtomically(path, WriteVtkLegacy(MakeOutput(mesh), options.cell_fields));
      return;
    case MeshFormat::kVtu:
      WriteFileAtomically(path, WriteVtu(MakeOutput(mesh), options.cell_fields));
      return;
    case MeshFormat::kTetGen:
      if constexpr (std::is_same_v<M, TetMesh>) {
        const TetGenPaths paths = TetGenPathsOf(path);
        const TetGenTexts texts = WriteTetGen(mesh.ToData());
        WriteFilesAtomically({paths.node, paths.ele, paths.face}, {texts.node, texts.ele, texts.face});
        return;
      } else {
        throw Error(path + ": TetGen files hold tetrahedra only; write the hex mesh as .mesh, .msh, .vtk or .vtu");
      }
  }
}

}  // namespace

void WriteMesh(const TetMesh& mesh, const std::string& path, const WriteOptions& options) {
  WriteCells(mesh, mesh.NumTets(), "tets", path, options);
}

void WriteMesh(const HexMesh& mesh, const std::string& path, const WriteOptions& options) {
  WriteCells(mesh, mesh.NumHexes(), "hexes", path, options);
}

}  // namespace tetopt
