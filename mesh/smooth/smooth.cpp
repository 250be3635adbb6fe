#include "mesh/smooth/smooth.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>

#include "mesh/core/enum_names.h"
#include "mesh/core/error.h"
#include "mesh/core/parallel_for.h"
#include "mesh/smooth/global_smooth.h"
#include "mesh/smooth/hex_boundary_slide.h"
#include "mesh/smooth/smooth_schedule.h"
#include "quality/criterion.h"

namespace tetopt {

const char* ToString(SmoothTermination termination) {
  switch (termination) {
    case SmoothTermination::kPassesDone: return "passes_done";
    case SmoothTermination::kConverged: return "converged";
    case SmoothTermination::kNothingToMove: return "nothing_to_move";
    case SmoothTermination::kStopped: return "stopped";
  }
  return "unknown";
}

bool FromString(std::string_view name, SmoothTermination* termination) {
  return FromStringAmong(name,
                         {SmoothTermination::kPassesDone, SmoothTermination::kConverged,
                          SmoothTermination::kNothingToMove, SmoothTermination::kStopped},
                         termination);
}

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The whole-mesh report of the element type (the tet one on threads).
QualityReport Report(const TetMesh& mesh, int threads) { return ComputeQualityReport(mesh, threads); }
HexQualityReport Report(const HexMesh& mesh, int) { return ComputeQualityReport(mesh); }

/// The criterion's quality of every live cell with at least one interior
/// vertex into cell_quality (+infinity for the others and for dead slots);
/// returns the minimum over those movable cells. Up to `threads` threads.
template <typename E>
double MovableMinimum(const typename E::Mesh& mesh, const SmoothTopology& topology,
                      typename E::Criterion criterion, std::vector<double>& cell_quality, int threads) {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  cell_quality.assign(E::NumCellSlots(mesh), kNone);
  ParallelFor(E::NumCellSlots(mesh), threads, 8192, [&](std::int64_t begin, std::int64_t end, int) {
    for (Index t = static_cast<Index>(begin); t < end; ++t) {
      if (!E::IsLive(mesh, t)) continue;
      const std::span<const Index> cell = E::CellVertices(mesh, t);
      if (std::all_of(cell.begin(), cell.end(), [&](Index v) { return topology.boundary[v] != 0; }))
        continue;
      cell_quality[t] = E::CellQuality(mesh, t, criterion);
    }
  });
  // std::min never takes a NaN from its second argument: the result is +inf or a number.
  double minimum = kNone;
  for (const double q : cell_quality) minimum = std::min(minimum, q);
  return minimum;
}

/// Sorts the interior vertices by their local minimum (the smallest quality
/// of their cells), worst first; ties keep increasing index order.
void RankWorstFirst(const SmoothTopology& topology, const std::vector<double>& cell_quality,
                    std::vector<Index>& order, std::vector<double>& key) {
  key.assign(topology.boundary.size(), 0.0);
  for (const Index v : order) {
    double k = std::numeric_limits<double>::infinity();
    for (const Index t : topology.incidence.Of(v)) k = std::min(k, cell_quality[t]);
    key[v] = k;
  }
  std::stable_sort(order.begin(), order.end(),
                   [&key](Index a, Index b) { return key[a] < key[b]; });
}

/// The vertices of order, in order, whose local minimum is below `below`.
/// After the first pass (`moved` not null) a vertex is left out if neither
/// it nor any vertex of its cells moved in the last pass: its patch is as
/// it was when the smoother last failed to improve it.
template <typename E>
void SelectBelow(const typename E::Mesh& mesh, const SmoothTopology& topology, const std::vector<double>& cell_quality,
                 const std::vector<Index>& order, double below, const std::vector<char>* moved,
                 std::vector<Index>& out) {
  out.clear();
  for (const Index v : order) {
    const auto cells = topology.incidence.Of(v);
    if (!std::any_of(cells.begin(), cells.end(), [&](Index t) { return cell_quality[t] < below; })) continue;
    if (moved != nullptr && !(*moved)[v]) {
      const bool neighbour_moved = std::any_of(cells.begin(), cells.end(), [&](Index t) {
        const std::span<const Index> cell = E::CellVertices(mesh, t);
        return std::any_of(cell.begin(), cell.end(), [&](Index u) { return (*moved)[u] != 0; });
      });
      if (!neighbour_moved) continue;
    }
    out.push_back(v);
  }
}

/// The focus threshold of a pass: focus_below, or lower, just above the
/// quality of the worst `worst` fraction of the movable cells (those with a
/// finite quality in cell_quality). `scratch` is reused.
double FocusThreshold(const std::vector<double>& cell_quality, double below, double worst, std::vector<double>& scratch) {
  if (!(worst > 0.0)) return below;
  scratch.clear();
  for (const double q : cell_quality)
    if (q < std::numeric_limits<double>::infinity()) scratch.push_back(q);
  if (scratch.empty()) return below;
  const std::size_t k = std::min(scratch.size() - 1, static_cast<std::size_t>(worst * static_cast<double>(scratch.size())));
  std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(k), scratch.end());
  return std::min(below, std::nextafter(scratch[k], std::numeric_limits<double>::infinity()));
}

