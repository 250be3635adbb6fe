// `tetopt improve` on a hex mesh in memory (apps/improve_command.h):
// smoothing only, since there is no hex swapping, with the same options,
// progress lines and JSON report layout as the tet pipeline. Without
// --smooth it runs the default hex pipeline.
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/improve_command.h"
#include "apps/smooth_report.h"
#include "mesh/core/error.h"
#include "mesh/core/parallel_for.h"
#include "mesh/improve/quality_schedule.h"
#include "mesh/measure/hex_quality_report.h"
#include "mesh/smooth/default_hex_smoothing.h"
#include "mesh/smooth/smooth.h"

namespace tetopt::app {

ImproveOutcome ImproveHexes(HexMesh& mesh, const ImproveArgs& a, StopCheck& stop) {
  using Json = nlohmann::ordered_json;
  if (!a.swap.empty()) throw Error(a.input + ": --swap works on tet meshes only; this is a hex mesh");
  if (a.cycles != 1) throw Error(a.input + ": --cycles works on tet meshes only; this is a hex mesh");
  if (a.preset != "paper") throw Error(a.input + ": --preset " + a.preset + " works on tet meshes only; this is a hex mesh");
  if (a.threads < 0) throw Error("--threads must be >= 0");
  const int threads = a.threads > 0 ? a.threads : DefaultThreadCount();
  // Without --smooth a hex mesh gets the default pipeline (mesh/smooth/smooth.h).
  std::vector<HexSmoothOptions> stages =
      a.smoothing.spec.empty()
          ? DefaultHexSmoothing(threads)
          : ParseSmoothStages<HexSmoothOptions>(a.smoothing, threads,
                                                "lap, smartlap:<criterion>, opt:<criterion>, ceres:<criterion>, "
                                                "global:<criterion>; hex criteria: maxmin-scaled-jacobian, "
                                                "maxmin-inverse-condition");
  BoundaryMode boundary_mode;
  if (!FromString(a.boundary, &boundary_mode))
    throw Error("unknown boundary mode '" + a.boundary + "' in --boundary (fixed, slide)");
  for (HexSmoothOptions& stage : stages) {
    stage.stop = &stop;
    stage.slide_boundary = boundary_mode == BoundaryMode::kSlide;
    stage.slide_tolerance = a.coplanar.tolerance;
  }
  const std::string name = StagesName(stages);
  Json report;
  report["input"] = a.input;
  report["output"] = a.output;
  report["element"] = "hex";
  const HexQualityReport before = ComputeQualityReport(mesh);
  report["before"] = Json::parse(QualityReportJson(before));
  const std::vector<HexSmoothSummary> runs = SmoothStages(mesh, stages, [&](const HexSmoothPassStats& p) {
    if (a.progress)
      std::fprintf(stderr, "%s\n", SmoothPassLine(stages[p.stage].spec, stages[p.stage].passes, p).c_str());
  });
  const HexSmoothSummary summary = CombineStages(runs);
  if (a.progress)
    std::fprintf(stderr, "tetopt: smooth %s: %s after %zu passes, %d interior vertices, %.4f s\n", name.c_str(),
                 ToString(summary.termination), summary.passes.size(), summary.interior_vertices, summary.seconds);
  report["smooth"] = SmoothReportJson(stages, runs);
  const HexQualityReport after = ComputeQualityReport(mesh);
  report["after"] = Json::parse(QualityReportJson(after));
  ImproveOutcome outcome;
  outcome.reason = stop.reason();
  report["limits"]["termination"] = outcome.reason == StopReason::kNone ? "completed" : ToString(outcome.reason);
  outcome.report = std::move(report);
  outcome.keep = outcome.reason != StopReason::kInterrupted || a.on_interrupt == "save";
  outcome.table = HexQualityTableHeader() + "\n" + QualityTableRow("before", before) + "\n";
  outcome.table += QualityTableRow("smooth " + name, summary.after) + "\n";
  outcome.table += QualityTableRow("after", after) + "\n";
  return outcome;
}

}  // namespace tetopt::app
