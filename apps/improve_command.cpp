// `tetopt improve` over a mesh in memory (apps/improve_command.h): option
// parsing, the stages in order (face swapping by the given criteria, then
// smoothing, in each cycle; the aggressive preset's schedule), progress
// lines, and the JSON report and table of the run.
#include "apps/improve_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "mesh/core/error.h"
#include "mesh/core/parallel_for.h"
#include "mesh/measure/quality_report.h"
#include "mesh/smooth/smooth.h"
#include "mesh/swap/swap_report.h"
#include "apps/smooth_report.h"

namespace tetopt::app {
namespace {

using Json = nlohmann::ordered_json;

/// A quality snapshot for the table: which stage it follows and the report.
struct QualityRow {
  std::string label;
  QualityReport report;
};


Json QualityJson(const QualityReport& r) { return Json::parse(QualityReportJson(r)); }

// "insphere,minmax" -> {kInSphere, kMinMax}; any order and length; "none" -> {}.
std::vector<SwapCriterion> ParseSwapSpec(const std::string& spec) {
  std::vector<SwapCriterion> criteria;
  if (spec == "none") return criteria;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = std::min(spec.find(',', start), spec.size());
    const std::string name = spec.substr(start, comma - start);
    SwapCriterion c;
    if (!FromString(name, &c))
      throw Error("unknown swap criterion '" + name + "' in --swap " + spec + " (insphere, minmax, none)");
    criteria.push_back(c);
    if (comma == spec.size()) return criteria;
    start = comma + 1;
  }
}

// The stderr line of one swap stage.
void PrintSwapStage(const ImproveSwapStage& stage) {
  const SwapStageSummary& st = stage.summary;
  const auto count = [&st](FlipKind k) { return static_cast<long long>(st.Swaps(k)); };
  std::fprintf(stderr,
               "tetopt: swap %s: %lld swaps (2-3 %lld, 3-2 %lld, 2-2 %lld, 4-4 %lld) in %lld passes, "
               "%lld faces tried, %.4f s; %s\n",
               ToString(st.criterion), static_cast<long long>(st.TotalSwaps()), count(FlipKind::k23),
               count(FlipKind::k32), count(FlipKind::k22), count(FlipKind::k44),
               static_cast<long long>(st.passes), static_cast<long long>(st.faces_tried), st.seconds,
               ToString(st.termination));
}

// The report's "swap" object of one cycle: each stage's swaps of each
// kind, passes and time, and the quality after it.
Json SwapJson(const std::vector<ImproveSwapStage>& stages, bool freeze_boundary) {
  Json swap;
  swap["sequence"] = Json::array();
  swap["freeze_boundary"] = freeze_boundary;
  Json stages_json = Json::array();
  double seconds = 0.0;
  SwapTermination termination = SwapTermination::kConverged;
  for (const ImproveSwapStage& stage : stages) {
    const SwapStageSummary& st = stage.summary;
    seconds += st.seconds;
    if (st.termination != SwapTermination::kConverged) termination = st.termination;
    Json j = Json::parse(SwapStageJson(st));
    j["quality"] = QualityJson(stage.quality);
    swap["sequence"].push_back(ToString(st.criterion));
    stages_json.push_back(std::move(j));
  }
  swap["stages"] = std::move(stages_json);
  swap["seconds"] = seconds;
  swap["termination"] = ToString(termination);
  return swap;
}

// The report's "written" object: which stage's mesh went to the output,
// and whether the never-worse rule chose it over the pipeline's result.
Json WrittenJson(const ImproveSummary& s) {
  Json j;
  j["cycle"] = s.written.cycle;
  j["stage"] = s.written.stage;
  j["fell_back"] = s.fell_back;
  if (s.fell_back) {
    j["reason"] = "the pipeline's result is worse than the input";
    j["result_min_dihedral"] = s.result.min_dihedral;
    j["result_max_dihedral"] = s.result.max_dihedral;
  }
  return j;
}

// The report's "regressions": every stage whose mesh has a smaller
// minimum or larger maximum dihedral angle than the mesh it started from.
Json RegressionsJson(const ImproveSummary& s) {
  Json list = Json::array();
  for (const ImproveRegression& r : s.regressions) {
    Json j;
    j["cycle"] = r.stage.cycle;
    j["stage"] = r.stage.stage;
    j["min_dihedral_before"] = r.min_before;
    j["max_dihedral_before"] = r.max_before;
    j["min_dihedral_after"] = r.min_after;
    j["max_dihedral_after"] = r.max_after;
    list.push_back(std::move(j));
  }
  return list;
}

// The report's "boundary" object: the swaps of nearly planar boundary
// quadrilaterals and the domain volume they changed.
Json BoundaryJson(const ImproveArgs& a, const ImproveSummary& s) {
  Json j;
  j["coplanar_tolerance"] = a.coplanar.tolerance;
  j["volume_budget_relative"] = a.coplanar.volume_budget;
  const double reference = s.before.volume;
  j["volume_budget"] = s.volume_budget;
  j["volume_change"] = s.volume_change;
  j["volume_change_relative"] = reference != 0.0 ? s.volume_change / reference : 0.0;
  std::int64_t near = 0;
  for (const ImproveCycle& c : s.cycles)
    for (const ImproveSwapStage& st : c.swap_stages) near += st.summary.near_coplanar_swaps;
  j["near_coplanar_swaps"] = near;
  j["facets"] = s.facets;
  j["planar_facets"] = s.planar_facets;
  return j;
}

// The report's "schedule" object of one cycle: what each round did.
Json ScheduleJson(const ImproveArgs& a, const ScheduleSummary& s) {
  Json j;
  j["quality"] = a.quality;
  j["threshold"] = a.schedule.reconnect.threshold;
  j["termination"] = ToString(s.termination);
  j["worst_before"] = s.worst_before;
  j["worst_after"] = s.worst_after;
  j["deficit_before"] = s.deficit_before;
  j["deficit_after"] = s.deficit_after;
  j["reconnections"] = s.reconnections;
  j["smoothing_moves"] = s.smoothing_moves;
  j["smoothing_calls"] = s.smoothing_calls;
  j["boundary"] = a.boundary;
  j["boundary_moves"] = s.boundary_moves;
  j["locked_floor_released"] = s.floor_released != 0;
  j["lookahead_passes"] = s.lookahead_passes;
  j["lookahead_applied"] = s.lookahead_applied;
  j["lookahead_smoothing_calls"] = s.lookahead_smoothing_calls;
  j["spatial_order"] = a.schedule.spatial_order;
  j["seconds"] = s.seconds;
  Json rounds = Json::array();
  for (const ScheduleRound& r : s.rounds) {
    Json k;
    k["edge_removals"] = r.reconnect.edge_removals;
    k["boundary_edge_removals"] = r.reconnect.boundary_edge_removals;
    k["multi_face_removals"] = r.reconnect.multi_face_removals;
    k["tets_tried"] = r.reconnect.tets_tried;
    k["reconnect_termination"] = ToString(r.reconnect.termination);
    k["smoothing_calls"] = r.smoothing_calls;
    k["smoothing_moves"] = r.smoothing_moves;
    k["lookahead_applied"] = r.lookahead_applied;
    k["worst"] = r.worst;
    k["deficit"] = r.deficit;
    k["reconnect_seconds"] = r.reconnect_seconds;
    k["smoothing_seconds"] = r.smoothing_seconds;
    k["lookahead_seconds"] = r.lookahead_seconds;
    k["seconds"] = r.seconds;
    rounds.push_back(std::move(k));
  }
  j["rounds"] = std::move(rounds);
  return j;
}

// The report's "smooth" object of one cycle: its one stage, or every stage.
Json SmoothJson(const std::vector<SmoothOptions>& stages, const ImproveCycle& c) {
  if (c.smooth_stages.empty()) return SmoothReportJson(stages.front(), c.smooth);
  return SmoothReportJson(stages, c.smooth_stages);
}

// --threads, with 0 meaning one per core.
int ThreadCount(const ImproveArgs& a) { return a.threads > 0 ? a.threads : DefaultThreadCount(); }

// The smoothing options of the command line; throws on a bad flag.
std::vector<SmoothOptions> ParseSmoothArgs(const ImproveArgs& a) {
  // Always the coloured schedule, so that every thread count gives the same mesh.
  if (a.threads < 0) throw Error("--threads must be >= 0");
  return ParseSmoothStages<SmoothOptions>(
      a.smoothing, ThreadCount(a), "lap, smartlap:<criterion>, opt:<criterion>, ceres:<criterion>, global:<criterion>");
}

// The "limits" item of the JSON report: the limits, what stopped the run
// ("completed" if nothing did) and when.
Json LimitsJson(const ImproveArgs& a, StopReason reason, const StopCheck& stop) {
  const auto finite_or_null = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
  Json j;
  j["time_limit_seconds"] = finite_or_null(a.time_limit);
  j["max_memory_mb"] = finite_or_null(a.max_memory);
  j["on_interrupt"] = a.on_interrupt;
  j["termination"] = reason == StopReason::kNone ? "completed" : ToString(reason);
  j["elapsed_seconds"] = stop.ElapsedSeconds();
  if (stop.peak_resident_bytes() > 0)
    j["peak_resident_mb"] = static_cast<double>(stop.peak_resident_bytes()) / 1048576.0;
  return j;
}

}  // namespace

