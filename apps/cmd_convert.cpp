#include <cstdio>
#include <optional>
#include <string>

#include "apps/commands.h"
#include "apps/element_option.h"
#include "mesh/core/error.h"
#include "mesh/measure/hex_quality_report.h"
#include "mesh/io/mesh_io.h"
#include "mesh/measure/quality_report.h"

namespace tetopt::app {
namespace {

struct ConvertArgs {
  std::string input, output;
  bool gmsh22 = false;
  bool cell_quality = false;
  std::string element;  ///< "tet", "hex" or empty (the file's type)
};

void RunConvert(const ConvertArgs& a) {
  const std::optional<ElementKind> element = ParseElementOption(a.element);
  const AnyMesh mesh = ReadAnyMesh(a.input, element);
  WriteOptions w;
  w.gmsh22 = a.gmsh22;
  if (mesh.kind == ElementKind::kHex) {
    if (a.cell_quality) w.cell_fields.push_back({"min_scaled_jacobian", MinScaledJacobianPerHex(mesh.hexes)});
    WriteMesh(mesh.hexes, a.output, w);
    return;
  }
  if (mesh.tet_report.flipped_all)
    std::fprintf(stderr, "tetopt: note: %s: every tet was negatively oriented; all were flipped\n",
                 a.input.c_str());
  if (a.cell_quality) w.cell_fields.push_back({"min_dihedral_deg", MinDihedralPerTet(mesh.tets)});
  WriteMesh(mesh.tets, a.output, w);
}

}  // namespace

void RegisterConvert(CLI::App& app) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* cmd = app.add_subcommand("convert", "Convert a mesh between formats (chosen by extension)");
  cmd->add_option("input", args->input, "Input mesh")->required();
  cmd->add_option("output", args->output, "Output mesh")->required();
  cmd->add_flag("--gmsh22", args->gmsh22, "Write Gmsh 2.2 instead of 4.1 for .msh");
  cmd->add_flag("--cell-quality", args->cell_quality,
                "Attach the per-cell quality as cell data (.vtk/.vtu): minimum dihedral angle (degrees) "
                "of a tet, minimum corner scaled Jacobian of a hex");
  cmd->add_option("--element", args->element, kElementOptionHelp);
  cmd->callback([args] { RunConvert(*args); });
}

}  // namespace tetopt::app
