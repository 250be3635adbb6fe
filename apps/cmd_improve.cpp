// tetopt improve: runs the improvement stages in order (face swapping by the
// given criteria; smoothing comes after swapping) and reports the quality
// before, after each stage, and after all of them.
#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "apps/element_option.h"
#include "apps/improve_hex.h"
#include "apps/smooth_report.h"
#include "mesh/atomic_file.h"
#include "mesh/error.h"
#include "mesh/mesh_io.h"
#include "mesh/parallel_for.h"
#include "mesh/quality_report.h"
#include "mesh/smooth.h"
#include "mesh/swap.h"

namespace tetopt::app {
namespace {

using Json = nlohmann::ordered_json;

struct ImproveArgs {
  std::string input, output;
  std::string swap;  ///< comma-separated criteria, e.g. "insphere,minmax"; empty: no swapping
  bool freeze_boundary = false;
  std::string json;  ///< report path, "-" for stdout, empty for none
  std::string smooth;  ///< smoothing spec, e.g. "opt:maxmin-sine"; empty: no smoothing
  int passes = SmoothOptions{}.passes;
  std::string order = ToString(SmoothOptions{}.order);
  double min_pass_improvement = SmoothOptions{}.min_pass_improvement;
  double sharpness = SmoothCeresOptions{}.sharpness;
  std::string element;  ///< "tet", "hex" or empty (the file's type)
  int threads = 0;  ///< smoothing threads; 0: hardware concurrency
};

/// A quality snapshot for the table: which stage it follows and the report.
struct QualityRow {
  std::string label;
  QualityReport report;
};

/// What the stages share: the mesh, the JSON report and the table rows.
struct ImproveState {
  TetMesh mesh;
  Json report;
  std::vector<QualityRow> rows;
  int threads = 1;  ///< for the quality reports
};

Json QualityJson(const QualityReport& r) { return Json::parse(QualityReportJson(r)); }

// "insphere,minmax" -> {kInSphere, kMinMax}; any order and length.
std::vector<SwapCriterion> ParseSwapSpec(const std::string& spec) {
  std::vector<SwapCriterion> criteria;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = std::min(spec.find(',', start), spec.size());
    const std::string name = spec.substr(start, comma - start);
    SwapCriterion c;
    if (!FromString(name, &c))
      throw Error("unknown swap criterion '" + name + "' in --swap " + spec + " (insphere, minmax)");
    criteria.push_back(c);
    if (comma == spec.size()) return criteria;
    start = comma + 1;
  }
}

// One SwapFaces call per criterion, so that the quality after each stage
// can be reported; the timings are those of the swapping alone.
void RunSwapStages(const std::vector<SwapCriterion>& criteria, const ImproveArgs& a, ImproveState& s) {
  SwapOptions o;
  o.freeze_boundary = a.freeze_boundary;
  Json swap;
  swap["sequence"] = Json::array();
  swap["freeze_boundary"] = a.freeze_boundary;
  Json stages = Json::array();
  double seconds = 0.0;
  SwapTermination termination = SwapTermination::kConverged;
  for (const SwapCriterion c : criteria) {
    o.criteria = {c};
    const SwapStageSummary st = SwapFaces(s.mesh, o).stages.front();
    seconds += st.seconds;
    if (st.termination != SwapTermination::kConverged) termination = st.termination;
    const QualityReport q = ComputeQualityReport(s.mesh, s.threads);
    s.rows.push_back({std::string("swap ") + ToString(c), q});
    const auto count = [&st](FlipKind k) { return static_cast<long long>(st.Swaps(k)); };
    std::fprintf(stderr,
                 "tetopt: swap %s: %lld swaps (2-3 %lld, 3-2 %lld, 2-2 %lld, 4-4 %lld) in %lld passes, "
                 "%lld faces tried, %.4f s; %s\n",
                 ToString(c), static_cast<long long>(st.TotalSwaps()), count(FlipKind::k23),
                 count(FlipKind::k32), count(FlipKind::k22), count(FlipKind::k44),
                 static_cast<long long>(st.passes), static_cast<long long>(st.faces_tried), st.seconds,
                 ToString(st.termination));
    Json swaps;
    for (int k = 0; k < kNumFlipKinds; ++k) swaps[ToString(static_cast<FlipKind>(k))] = st.swaps[k];
    Json stage;
    stage["criterion"] = ToString(c);
    stage["swaps"] = std::move(swaps);
    stage["total_swaps"] = st.TotalSwaps();
    stage["passes"] = st.passes;
    stage["faces_tried"] = st.faces_tried;
    stage["seconds"] = st.seconds;
    stage["termination"] = ToString(st.termination);
    stage["quality"] = QualityJson(q);
    swap["sequence"].push_back(ToString(c));
    stages.push_back(std::move(stage));
  }
  swap["stages"] = std::move(stages);
  swap["seconds"] = seconds;
  swap["termination"] = ToString(termination);
  s.report["swap"] = std::move(swap);
}

// --threads, with 0 meaning one per core.
int ThreadCount(const ImproveArgs& a) { return a.threads > 0 ? a.threads : DefaultThreadCount(); }

// The smoothing options of the command line; throws on a bad spec or order.
SmoothOptions ParseSmoothArgs(const ImproveArgs& a) {
  SmoothOptions o;
  if (!FromString(a.smooth, &o.spec))
    throw Error("unknown smoother '" + a.smooth +
                "' in --smooth (lap, smartlap:<criterion>, opt:<criterion>, ceres:<criterion>)");
  if (!FromString(a.order, &o.order))
    throw Error("unknown order '" + a.order + "' in --order (mesh, worst-first)");
  if (a.passes < 0) throw Error("--passes must be >= 0");
  o.passes = a.passes;
  o.min_pass_improvement = a.min_pass_improvement;
  o.ceres.sharpness = a.sharpness;
  // Always the coloured schedule, so that every thread count gives the same mesh.
  if (a.threads < 0) throw Error("--threads must be >= 0");
  o.threads = ThreadCount(a);
  return o;
}

// Smoothing after swapping: progress on stderr, a line per pass.
void RunSmoothStage(const SmoothOptions& o, ImproveState& s) {
  const SmoothSummary summary = SmoothMesh(s.mesh, o, [&o](const SmoothPassStats& p) {
    std::fprintf(stderr, "%s\n", SmoothPassLine(o.spec, o.passes, p).c_str());
  });
  std::fprintf(stderr, "tetopt: smooth %s: %s after %zu passes, %d interior vertices, %.4f s\n",
               ToString(o.spec).c_str(), ToString(summary.termination), summary.passes.size(),
               summary.interior_vertices, summary.seconds);
  s.rows.push_back({"smooth " + ToString(o.spec), summary.after});
  s.report["smooth"] = SmoothReportJson(o, summary);
}

// A hex mesh is smoothed only; its inverted hexes are refused at reading.
void RunImproveHexes(HexMesh mesh, const ImproveArgs& a) {
  if (!a.swap.empty()) throw Error(a.input + ": --swap works on tet meshes only; this is a hex mesh");
  RunImproveHex(std::move(mesh), {a.input, a.output, a.json, a.smooth, a.passes, a.order,
                                  a.min_pass_improvement, a.sharpness});
}

void RunImprove(const ImproveArgs& a) {
  AnyMesh any = ReadAnyMesh(a.input, ParseElementOption(a.element));
  if (any.kind == ElementKind::kHex) return RunImproveHexes(std::move(any.hexes), a);
  const bool json_to_stdout = a.json == "-";
  const std::vector<SwapCriterion> swap_criteria =
      a.swap.empty() ? std::vector<SwapCriterion>{} : ParseSwapSpec(a.swap);
  const bool smooth = !a.smooth.empty();
  const SmoothOptions smooth_options = smooth ? ParseSmoothArgs(a) : SmoothOptions{};
  const BuildReport build = any.tet_report;
  ImproveState s{std::move(any.tets), Json::object(), {}, ThreadCount(a)};
  if (build.flipped_all)
    std::fprintf(stderr, "tetopt: note: %s: every tet was negatively oriented; all were flipped\n",
                 a.input.c_str());
  const QualityReport before = ComputeQualityReport(s.mesh, s.threads);
  s.rows.push_back({"before", before});
  s.report["input"] = a.input;
  s.report["output"] = a.output;
  s.report["before"] = QualityJson(before);

  // The stages, in order: swapping first, smoothing after it.
  if (!swap_criteria.empty()) RunSwapStages(swap_criteria, a, s);
  if (smooth) RunSmoothStage(smooth_options, s);

  const QualityReport after = ComputeQualityReport(s.mesh, s.threads);
  s.report["after"] = QualityJson(after);
  WriteMesh(s.mesh, a.output);
  if (json_to_stdout) {
    std::printf("%s\n", s.report.dump(2).c_str());
    return;
  }
  if (!a.json.empty()) WriteFileAtomically(a.json, s.report.dump(2) + "\n");
  std::printf("%s\n", QualityTableHeader().c_str());
  for (const QualityRow& row : s.rows) std::printf("%s\n", QualityTableRow(row.label, row.report).c_str());
  std::printf("%s\n", QualityTableRow("after", after).c_str());
}

}  // namespace

