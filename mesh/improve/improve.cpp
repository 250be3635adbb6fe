#include "mesh/improve/improve.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <string>

#include "mesh/core/enum_names.h"
#include "mesh/core/error.h"

namespace tetopt {
namespace {

// The fallback of the never-worse rule: the best mesh of the run, by
// ImproveRankBetter, among those no worse than the input (the input first).
// It is kept as raw data, about 25 bytes per tet instead of a TetMesh's
// 40, and rebuilt only if the result must be replaced.
class NoWorseKeeper {
 public:
  NoWorseKeeper(const TetMesh& input, const QualityReport& quality, bool enabled)
      : input_quality_(quality), enabled_(enabled) {
    if (enabled_) {
      data_ = input.ToData();
      quality_ = quality;
    }
  }

  // A stage's mesh; copied only when it is acceptable and the best so far.
  void Offer(const TetMesh& mesh, const QualityReport& quality, const ImproveStageRef& stage) {
    if (!enabled_ || !NoWorseThan(quality, input_quality_) || !ImproveRankBetter(quality, quality_)) return;
    data_ = MeshData{};  // free the old copy before making the new one
    data_ = mesh.ToData();
    quality_ = quality;
    stage_ = stage;
  }

  // Replaces `mesh` (the pipeline's result, of quality `result`) by the
  // kept mesh if the result is worse than the input. True if it did.
  bool Guard(TetMesh& mesh, const QualityReport& result, ImproveSummary& summary) {
    if (!enabled_ || NoWorseThan(result, input_quality_)) return false;
    mesh = TetMesh{};  // free the result before rebuilding
    mesh = TetMesh::Build(std::move(data_));
    summary.result = result;
    summary.after = quality_;
    summary.written = stage_;
    return true;
  }

