#include "mesh/improve.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <string>

#include "mesh/enum_names.h"
#include "mesh/error.h"

namespace tetopt {

const char* ToString(ImproveTermination termination) {
  switch (termination) {
    case ImproveTermination::kCyclesDone: return "cycles_done";
    case ImproveTermination::kConverged: return "converged";
    case ImproveTermination::kStopped: return "stopped";
  }
  return "unknown";
}

bool FromString(std::string_view name, ImproveTermination* termination) {
  return FromStringAmong(
      name, {ImproveTermination::kCyclesDone, ImproveTermination::kConverged, ImproveTermination::kStopped},
      termination);
}

double WorstEndAngle(const QualityReport& report) {
  return std::min(report.min_dihedral, 180.0 - report.max_dihedral);
}

bool ImproveRankBetter(const QualityReport& a, const QualityReport& b) {
  const double ea = WorstEndAngle(a), eb = WorstEndAngle(b);
  if (ea != eb) return ea > eb;
  return a.pct_below_12 + a.pct_above_168 < b.pct_below_12 + b.pct_above_168;
}

ImproveSummary ImproveMesh(TetMesh& mesh, const ImproveOptions& options, const ImproveCallbacks& callbacks) {
  if (options.cycles < 1)
    throw Error("improve: the number of cycles must be >= 1, got " + std::to_string(options.cycles));
  const auto start = std::chrono::steady_clock::now();
  ImproveSummary summary;
  summary.before = ComputeQualityReport(mesh, options.threads);

  SwapOptions swap = options.swap_options;
  swap.stop = options.stop;
  SmoothOptions smooth = options.smooth_options;
  smooth.stop = options.stop;
  const auto stopped = [&options] { return options.stop != nullptr && options.stop->stopped(); };

  // The best mesh so far, kept only when a later cycle could replace it.
  std::optional<TetMesh> best;
  QualityReport best_quality;
  summary.termination = ImproveTermination::kCyclesDone;
  for (int k = 1; k <= options.cycles; ++k) {
    ImproveCycle cycle;
    cycle.cycle = k;
    std::int64_t changes = 0;
    // One SwapFaces call per criterion, so that each stage has its report.
    for (const SwapCriterion c : options.swap) {
      swap.criteria = {c};
      ImproveSwapStage stage{SwapFaces(mesh, swap).stages.front(), {}};
      stage.quality = ComputeQualityReport(mesh, options.threads);
      changes += stage.summary.TotalSwaps();
      if (callbacks.on_swap_stage) callbacks.on_swap_stage(k, stage);
      cycle.swap_stages.push_back(std::move(stage));
    }
    if (options.smooth) {
      cycle.smooth = SmoothMesh(mesh, smooth, [&](const SmoothPassStats& p) {
        if (callbacks.on_smooth_pass) callbacks.on_smooth_pass(k, p);
      });
      cycle.smoothed = true;
      changes += cycle.smooth.counters.Accepted();
      if (callbacks.on_smooth) callbacks.on_smooth(k, cycle.smooth);
    }
    cycle.after = options.smooth ? cycle.smooth.after
                  : cycle.swap_stages.empty() ? ComputeQualityReport(mesh, options.threads)
                                              : cycle.swap_stages.back().quality;
    const bool last = k == options.cycles || stopped() || changes == 0;
    if (options.cycles > 1) {
      if (k == 1 || ImproveRankBetter(cycle.after, best_quality)) {
        summary.kept_cycle = k;
        best_quality = cycle.after;
        if (!last) best = mesh;
        else best.reset();
      } else if (last && best) {
        mesh = std::move(*best);
        best.reset();
      }
    }
    summary.cycles.push_back(std::move(cycle));
    if (stopped()) {
      summary.termination = ImproveTermination::kStopped;
      break;
    }
    if (changes == 0) {
      summary.termination = ImproveTermination::kConverged;
      break;
    }
  }
  summary.after = options.cycles > 1 ? best_quality : summary.cycles.back().after;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace tetopt