SmoothCounters Difference(const SmoothCounters& later, const SmoothCounters& earlier) {
  SmoothCounters d;
  for (int k = 0; k < kNumMoveResults; ++k) d.results[k] = later.results[k] - earlier.results[k];
  for (int k = 0; k < kNumSolverTerminations; ++k)
    d.terminations[k] = later.terminations[k] - earlier.terminations[k];
  d.solver_iterations = later.solver_iterations - earlier.solver_iterations;
  d.function_evaluations = later.function_evaluations - earlier.function_evaluations;
  d.gradient_evaluations = later.gradient_evaluations - earlier.gradient_evaluations;
  return d;
}

/// One sliding pass over the slidable boundary vertices in index order;
/// true if `stop` said stop. Counts the applied moves into *slid.
bool SlidePass(HexBoundarySlider& slider, const SlideConstraints& constraints, StopCheck* stop, std::int64_t* slid) {
  for (Index v = 0; v < static_cast<Index>(constraints.kind.size()); ++v) {
    if (!constraints.IsSlidable(v)) continue;
    if (stop != nullptr && stop->ShouldStop()) return true;
    *slid += slider.Move(v) == MoveResult::kApplied;
  }
  return false;
}

/// The passes of global:<criterion>: each one Ceres solve over every free
/// vertex (mesh/smooth/global_smooth.h), reported like a pass of moves: a
/// call per interior vertex, accepted where the vertex moved.
template <typename E>
BasicSmoothSummary<E> GlobalPasses(typename E::Mesh& mesh, const BasicSmoothOptions<typename E::Criterion>& options,
                                   const SmoothTopology& topology, BasicSmoothSummary<E> summary,
                                   Clock::time_point start,
                                   const std::function<void(const BasicSmoothPassStats<E>&)>& on_pass) {
  double previous_minimum = summary.criterion_minimum_before;
  summary.termination = SmoothTermination::kPassesDone;
  std::vector<double> cell_quality;
  for (int pass = 1; pass <= options.passes; ++pass) {
    if (options.stop != nullptr && options.stop->ShouldStop()) {
      summary.termination = SmoothTermination::kStopped;
      break;
    }
    const Clock::time_point pass_start = Clock::now();
    const GlobalPassResult g = GlobalSmoothPass(mesh, topology, options);
    if (g.termination == GlobalTermination::kStopped) summary.termination = SmoothTermination::kStopped;
    BasicSmoothPassStats<E> stats;
    stats.seconds = SecondsSince(pass_start);
    stats.pass = pass;
    stats.counters.results[static_cast<int>(MoveResult::kApplied)] = g.moved;
    stats.counters.results[static_cast<int>(MoveResult::kNoImprovement)] = summary.interior_vertices - g.moved;
    stats.counters.solver_iterations = g.iterations;
    stats.counters.function_evaluations = g.evaluations;
    stats.counters.gradient_evaluations = g.evaluations;
    stats.calls = stats.counters.Calls();
    stats.accepted = stats.counters.Accepted();
    stats.us_per_call = stats.calls > 0 ? 1e6 * stats.seconds / static_cast<double>(stats.calls) : 0.0;
    stats.criterion_minimum =
        MovableMinimum<E>(mesh, topology, options.spec.criterion, cell_quality, options.threads);
    stats.quality = Report(mesh, options.threads);
    summary.passes.push_back(stats);
    summary.counters.Add(stats.counters);
    if (on_pass) on_pass(stats);
    const double gain = stats.criterion_minimum - previous_minimum;
    previous_minimum = stats.criterion_minimum;
    if (summary.termination == SmoothTermination::kStopped) break;
    if (stats.accepted == 0 || gain < options.min_pass_improvement) {
      summary.termination = SmoothTermination::kConverged;
      break;
    }
  }
  summary.criterion_minimum_after = previous_minimum;
  summary.after = summary.passes.empty() ? summary.before : summary.passes.back().quality;
  summary.seconds = SecondsSince(start);
  return summary;
}