 private:
  QualityReport input_quality_;
  bool enabled_;
  MeshData data_;
  QualityReport quality_;
  ImproveStageRef stage_;
};

// Records the stage in the summary's regressions if it made the worst
// angles worse than `from`.
void NoteRegression(const QualityReport& from, const QualityReport& to, const ImproveStageRef& stage,
                    ImproveSummary& summary) {
  if (NoWorseThan(to, from)) return;
  summary.regressions.push_back(
      {stage, from.min_dihedral, from.max_dihedral, to.min_dihedral, to.max_dihedral});
}

}  // namespace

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

ImproveOptions AggressiveOptions() {
  ImproveOptions o;
  o.smooth = false;
  o.schedule = true;
  const double threshold = o.schedule_options.reconnect.threshold;
  o.schedule_options.reconnect.rules.locked_floor = threshold;
  o.swap_options.locked_floor = threshold;
  return o;
}

double WorstEndAngle(const QualityReport& report) {
  return std::min(report.min_dihedral, 180.0 - report.max_dihedral);
}

bool ImproveRankBetter(const QualityReport& a, const QualityReport& b) {
  const double ea = WorstEndAngle(a), eb = WorstEndAngle(b);
  if (ea != eb) return ea > eb;
  return a.pct_below_12 + a.pct_above_168 < b.pct_below_12 + b.pct_above_168;
}

bool NoWorseThan(const QualityReport& after, const QualityReport& before) {
  return after.min_dihedral >= before.min_dihedral && after.max_dihedral <= before.max_dihedral;
}

ImproveSummary ImproveMesh(TetMesh& mesh, const ImproveOptions& options, const ImproveCallbacks& callbacks) {
  if (options.cycles < 1)
    throw Error("improve: the number of cycles must be >= 1, got " + std::to_string(options.cycles));
  if (options.schedule) {
    const std::string problem = CheckScheduleOptions(options.schedule_options);
    if (!problem.empty()) throw Error("improve: " + problem);
  }
  const auto start = std::chrono::steady_clock::now();
  ImproveSummary summary;
  summary.before = ComputeQualityReport(mesh, options.threads);

  SwapOptions swap = options.swap_options;
  swap.stop = options.stop;
  // One volume budget for every swap stage of every cycle.
  if (swap.volume_reference <= 0.0) swap.volume_reference = mesh.Volume();
  SmoothOptions smooth = options.smooth_options;
  smooth.stop = options.stop;
  // Smoothing never takes an angle past the input's extremes (or further
  // past them, where swapping already did).
  if (options.never_worse)
    smooth.angle_band = {true, summary.before.min_dihedral, summary.before.max_dihedral};
  const auto stopped = [&options] { return options.stop != nullptr && options.stop->stopped(); };

  NoWorseKeeper keeper(mesh, summary.before, options.never_worse);
  // The best cycle so far, kept only when a later cycle could replace it.
  std::optional<TetMesh> best;
  QualityReport best_quality;
  QualityReport previous = summary.before;
  summary.termination = ImproveTermination::kCyclesDone;
  for (int k = 1; k <= options.cycles; ++k) {
    ImproveCycle cycle;
    cycle.cycle = k;
    std::int64_t changes = 0;
    // One SwapFaces call per criterion, so that each stage has its report.
    // The last stage of a one-cycle run is its result: no copy needed.
    const auto offer = [&](const QualityReport& q, const ImproveStageRef& ref, bool final_stage) {
      if (!(final_stage && options.cycles == 1)) keeper.Offer(mesh, q, ref);
    };
    for (std::size_t i = 0; i < options.swap.size(); ++i) {
      const SwapCriterion c = options.swap[i];
      swap.criteria = {c};
      const SwapSummary swapped = SwapFaces(mesh, swap);
      ImproveSwapStage stage{swapped.stages.front(), {}};
      swap.volume_change_so_far += stage.summary.volume_change;
      summary.volume_budget = swapped.volume_budget;
      summary.facets = swapped.facets;
      summary.planar_facets = swapped.planar_facets;
      stage.quality = ComputeQualityReport(mesh, options.threads);
      changes += stage.summary.TotalSwaps();
      const ImproveStageRef ref{k, std::string("swap ") + ToString(c)};
      NoteRegression(previous, stage.quality, ref, summary);
      offer(stage.quality, ref, i + 1 == options.swap.size() && !options.smooth && !options.schedule);
      previous = stage.quality;
      if (callbacks.on_swap_stage) callbacks.on_swap_stage(k, stage);
      cycle.swap_stages.push_back(std::move(stage));
    }
    if (options.smooth) {
      std::vector<SmoothOptions> stages{smooth};
      for (SmoothOptions more : options.more_smooth_stages) {
        more.stop = smooth.stop;
        more.angle_band = smooth.angle_band;
        stages.push_back(more);
      }
      cycle.smooth_stages = SmoothStages(mesh, stages, [&](const SmoothPassStats& p) {
        if (callbacks.on_smooth_pass) callbacks.on_smooth_pass(k, p);
      });
      cycle.smooth = CombineStages(cycle.smooth_stages);
      if (cycle.smooth_stages.size() == 1) cycle.smooth_stages.clear();
      cycle.smoothed = true;
      changes += cycle.smooth.counters.Accepted();
      const ImproveStageRef ref{k, "smooth"};
      NoteRegression(previous, cycle.smooth.after, ref, summary);
      offer(cycle.smooth.after, ref, !options.schedule);
      previous = cycle.smooth.after;
      if (callbacks.on_smooth) callbacks.on_smooth(k, cycle.smooth);
    }
    if (options.schedule) {
      ScheduleOptions schedule = options.schedule_options;
      schedule.stop = options.stop;
      schedule.smooth = smooth;
      schedule.reconnect.rules.freeze_boundary = swap.freeze_boundary;
      SwapContext context(mesh, swap.coplanar, swap.volume_reference, swap.volume_change_so_far);
      context.set_locked_floor(swap.locked_floor);
      cycle.schedule = RunQualitySchedule(mesh, context, schedule);
      cycle.scheduled = true;
      swap.volume_change_so_far = context.volume_change();
      changes += cycle.schedule.reconnections + cycle.schedule.smoothing_moves;
      cycle.schedule_quality = ComputeQualityReport(mesh, options.threads);
      const ImproveStageRef ref{k, "schedule"};
      NoteRegression(previous, cycle.schedule_quality, ref, summary);
      offer(cycle.schedule_quality, ref, true);
      previous = cycle.schedule_quality;
      if (callbacks.on_schedule) callbacks.on_schedule(k, cycle.schedule, cycle.schedule_quality);
    }
    cycle.after = options.schedule ? cycle.schedule_quality
                  : options.smooth ? cycle.smooth.after
                  : cycle.swap_stages.empty() ? ComputeQualityReport(mesh, options.threads)
                                              : cycle.swap_stages.back().quality;
    const bool last = k == options.cycles || stopped() || changes == 0;
    const ImproveStageRef cycle_end{k, options.schedule ? "schedule"
                                       : options.smooth ? "smooth"
                                       : cycle.swap_stages.empty()
                                           ? "input"
                                           : "swap " + std::string(ToString(options.swap.back()))};
    if (k == 1 || ImproveRankBetter(cycle.after, best_quality)) {
      summary.kept_cycle = k;
      summary.written =
          cycle.swap_stages.empty() && !options.smooth && !options.schedule ? ImproveStageRef{} : cycle_end;
      best_quality = cycle.after;
      if (!last && options.cycles > 1) best = mesh;
      else best.reset();
    } else if (last && best) {
      mesh = std::move(*best);
      best.reset();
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
  summary.after = best_quality;
  summary.fell_back = keeper.Guard(mesh, best_quality, summary);
  summary.volume_change = swap.volume_change_so_far;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace tetopt
