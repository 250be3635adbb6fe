#include <cstdio>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "apps/improve_hex.h"
#include "apps/smooth_report.h"
#include "mesh/io/atomic_file.h"
#include "mesh/core/error.h"
#include "mesh/measure/hex_quality_report.h"
#include "mesh/io/mesh_io.h"
#include "mesh/smooth/smooth.h"

namespace tetopt::app {
namespace {

using Json = nlohmann::ordered_json;

}  // namespace

void RunImproveHex(HexMesh mesh, const HexImproveArgs& a) {
  const bool smooth = !a.smoothing.spec.empty();
  HexSmoothOptions options;
  if (smooth) {
    options = ParseSmoothArgs<HexSmoothOptions>(
        a.smoothing, a.threads,
        "lap, smartlap:<criterion>, opt:<criterion>, ceres:<criterion>; hex criteria: "
        "maxmin-scaled-jacobian, maxmin-inverse-condition");
    options.stop = a.stop;
  }
  Json report;
  report["input"] = a.input;
  report["output"] = a.output;
  report["element"] = "hex";
  const HexQualityReport before = ComputeQualityReport(mesh);
  report["before"] = Json::parse(QualityReportJson(before));
  HexQualityReport smoothed = before;
  if (smooth) {
    const HexSmoothSummary summary = SmoothMesh(mesh, options, [&options](const HexSmoothPassStats& p) {
      std::fprintf(stderr, "%s\n", SmoothPassLine(options.spec, options.passes, p).c_str());
    });
    std::fprintf(stderr, "tetopt: smooth %s: %s after %zu passes, %d interior vertices, %.4f s\n",
                 ToString(options.spec).c_str(), ToString(summary.termination), summary.passes.size(),
                 summary.interior_vertices, summary.seconds);
    smoothed = summary.after;
    report["smooth"] = SmoothReportJson(options, summary);
  }
  const HexQualityReport after = ComputeQualityReport(mesh);
  report["after"] = Json::parse(QualityReportJson(after));
  const StopReason reason = a.stop != nullptr ? a.stop->reason() : StopReason::kNone;
  report["limits"]["termination"] = reason == StopReason::kNone ? "completed" : ToString(reason);
  if (reason == StopReason::kInterrupted && !a.save_on_interrupt) {
    std::fprintf(stderr, "tetopt: interrupted; wrote nothing (--on-interrupt save keeps the mesh improved so far)\n");
    throw ExitStatus{130};
  }
  if (reason != StopReason::kNone)
    std::fprintf(stderr, "tetopt: stopped (%s); writing the mesh improved so far to %s\n", ToString(reason),
                 a.output.c_str());
  WriteMesh(mesh, a.output);
  if (reason == StopReason::kInterrupted) throw ExitStatus{130};
  if (a.json == "-") {
    std::printf("%s\n", report.dump(2).c_str());
    return;
  }
  if (!a.json.empty()) WriteFileAtomically(a.json, report.dump(2) + "\n");
  std::printf("%s\n%s\n", HexQualityTableHeader().c_str(), QualityTableRow("before", before).c_str());
  if (smooth) std::printf("%s\n", QualityTableRow("smooth " + ToString(options.spec), smoothed).c_str());
  std::printf("%s\n", QualityTableRow("after", after).c_str());
}

}  // namespace tetopt::app