template <typename E>
BasicSmoothSummary<E> SmoothCells(typename E::Mesh& mesh, const BasicSmoothOptions<typename E::Criterion>& options,
                                  const std::function<void(const BasicSmoothPassStats<E>&)>& on_pass) {
  if (options.passes < 0)
    throw Error("smoothing: the number of passes must be >= 0, got " +
                std::to_string(options.passes));
  if (options.threads < 0)
    throw Error("smoothing: the number of threads must be >= 0, got " +
                std::to_string(options.threads));
  if (std::isnan(options.focus_below)) throw Error("smoothing: focus_below is NaN");
  if (!(options.focus_worst >= 0.0 && options.focus_worst <= 1.0))
    throw Error("smoothing: focus_worst must be in [0, 1]");
  const Clock::time_point start = Clock::now();
  BasicSmoothSummary<E> summary;
  summary.spec = options.spec;
  summary.before = Report(mesh, options.threads);

  const SmoothTopology topology = SmoothTopology::Build(mesh);
  summary.fixed_floor = E::ComputeFloor(mesh, topology.boundary);
  std::vector<Index> order;
  for (Index v = 0; v < mesh.NumVertices(); ++v) {
    if (topology.IsMovable(v)) order.push_back(v);
  }
  summary.interior_vertices = static_cast<Index>(order.size());
  std::vector<double> cell_quality;
  std::vector<double> key;
  std::vector<double> focus_scratch;
  summary.criterion_minimum_before =
      MovableMinimum<E>(mesh, topology, options.spec.criterion, cell_quality, options.threads);
  summary.criterion_minimum_after = summary.criterion_minimum_before;
  summary.after = summary.before;
  if (order.empty()) {
    summary.termination = SmoothTermination::kNothingToMove;
    summary.seconds = SecondsSince(start);
    return summary;
  }

  if (options.spec.method == SmoothMethod::kGlobal) return GlobalPasses<E>(mesh, options, topology, std::move(summary), start, on_pass);
  BasicSmoothSchedule<E> schedule(options, mesh, topology);
  // Hex boundary sliding: the facets and the budget are those of the start.
  SlideConstraints slide_constraints;
  std::unique_ptr<HexBoundarySlider> slider;
  if constexpr (std::is_same_v<E, HexElement>) {
    if (options.slide_boundary) {
      double noise = 0.0;
      slide_constraints = HexSlideConstraints(mesh, options.slide_tolerance, &noise);
      // As for tets: 1e-12 of the volume, or the input's own rounding.
      slider = std::make_unique<HexBoundarySlider>(options, mesh, topology, slide_constraints,
                                                   std::max(1e-12 * std::abs(HexDomainVolume(mesh)), noise));
    }
  }
  double previous_minimum = summary.criterion_minimum_before;
  summary.termination = SmoothTermination::kPassesDone;
  const bool focused = options.focus_below < std::numeric_limits<double>::infinity() || options.focus_worst > 0.0;
  std::vector<Index> focus;
  for (int pass = 1; pass <= options.passes; ++pass) {
    // Mesh order is increasing index, which `order` holds until a ranking.
    if (options.order == SmoothOrder::kWorstFirst) RankWorstFirst(topology, cell_quality, order, key);
    if (focused) {
      const double below = FocusThreshold(cell_quality, options.focus_below, options.focus_worst, focus_scratch);
      SelectBelow<E>(mesh, topology, cell_quality, order, below, pass > 1 ? &schedule.moved() : nullptr, focus);
    }
    const SmoothCounters earlier = schedule.counters();
    const Clock::time_point pass_start = Clock::now();
    // The focus changes from pass to pass, and so must its colouring.
    bool stopped = schedule.Pass(focused ? focus : order, options.order == SmoothOrder::kWorstFirst || focused,
                                 options.stop);
    std::int64_t slid = 0;
    if constexpr (std::is_same_v<E, HexElement>) {
      if (slider && !stopped) stopped = SlidePass(*slider, slide_constraints, options.stop, &slid);
    }
    BasicSmoothPassStats<E> stats;
    stats.seconds = SecondsSince(pass_start);
    stats.pass = pass;
    stats.counters = Difference(schedule.counters(), earlier);
    stats.calls = stats.counters.Calls();
    stats.accepted = stats.counters.Accepted();
    stats.us_per_call = stats.calls > 0 ? 1e6 * stats.seconds / static_cast<double>(stats.calls) : 0.0;
    stats.slid = slid;
    if (stopped) summary.termination = SmoothTermination::kStopped;
    if (stopped && stats.calls == 0) break;  // stopped before the pass began
    stats.criterion_minimum =
        MovableMinimum<E>(mesh, topology, options.spec.criterion, cell_quality, options.threads);
    stats.quality = Report(mesh, options.threads);
    summary.passes.push_back(stats);
    if (on_pass) on_pass(stats);
    if (stopped) {
      previous_minimum = stats.criterion_minimum;
      break;
    }
    const double gain = stats.criterion_minimum - previous_minimum;
    previous_minimum = stats.criterion_minimum;
    if ((stats.accepted == 0 && stats.slid == 0) || gain < options.min_pass_improvement) {
      summary.termination = SmoothTermination::kConverged;
      break;
    }
  }
  summary.counters = schedule.counters();
  summary.colours = schedule.colours();
  summary.criterion_minimum_after = previous_minimum;
  summary.after = summary.passes.empty() ? summary.before : summary.passes.back().quality;
  summary.seconds = SecondsSince(start);
  return summary;
}

