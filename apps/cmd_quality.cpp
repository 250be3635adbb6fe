#include <cstdio>
#include <optional>
#include <string>

#include "apps/commands.h"
#include "apps/element_option.h"
#include "mesh/io/atomic_file.h"
#include "mesh/core/error.h"
#include "mesh/measure/hex_quality_report.h"
#include "mesh/report/histogram_svg.h"
#include "mesh/io/mesh_io.h"
#include "mesh/measure/quality_report.h"

namespace tetopt::app {
namespace {

struct QualityArgs {
  std::string input;
  bool json = false;
  std::string svg;
  bool log_scale = false;
  std::string element;  ///< "tet", "hex" or empty (the file's type)
};

void ReportTets(const QualityArgs& a, const TetMesh& mesh) {
  const QualityReport r = ComputeQualityReport(mesh);
  if (a.json) {
    std::printf("%s\n", QualityReportJson(r).c_str());
  } else {
    std::printf("%s\n%s\n", QualityTableHeader().c_str(), QualityTableRow(a.input, r).c_str());
    std::printf("volume %.17g, boundary faces %d\n", r.volume, r.boundary_faces);
  }
  if (!a.svg.empty()) {
    HistogramSeries s{a.input, r.histogram};
    HistogramSvgOptions o;
    o.title = "Dihedral angles of " + a.input;
    o.log_scale = a.log_scale;
    WriteFileAtomically(a.svg, DihedralHistogramSvg({&s, 1}, o));
  }
}

void ReportHexes(const QualityArgs& a, const HexMesh& mesh) {
  const HexQualityReport r = ComputeQualityReport(mesh);
  if (a.json) {
    std::printf("%s\n", QualityReportJson(r).c_str());
  } else {
    std::printf("%s\n%s\n", HexQualityTableHeader().c_str(), QualityTableRow(a.input, r).c_str());
    std::printf("corners with a non-positive Jacobian %lld, boundary quads %d\n",
                static_cast<long long>(r.inverted_corners), r.boundary_quads);
  }
  if (!a.svg.empty()) {
    const BinnedSeries s{a.input, r.histogram};
    HistogramSvgOptions o;
    o.title = "Corner scaled Jacobians of " + a.input;
    o.log_scale = a.log_scale;
    WriteFileAtomically(a.svg, HistogramSvg({&s, 1}, ScaledJacobianAxis(), o));
  }
}

void RunQuality(const QualityArgs& a) {
  const std::optional<ElementKind> element = ParseElementOption(a.element);
  // Inverted hexes are counted in the report, not refused.
  HexBuildOptions hex_options;
  hex_options.allow_inverted = true;
  const AnyMesh mesh = ReadAnyMesh(a.input, element, hex_options);
  if (mesh.kind == ElementKind::kHex) {
    if (mesh.hex_report.inverted_hexes > 0)
      std::fprintf(stderr, "tetopt: warning: %s: %d hexes have a corner with a non-positive Jacobian\n",
                   a.input.c_str(), mesh.hex_report.inverted_hexes);
    ReportHexes(a, mesh.hexes);
    return;
  }
  if (mesh.tet_report.flipped_all)
    std::fprintf(stderr, "tetopt: note: %s: every tet was negatively oriented; all were flipped\n",
                 a.input.c_str());
  ReportTets(a, mesh.tets);
}

}  // namespace

void RegisterQuality(CLI::App& app) {
  auto args = std::make_shared<QualityArgs>();
  CLI::App* cmd = app.add_subcommand(
      "quality", "Report quality: dihedral angles in the paper's columns (tets), corner scaled Jacobians (hexes)");
  cmd->add_option("mesh", args->input, "Input mesh (.mesh .msh .vtk .vtu .node/.ele)")->required();
  cmd->add_flag("--json", args->json, "Print one JSON object instead of the table");
  cmd->add_option("--svg", args->svg, "Write the histogram (dihedral angles or scaled Jacobians) as SVG");
  cmd->add_flag("--log", args->log_scale, "Logarithmic count axis in the SVG");
  cmd->add_option("--element", args->element, kElementOptionHelp);
  cmd->callback([args] { RunQuality(*args); });
}

}  // namespace tetopt::app
