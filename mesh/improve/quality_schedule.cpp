#include "mesh/improve/quality_schedule.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>
#include <limits>
#include <optional>
#include <utility>

#include "mesh/core/enum_names.h"
#include "mesh/core/spatial_order.h"
#include "mesh/improve/lookahead.h"
#include "mesh/smooth/boundary_slide.h"
#include "mesh/smooth/vertex_smoother.h"

namespace tetopt {

const char* ToString(ScheduleTermination termination) {
  switch (termination) {
    case ScheduleTermination::kConverged: return "converged";
    case ScheduleTermination::kRoundsDone: return "rounds_done";
    case ScheduleTermination::kBudgetSpent: return "budget_spent";
    case ScheduleTermination::kStopped: return "stopped";
  }
  return "unknown";
}

bool FromString(std::string_view name, ScheduleTermination* termination) {
  return FromStringAmong(name,
                         {ScheduleTermination::kConverged, ScheduleTermination::kRoundsDone,
                          ScheduleTermination::kBudgetSpent, ScheduleTermination::kStopped},
                         termination);
}

const char* ToString(BoundaryMode mode) { return mode == BoundaryMode::kSlide ? "slide" : "fixed"; }

bool FromString(std::string_view name, BoundaryMode* mode) {
  return FromStringAmong(name, {BoundaryMode::kFixed, BoundaryMode::kSlide}, mode);
}

std::string CheckScheduleOptions(const ScheduleOptions& o) {
  const auto bad = [](const char* field, double value, const char* rule) {
    std::ostringstream text;
    text << field << " must be " << rule << ", got " << value;
    return text.str();
  };
  if (std::isnan(o.reconnect.threshold)) return bad("the threshold", o.reconnect.threshold, "a number");
  if (!(o.threshold_margin >= 0.0 && std::isfinite(o.threshold_margin)))
    return bad("the threshold margin", o.threshold_margin, "finite and >= 0");
  if (!(o.focus_window > 0.0)) return bad("the focus window", o.focus_window, "> 0");
  if (o.max_rounds < 0) return bad("the number of rounds", o.max_rounds, ">= 0");
  if (o.smoothing_sweeps < 0) return bad("the number of smoothing sweeps", o.smoothing_sweeps, ">= 0");
  if (!(o.smoothing_calls_per_vertex >= 0.0 && std::isfinite(o.smoothing_calls_per_vertex)))
    return bad("the smoothing budget", o.smoothing_calls_per_vertex, "finite and >= 0");
  if (o.lookahead_tets < 0) return bad("the lookahead tet count", o.lookahead_tets, ">= 0");
  if (o.lookahead_round_tets < 0) return bad("the round lookahead tet count", o.lookahead_round_tets, ">= 0");
  if (o.solver_max_iterations < 0) return bad("the solver iteration limit", o.solver_max_iterations, ">= 0");
  if (!(o.min_worst_gain >= 0.0) || !(o.min_deficit_gain >= 0.0))
    return bad("the convergence gains", std::min(o.min_worst_gain, o.min_deficit_gain), ">= 0");
  if (!(o.reconnect.max_operations_per_tet >= 0.0))
    return bad("the operation limit per tet", o.reconnect.max_operations_per_tet, ">= 0");
  return {};
}

namespace {

struct Standing {
  double worst = std::numeric_limits<double>::infinity();
  double deficit = 0.0;
};

// The worst quality and the deficit, from the cache (a dead slot's
// +infinity counts in neither).
Standing Measure(const TetQualityCache& cache, double threshold) {
  Standing s;
  for (Index t = 0; t < cache.size(); ++t) {
    const double q = cache[t];
    s.worst = std::min(s.worst, q);
    if (q < threshold) s.deficit += threshold - q;
  }
  return s;
}

}  // namespace

ScheduleSummary RunQualitySchedule(TetMesh& mesh, SwapContext& context, const ScheduleOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto since = [](Clock::time_point from) { return std::chrono::duration<double>(Clock::now() - from).count(); };
  ScheduleSummary summary;
  const quality::TetQuality& quality = options.reconnect.rules.quality;
  const double threshold = options.reconnect.threshold;
  // Every stage reads qualities from here and refreshes what it changes:
  // the whole-mesh scans of a round then read one double per tet.
  std::optional<TetQualityCache> own_cache;
  TetQualityCache& cache = options.cache != nullptr ? *options.cache : own_cache.emplace(mesh, quality);
  if (options.spatial_order) cache.Reorder(mesh, SpatialTetOrder(mesh));
  Standing standing = Measure(cache, threshold);
  summary.worst_before = standing.worst;
  summary.deficit_before = standing.deficit;
  ReconnectOptions reconnect = options.reconnect;
  reconnect.stop = options.stop;
  reconnect.cache = &cache;
  SmoothOptions smooth = options.smooth;
  smooth.stop = nullptr;  // polled here, between moves
  if (options.solver_max_iterations > 0) smooth.solver.max_iterations = options.solver_max_iterations;
  const auto budget =
      static_cast<std::int64_t>(options.smoothing_calls_per_vertex * static_cast<double>(mesh.NumVertices()));
  const auto stopped = [&] { return options.stop != nullptr && options.stop->ShouldStop(); };

  std::vector<std::pair<double, Index>> candidates;
  std::vector<double> vertex_key(mesh.NumVertices());
  // Vertices that changed in this round (moved by smoothing, or of a
  // lookahead's tets) and the active set of the next round's reconnection:
  // those and their neighbours. The pass's own new tets join its queue at
  // once, so the next pass need not look at them again (measured on the
  // boiler: the same meshes, 7 % fewer instructions).
  std::vector<char> changed(mesh.NumVertices(), 0), active;
  double window = options.focus_window;
  const auto release_floor = [&] {
    if (!options.release_locked_floor || !(reconnect.rules.locked_floor > standing.worst)) return false;
    reconnect.rules.locked_floor = -std::numeric_limits<double>::infinity();
    summary.floor_released = 1;
    active.clear();  // every tet may have a plan now
    return true;
  };
  // The next pass looks near the changes only: the vertices of the tets
  // with a changed vertex.
  const auto mark_active = [&] {
    if (active.empty()) return;  // every tet is queued anyway
    for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
      if (!mesh.IsLive(t)) continue;
      const Tet& tv = mesh.TetVertices(t);
      if (changed[tv[0]] || changed[tv[1]] || changed[tv[2]] || changed[tv[3]])
        for (const Index v : tv) active[v] = 1;
    }
    std::fill(changed.begin(), changed.end(), 0);
  };
  LookaheadOptions lookahead;
  double lookahead_found_nothing_at = -std::numeric_limits<double>::infinity();
  lookahead.smooth = smooth;
  lookahead.touched_vertices = &changed;
  lookahead.cache = &cache;
  lookahead.stop = options.stop;
  const bool slide = options.boundary == BoundaryMode::kSlide;
  // The sliding freedom of each vertex (rebuilt every round), for the
  // focused smoothing and the lookahead.
  SlideConstraints constraints;
  // The focused smoothing's incidence and boundary flags, rebuilt only
  // after the connectivity changed (a reconnection or a lookahead applied).
  SmoothTopology topology;
  bool topology_current = false;
  const auto connectivity_changed = [&] {
    topology = SmoothTopology{};  // its memory is not held through the reconnections
    topology_current = false;
  };
  summary.termination = ScheduleTermination::kRoundsDone;
  for (int round = 0; round < options.max_rounds; ++round) {
    ScheduleRound r;
    const auto round_start = Clock::now();
    reconnect.active_vertices = active;
    r.reconnect = ReconnectPass(mesh, context, reconnect);
    r.reconnect_seconds = since(round_start);
    summary.reconnections += r.reconnect.Applied();
    if (r.reconnect.Applied() > 0) connectivity_changed();
    if (r.reconnect.termination == ReconnectTermination::kStopped) {
      summary.termination = ScheduleTermination::kStopped;
    } else {
      // Focused smoothing: the vertices of the bad tets, worst tet first.
      // Compacting keeps the incidence in slot order, as a fresh build
      // after every round had it.
      cache.Compact(mesh);
      if (!topology_current) {
        topology = SmoothTopology::Build(mesh);
        topology_current = true;
      }
      const auto smoother = MakeVertexSmoother(smooth, mesh, topology);
      if (slide) constraints = SlideConstraints::Build(mesh, context.facets(), context.rules().tolerance);
      BoundarySlider slider(smooth, mesh, topology, constraints, context.volume_budget(), context.volume_change());
      // The smoother raises its own criterion's local minimum. When the
      // decisions use another measure, a move must not lower that one's
      // either, or the worst quality could fall: such a move is undone.
      const bool check_decision_measure =
          quality.is_custom() || quality.criterion() != smooth.spec.criterion || !smooth.spec.RequiresImprovement();
      // The minimum over v's tets, from the cache.
      const auto local_min = [&](Index v) {
        double m = std::numeric_limits<double>::infinity();
        for (const Index t : topology.incidence.Of(v)) m = std::min(m, cache[t]);
        return m;
      };
      const double focus = std::min(threshold + options.threshold_margin, r.reconnect.worst_after + window);
      const auto smoothing_start = Clock::now();
      for (int sweep = 0; sweep < options.smoothing_sweeps; ++sweep) {
        std::fill(vertex_key.begin(), vertex_key.end(), std::numeric_limits<double>::infinity());
        for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
          const double q = cache[t];  // the mesh is compact: every slot is live
          if (!(q < focus)) continue;
          for (const Index v : mesh.TetVertices(t)) vertex_key[v] = std::min(vertex_key[v], q);
        }
        candidates.clear();
        for (Index v = 0; v < mesh.NumVertices(); ++v) {
          if (vertex_key[v] < std::numeric_limits<double>::infinity() &&
              (topology.IsMovable(v) || (slide && constraints.IsSlidable(v))))
            candidates.emplace_back(vertex_key[v], v);
        }
        std::sort(candidates.begin(), candidates.end());
        std::int64_t moved = 0;
        for (const auto& [key, v] : candidates) {
          if (summary.smoothing_calls >= budget) break;
          if (stopped()) {
            summary.termination = ScheduleTermination::kStopped;
            break;
          }
          ++summary.smoothing_calls;
          ++r.smoothing_calls;
          const Eigen::Vector3d old_position = mesh.Point(v);
          const double old_min = check_decision_measure ? local_min(v) : 0.0;
          const bool on_boundary = !topology.IsMovable(v);
          if ((on_boundary ? slider.Move(v) : smoother->Move(v)) != MoveResult::kApplied) continue;
          cache.Refresh(topology.incidence.Of(v));
          if (check_decision_measure && !(local_min(v) >= old_min)) {
            if (on_boundary) slider.Undo(v, old_position);
            else mesh.SetPoint(v, old_position);
            cache.Refresh(topology.incidence.Of(v));
            continue;
          }
          ++moved;
          changed[v] = 1;
          if (on_boundary) ++summary.boundary_moves;
        }
        r.smoothing_moves += moved;
        if (moved == 0 || summary.termination == ScheduleTermination::kStopped) break;
      }
      r.smoothing_seconds = since(smoothing_start);
      summary.smoothing_moves += r.smoothing_moves;
      if (slide) context.Spend(slider.volume_change() - context.volume_change());
      if (options.incremental) {
        active.assign(mesh.NumVertices(), 0);
        mark_active();
      }
    }
    const Standing after = Measure(cache, threshold);
    r.worst = after.worst;
    r.deficit = after.deficit;
    r.seconds = since(round_start);
    summary.rounds.push_back(r);
    if (summary.termination == ScheduleTermination::kStopped) break;
    const bool worst_stalled = after.worst - standing.worst < options.min_worst_gain;
    const bool deficit_stalled = standing.deficit - after.deficit <= options.min_deficit_gain * standing.deficit;
    standing = after;
    if (summary.smoothing_calls >= budget) {
      summary.termination = ScheduleTermination::kBudgetSpent;
      break;
    }
    // The worst tets may need a reconnection that pays only after
    // smoothing: the lookahead runs at stalls, on lookahead_tets tets, and
    // after the other rounds on lookahead_round_tets. One that found
    // nothing is not repeated until the worst quality moves.
    lookahead.max_tets =
        worst_stalled ? options.lookahead_tets : std::min(options.lookahead_tets, options.lookahead_round_tets);
    if (lookahead.max_tets > 0 && standing.worst > lookahead_found_nothing_at) {
      lookahead.rules = reconnect.rules;
      lookahead.slide = slide ? &constraints : nullptr;
      const auto lookahead_start = Clock::now();
      const LookaheadSummary l = LookaheadPass(mesh, context, lookahead);
      summary.rounds.back().lookahead_seconds = since(lookahead_start);
      summary.rounds.back().seconds = since(round_start);
      ++summary.lookahead_passes;
      summary.lookahead_smoothing_calls += l.smoothing_calls;
      summary.lookahead_applied += l.applied;
      if (l.applied == 0) lookahead_found_nothing_at = standing.worst;
      if (l.applied > 0) {
        connectivity_changed();
        if (options.incremental) mark_active();
        else std::fill(changed.begin(), changed.end(), 0);
        standing = Measure(cache, threshold);
        summary.rounds.back().lookahead_applied = l.applied;
        summary.rounds.back().worst = standing.worst;
        summary.rounds.back().deficit = standing.deficit;
        summary.rounds.back().seconds = since(round_start);  // measuring included
        continue;
      }
    }
    const bool whole = !(r.reconnect.worst_after + window < threshold + options.threshold_margin);
    if (worst_stalled && !whole) {
      window *= 2.0;
      continue;
    }
    // The locked floor kept tets of four fixed vertices from being created
    // below the threshold while smoothing could still do better. Once the
    // worst quality stalls, a locked tet above it is a gain.
    if (worst_stalled && release_floor()) continue;
    if (worst_stalled && deficit_stalled) {
      summary.termination = ScheduleTermination::kConverged;
      break;
    }
  }
  // The same at the end, with one more reconnection pass.
  if (summary.termination != ScheduleTermination::kStopped && release_floor()) {
    ScheduleRound r;
    const auto round_start = Clock::now();
    reconnect.active_vertices = active;
    r.reconnect = ReconnectPass(mesh, context, reconnect);
    r.reconnect_seconds = since(round_start);
    summary.reconnections += r.reconnect.Applied();
    const Standing after = Measure(cache, threshold);
    r.worst = after.worst;
    r.deficit = after.deficit;
    r.seconds = since(round_start);
    standing = after;
    summary.rounds.push_back(r);
  }
  cache.Compact(mesh);
  summary.worst_after = standing.worst;
  summary.deficit_after = standing.deficit;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace tetopt