void RegisterImprove(CLI::App& app) {
  auto args = std::make_shared<ImproveArgs>();
  CLI::App* cmd = app.add_subcommand("improve", "Improve a mesh by face swapping (then smoothing)");
  cmd->add_option("mesh", args->input, "Input mesh (.mesh .msh .vtk .vtu .node/.ele)")->required();
  cmd->add_option("-o,--output", args->output, "Output mesh")->required();
  cmd->add_option("--swap", args->swap,
                  "Swap criteria in order: insphere, minmax, insphere,minmax or minmax,insphere");
  cmd->add_flag("--freeze-boundary", args->freeze_boundary, "Keep the boundary triangulation (no 2-2 swaps)");
  cmd->add_option("--json", args->json, "Write the JSON report to this file ('-': stdout, nothing else)");
  cmd->add_option("--smooth", args->smooth,
                  "Smooth after swapping: lap, smartlap:<criterion>, opt:<criterion> or ceres:<criterion>; "
                  "criteria: maxmin-angle, minmax-angle, maxmin-cosine, minmax-cosine, maxmin-sine, maxmin-aspect; "
                  "hex meshes: maxmin-scaled-jacobian");
  cmd->add_option("--passes", args->passes, "Smoothing passes (each visits every interior vertex once)")
      ->capture_default_str();
  cmd->add_option("--order", args->order, "Smoothing visit order: mesh or worst-first")->capture_default_str();
  cmd->add_option("--min-pass-improvement", args->min_pass_improvement,
                  "Stop smoothing when a pass raises the criterion's minimum by less than this "
                  "(criterion units, radians for angles; default: never)");
  cmd->add_option("--sharpness", args->sharpness, "Soft-minimum sharpness p of ceres:<criterion>")
      ->capture_default_str();
  cmd->add_option("--element", args->element, kElementOptionHelp);
  cmd->add_option("--threads", args->threads,
                  "Threads of smoothing and the quality reports (0: one per core); vertices are "
                  "coloured so that every thread count gives the same mesh");
  cmd->callback([args] { RunImprove(*args); });
}

}  // namespace tetopt::app