RunLimits ParseLimits(const ImproveArgs& a, ScopedInterruptFlag& interrupt) {
  if (std::isnan(a.time_limit) || a.time_limit < 0) throw Error("--time-limit must be >= 0 seconds");
  if (std::isnan(a.max_memory) || a.max_memory <= 0) throw Error("--max-memory must be > 0 MB");
  if (a.on_interrupt != "save" && a.on_interrupt != "discard")
    throw Error("unknown value '" + a.on_interrupt + "' in --on-interrupt (save, discard)");
  RunLimits limits;
  limits.time_limit_seconds = a.time_limit;
  limits.max_memory_mb = a.max_memory;
  limits.interrupted = [&interrupt] { return interrupt.Interrupted(); };
  return limits;
}

ImproveOutcome ImproveTets(TetMesh& mesh, const BuildReport& build, const ImproveArgs& a, StopCheck& stop,
                           ScopedInterruptFlag& interrupt) {
  if (a.cycles < 1) throw Error("--cycles must be >= 1");
  if (a.preset != "paper" && a.preset != "aggressive")
    throw Error("unknown preset '" + a.preset + "' in --preset (paper, aggressive)");
  const bool aggressive = a.preset == "aggressive";
  BoundaryMode boundary_mode;
  if (!FromString(a.boundary, &boundary_mode))
    throw Error("unknown boundary mode '" + a.boundary + "' in --boundary (fixed, slide)");
  if (boundary_mode == BoundaryMode::kSlide && !aggressive)
    throw Error("--boundary slide works with --preset aggressive only");
  if (!a.schedule_flag.empty() && !aggressive) throw Error(a.schedule_flag + " works with --preset aggressive only");
  if (boundary_mode == BoundaryMode::kSlide && a.freeze_boundary)
    throw Error("--boundary slide and --freeze-boundary contradict each other");
  quality::Criterion decision_criterion;
  if (!FromString(a.quality, &decision_criterion))
    throw Error("unknown criterion '" + a.quality + "' in --quality (maxmin-angle, minmax-angle, maxmin-cosine, "
                "minmax-cosine, maxmin-sine, maxmin-aspect)");
  // The aggressive preset fills in what the flags leave out: in-sphere then
  // minmax swaps, and opt:maxmin-sine for the schedule's focused smoothing.
  const std::string swap_spec = aggressive && a.swap.empty() ? "insphere,minmax" : a.swap;
  const std::vector<SwapCriterion> swap_criteria =
      swap_spec.empty() ? std::vector<SwapCriterion>{} : ParseSwapSpec(swap_spec);
  const bool smooth = !a.smoothing.spec.empty();
  const std::vector<SmoothOptions> smooth_stages = smooth ? ParseSmoothArgs(a) : std::vector<SmoothOptions>{};
  SmoothOptions smooth_options = smooth ? smooth_stages.front() : SmoothOptions{};
  if (!smooth) smooth_options.threads = ThreadCount(a);
  const std::string smooth_name = smooth ? StagesName(smooth_stages) : std::string();
  Json report;
  std::vector<QualityRow> rows;
  if (build.flipped_all && a.progress)
    std::fprintf(stderr, "tetopt: note: %s: every tet was negatively oriented; all were flipped\n",
                 a.input.c_str());
  report["input"] = a.input;
  report["output"] = a.output;
  report["before"] = nullptr;  // filled from the summary, first in the report

  // The stages, in order: swapping first, smoothing after it, in each
  // cycle. Once stopped, the cycle's remaining stages still run but stop at
  // their first safe point, so the report lists each with its termination.
  ImproveOptions options;
  options.swap = swap_criteria;
  options.swap_options.freeze_boundary = a.freeze_boundary;
  options.swap_options.coplanar = a.coplanar;
  options.swap_options.coplanar.budget_within_rounding = !a.strict_volume;
  options.never_worse = !a.allow_worse;
  options.smooth = smooth;
  options.smooth_options = smooth_options;
  if (smooth) options.more_smooth_stages.assign(smooth_stages.begin() + 1, smooth_stages.end());
  options.cycles = a.cycles;
  options.threads = ThreadCount(a);
  if (aggressive) {
    const ImproveOptions preset = AggressiveOptions();
    options.schedule = preset.schedule;
    options.schedule_options = a.schedule;
    options.schedule_options.boundary = boundary_mode;
    // A tet of four boundary vertices can never be smoothed: the swaps and
    // the reconnections hold new ones to the threshold. The swaps' floor is
    // a dihedral sine: the threshold when it is one.
    options.schedule_options.reconnect.rules.locked_floor = a.schedule.reconnect.threshold;
    options.swap_options.locked_floor = decision_criterion == quality::Criterion::kMaxMinSine
                                            ? a.schedule.reconnect.threshold
                                            : preset.swap_options.locked_floor;
  }
  options.schedule_options.reconnect.rules.quality = quality::TetQuality(decision_criterion);
  options.stop = &stop;
  const bool cycles = a.cycles > 1;
  // Table rows name their cycle when there are several.
  const auto label = [cycles](const std::string& stage, int k) {
    return cycles ? stage + " (cycle " + std::to_string(k) + ")" : stage;
  };
  ImproveCallbacks callbacks;
  callbacks.on_swap_stage = [&](int k, const ImproveSwapStage& stage) {
    if (a.progress) PrintSwapStage(stage);
    rows.push_back({label(std::string("swap ") + ToString(stage.summary.criterion), k), stage.quality});
  };
  callbacks.on_smooth_pass = [&](int, const SmoothPassStats& p) {
    if (a.progress) std::fprintf(stderr, "%s\n", SmoothPassLine(smooth_stages[p.stage].spec, smooth_stages[p.stage].passes, p).c_str());
  };
  callbacks.on_smooth = [&](int k, const SmoothSummary& summary) {
    if (a.progress) std::fprintf(stderr, "tetopt: smooth %s: %s after %zu passes, %d interior vertices, %.4f s\n",
                 smooth_name.c_str(), ToString(summary.termination), summary.passes.size(),
                 summary.interior_vertices, summary.seconds);
    rows.push_back({label("smooth " + smooth_name, k), summary.after});
  };
  callbacks.on_schedule = [&](int k, const ScheduleSummary& s, const QualityReport& quality) {
    rows.push_back({label("schedule", k), quality});
    if (a.progress) std::fprintf(stderr,
                 "tetopt: schedule: %zu rounds, %s; %lld reconnections, %lld of %lld vertex moves accepted; "
                 "worst %s %.4g -> %.4g, %.4f s\n",
                 s.rounds.size(), ToString(s.termination), static_cast<long long>(s.reconnections),
                 static_cast<long long>(s.smoothing_moves), static_cast<long long>(s.smoothing_calls),
                 a.quality.c_str(), s.worst_before, s.worst_after, s.seconds);
  };
  const ImproveSummary improved = ImproveMesh(mesh, options, callbacks);
  report["before"] = QualityJson(improved.before);
  rows.insert(rows.begin(), {"before", improved.before});
  if (!cycles) {
    const ImproveCycle& only = improved.cycles.front();
    if (!swap_criteria.empty()) report["swap"] = SwapJson(only.swap_stages, a.freeze_boundary);
    if (only.smoothed) report["smooth"] = SmoothJson(smooth_stages, only);
    if (only.scheduled) report["schedule"] = ScheduleJson(a, only.schedule);
  } else {
    Json list = Json::array();
    for (const ImproveCycle& c : improved.cycles) {
      Json j;
      j["cycle"] = c.cycle;
      if (!swap_criteria.empty()) j["swap"] = SwapJson(c.swap_stages, a.freeze_boundary);
      if (c.smoothed) j["smooth"] = SmoothJson(smooth_stages, c);
      if (c.scheduled) j["schedule"] = ScheduleJson(a, c.schedule);
      j["after"] = QualityJson(c.after);
      j["worst_end_angle"] = WorstEndAngle(c.after);
      list.push_back(std::move(j));
    }
    Json j;
    j["requested"] = a.cycles;
    j["termination"] = ToString(improved.termination);
    j["kept_cycle"] = improved.kept_cycle;
    j["list"] = std::move(list);
    report["cycles"] = std::move(j);
    if (a.progress) std::fprintf(stderr, "tetopt: %zu cycles, %s; kept the mesh of cycle %d (worst angle from either end %.4g deg)\n",
                 improved.cycles.size(), ToString(improved.termination), improved.kept_cycle,
                 WorstEndAngle(improved.after));
  }
  // A Ctrl-C after the last safe point still counts: the user asked to stop.
  StopReason reason = stop.reason();
  if (reason == StopReason::kNone && interrupt.Interrupted()) reason = StopReason::kInterrupted;

  const QualityReport& after = improved.after;
  report["after"] = QualityJson(after);
  report["written"] = WrittenJson(improved);
  report["regressions"] = RegressionsJson(improved);
  if (!swap_criteria.empty()) report["boundary"] = BoundaryJson(a, improved);
  if (improved.fell_back && a.progress) {
    const ImproveStageRef& w = improved.written;
    const std::string what = w.cycle == 0 ? std::string("the input unchanged")
                                          : "the mesh after " + w.stage +
                                                (a.cycles > 1 ? " of cycle " + std::to_string(w.cycle) : "");
    std::fprintf(stderr,
                 "tetopt: note: the pipeline's result (%.4g..%.4g deg) is worse than the input "
                 "(%.4g..%.4g deg); writing %s instead\n",
                 improved.result.min_dihedral, improved.result.max_dihedral, improved.before.min_dihedral,
                 improved.before.max_dihedral, what.c_str());
  }
  report["limits"] = LimitsJson(a, reason, stop);
  ImproveOutcome outcome;
  outcome.report = std::move(report);
  outcome.reason = reason;
  outcome.keep = reason != StopReason::kInterrupted || a.on_interrupt == "save";
  outcome.table = QualityTableHeader() + "\n";
  for (const QualityRow& row : rows) outcome.table += QualityTableRow(row.label, row.report) + "\n";
  outcome.table += QualityTableRow("after", after) + "\n";
  return outcome;
}