template <typename E>
std::vector<BasicSmoothSummary<E>> RunStages(
    typename E::Mesh& mesh, const std::vector<BasicSmoothOptions<typename E::Criterion>>& stages,
    const std::function<void(const BasicSmoothPassStats<E>&)>& on_pass) {
  std::vector<BasicSmoothSummary<E>> out;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const int stage = static_cast<int>(k);
    out.push_back(SmoothCells<E>(mesh, stages[k], [&](const BasicSmoothPassStats<E>& p) {
      if (!on_pass) return;
      BasicSmoothPassStats<E> numbered = p;
      numbered.stage = stage;
      on_pass(numbered);
    }));
    for (auto& p : out.back().passes) p.stage = stage;
    if (out.back().termination == SmoothTermination::kStopped) break;
  }
  return out;
}

template <typename E>
BasicSmoothSummary<E> Combine(const std::vector<BasicSmoothSummary<E>>& stages) {
  if (stages.empty()) throw Error("smoothing: no stage to combine");
  if (stages.size() == 1) return stages.front();
  BasicSmoothSummary<E> all = stages.back();
  all.before = stages.front().before;
  all.criterion_minimum_before = stages.front().criterion_minimum_before;
  all.fixed_floor = stages.front().fixed_floor;
  all.passes.clear();
  all.counters = SmoothCounters{};
  all.seconds = 0.0;
  for (const auto& s : stages) {
    all.passes.insert(all.passes.end(), s.passes.begin(), s.passes.end());
    all.counters.Add(s.counters);
    all.seconds += s.seconds;
  }
  return all;
}

}  // namespace

std::vector<SmoothSummary> SmoothStages(TetMesh& mesh, const std::vector<SmoothOptions>& stages,
                                        const SmoothPassCallback& on_pass) {
  return RunStages<TetElement>(mesh, stages, on_pass);
}

std::vector<HexSmoothSummary> SmoothStages(HexMesh& mesh, const std::vector<HexSmoothOptions>& stages,
                                           const HexSmoothPassCallback& on_pass) {
  return RunStages<HexElement>(mesh, stages, on_pass);
}

SmoothSummary CombineStages(const std::vector<SmoothSummary>& stages) { return Combine(stages); }
HexSmoothSummary CombineStages(const std::vector<HexSmoothSummary>& stages) { return Combine(stages); }

SmoothSummary SmoothMesh(TetMesh& mesh, const SmoothOptions& options, const SmoothPassCallback& on_pass) {
  return SmoothCells<TetElement>(mesh, options, on_pass);
}

HexSmoothSummary SmoothMesh(HexMesh& mesh, const HexSmoothOptions& options,
                            const HexSmoothPassCallback& on_pass) {
  return SmoothCells<HexElement>(mesh, options, on_pass);
}

}  // namespace tetopt