void AddImproveOptions(CLI::App* cmd, ImproveArgs* args) {
  cmd->add_option("--swap", args->swap,
                  "Swap criteria in order: insphere, minmax, insphere,minmax or minmax,insphere; none: no "
                  "swap stage (with --preset aggressive)");
  cmd->add_flag("--freeze-boundary", args->freeze_boundary, "Keep the boundary triangulation (no 2-2 swaps)");
  cmd->add_flag("--allow-worse", args->allow_worse,
                "Write the pipeline's own result even if its worst angles are worse than the input's, and "
                "smooth without the angle band (the paper's methods as published, for studies)");
  cmd->add_option("--coplanar-tolerance", args->coplanar.tolerance,
                  "Fold angle in radians below which swapping treats four points as coplanar, and "
                  "boundary triangles as one planar facet (0: exact coplanarity only; at most pi/4)")
      ->check(CLI::Range(0.0, M_PI / 4))
      ->capture_default_str();
  cmd->add_option("--volume-budget", args->coplanar.volume_budget,
                  "Largest net change of the domain's volume, relative, that boundary 2-2 swaps of "
                  "nearly planar quadrilaterals may make")
      ->capture_default_str();
  cmd->add_flag("--strict-volume", args->strict_volume,
                "Hold near-coplanar boundary swaps to --volume-budget alone, even where the input's rounding "
                "leaves the volume less certain than that");
  cmd->add_option("--smooth", args->smoothing.spec,
                  "Smooth after swapping: lap, smartlap:<criterion>, opt:<criterion>, ceres:<criterion> or "
                  "global:<criterion>; "
                  "criteria: maxmin-angle, minmax-angle, maxmin-cosine, minmax-cosine, maxmin-sine, maxmin-aspect; "
                  "hex meshes: maxmin-scaled-jacobian, maxmin-inverse-condition; several, comma-separated "
                  "(lap,opt:maxmin-sine), run as stages in order in one run; hex meshes without --smooth get "
                  "the default hex pipeline (docs/HEX.md)");
  cmd->add_option("--passes", args->smoothing.passes,
                  "Smoothing passes (each visits every interior vertex once): one count, or one per stage (3,6)")
      ->capture_default_str();
  cmd->add_option("--focus-below", args->smoothing.focus_below,
                  "A smoothing pass visits only the vertices of cells whose criterion value is below this "
                  "(criterion units: radians for angles, the scaled Jacobian for hexes): one value, or one per "
                  "stage (inf,0.5); default inf, every interior vertex");
  cmd->add_option("--order", args->smoothing.order, "Smoothing visit order: mesh or worst-first")->capture_default_str();
  cmd->add_option("--opt-start", args->smoothing.opt_start,
                  "Start of each opt:<criterion> solve: current (the paper) or laplacian (the "
                  "neighbours' mean when it is valid and raises the local minimum)")
      ->capture_default_str();
  cmd->add_option("--opt-step-search", args->smoothing.opt_step_search,
                  "Step search of each opt:<criterion> solve: halving (the paper) or parabolic (one probe at "
                  "the parabola's peak; with --opt-kkt-tolerance 3e-4 about 2.2 times as fast, docs/PERFORMANCE.md)")
      ->capture_default_str();
  cmd->add_option("--opt-kkt-tolerance", args->smoothing.opt_kkt_tolerance,
                  "Kuhn-Tucker stop of each opt:<criterion> solve: the min-norm direction's length relative to "
                  "the largest active gradient's, in [0, 1)")
      ->capture_default_str();
  cmd->add_option("--global-power", args->smoothing.global_power,
                  "Power p of global:<criterion>'s barrier, the sum over corners of (1 / mean ratio)^p, in "
                  "[1, 64]; larger weighs the worst corners more")
      ->capture_default_str();
  cmd->add_option("--min-pass-improvement", args->smoothing.min_pass_improvement,
                  "Stop smoothing when a pass raises the criterion's minimum by less than this "
                  "(criterion units, radians for angles; default: never)");
  cmd->add_option("--sharpness", args->smoothing.sharpness, "Soft-minimum sharpness p of ceres:<criterion> (> 0)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--cycles", args->cycles,
                  "Swap-then-smooth cycles; with more than one, the best mesh of all cycles (by the worst "
                  "angle from either end) is written")
      ->capture_default_str();
  cmd->add_option("--preset", args->preset,
                  "paper: the stages the flags name (the paper's pipeline); aggressive: also the quality-driven "
                  "schedule of edge removal, multi-face removal and focused smoothing, worst tets first, with "
                  "--swap insphere,minmax unless given")
      ->capture_default_str();
  cmd->add_option("--boundary", args->boundary,
                  "fixed: boundary vertices never move; slide (tets: with --preset aggressive; hexes: after "
                  "every smoothing pass): they move within their planar facets and along straight creases, "
                  "corners never")
      ->capture_default_str();
  cmd->add_option("--quality", args->quality,
                  "Criterion of the aggressive preset's reconnection decisions (a tet's quality is the "
                  "minimum of its functions)")
      ->capture_default_str();
  cmd->add_option("--schedule-threshold", args->schedule.reconnect.threshold,
                  "Tets below this quality (--quality units; sine for maxmin-sine) are worked on")
      ->capture_default_str();
  cmd->add_option("--schedule-margin", args->schedule.threshold_margin,
                  "Focused smoothing also visits the vertices of tets below threshold + margin")
      ->capture_default_str();
  cmd->add_option("--schedule-window", args->schedule.focus_window,
                  "Focused smoothing visits only tets within this much of the round's worst quality")
      ->capture_default_str();
  cmd->add_option("--schedule-rounds", args->schedule.max_rounds, "Most rounds of the schedule")
      ->capture_default_str();
  cmd->add_option("--schedule-budget", args->schedule.smoothing_calls_per_vertex,
                  "Smoothing calls the schedule may make, per vertex of the mesh")
      ->capture_default_str();
  cmd->add_option("--schedule-sweeps", args->schedule.smoothing_sweeps,
                  "Focused smoothing sweeps per round")
      ->capture_default_str();
  cmd->add_option("--schedule-iterations", args->schedule.solver_max_iterations,
                  "Iteration limit of each focused smoothing solve (0: the smoother's own)")
      ->capture_default_str();
  cmd->add_option("--schedule-lookahead", args->schedule.lookahead_tets,
                  "Worst tets whose reconnections the schedule tries with smoothing before it decides, "
                  "when the worst quality stalls (0: no lookahead at all)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--schedule-round-lookahead", args->schedule.lookahead_round_tets,
                  "The same after a round that raised the worst quality, at most --schedule-lookahead "
                  "(0: at stalls only)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--schedule-spatial-order", args->schedule.spatial_order,
                  "Renumber the tets in Morton order before the schedule, so that a worst-first jump "
                  "costs fewer cache misses (true or false; false keeps the slot order of the swaps)")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads,
                  "Threads of smoothing and the quality reports (0: one per core); vertices are "
                  "coloured so that every thread count gives the same mesh");
  cmd->add_option("--time-limit", args->time_limit,
                  "Stop swapping and smoothing after this many seconds of wall time (counted from the "
                  "start, reading included) at the next safe point, and write the mesh improved so far");
  cmd->add_option("--max-memory", args->max_memory,
                  "Stop at the next safe point once the resident memory exceeds this many MB (MiB), "
                  "and write the mesh improved so far");
  cmd->add_option("--on-interrupt", args->on_interrupt,
                  "On Ctrl-C (SIGINT): 'save' writes the mesh improved so far, 'discard' writes nothing; "
                  "both stop at the next safe point and exit 130")
      ->capture_default_str();
}

void NoteScheduleFlags(const CLI::App& cmd, ImproveArgs* args) {
  for (const char* flag : {"--quality", "--schedule-threshold", "--schedule-margin", "--schedule-window",
                           "--schedule-rounds", "--schedule-budget", "--schedule-sweeps", "--schedule-iterations",
                           "--schedule-lookahead", "--schedule-round-lookahead", "--schedule-spatial-order"}) {
    if (cmd.count(flag) > 0 && args->schedule_flag.empty()) args->schedule_flag = flag;
  }
}

}  // namespace tetopt::app
