#include "mesh/improve/lookahead.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "mesh/core/error.h"
#include "mesh/reconnect/edge_removal.h"
#include "mesh/reconnect/multi_face_removal.h"
#include "mesh/smooth/vertex_smoother.h"

namespace tetopt {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Move {
  Index v;
  Eigen::Vector3d x;
};

// Scores plans on a copy of their neighbourhood: the tets a plan removes
// and the whole stars of its free vertices, so that smoothing there sees
// every tet a move changes.
class PlanScorer {
 public:
  PlanScorer(const TetMesh& mesh, const SwapContext& context, const TetQualityCache& cache,
             const LookaheadOptions& options)
      : mesh_(mesh), context_(context), cache_(cache), options_(options), smooth_(options.smooth),
        local_of_(mesh.NumVertices(), kNoIndex) {
    if (options.solver_max_iterations > 0) smooth_.solver.max_iterations = options.solver_max_iterations;
  }

  // The neighbourhood's minimum quality after smoothing, -infinity if the
  // copy cannot be built; its minimum before in *before, the free vertices'
  // new positions in *moves, and the domain volume change of the slides
  // among them in *volume_change.
  double Score(const Reconnection& plan, double* before, std::vector<Move>* moves, double* volume_change) {
    *volume_change = 0.0;
    moves->clear();
    const quality::TetQuality& quality = options_.rules.quality;
    free_.clear();
    for (int i = 0; i < plan.num_new; ++i)
      for (const Index v : plan.new_tets[i])
        if (IsFree(v) && std::find(free_.begin(), free_.end(), v) == free_.end()) free_.push_back(v);
    region_.assign(plan.old_tets.begin(), plan.old_tets.begin() + plan.num_old);
    for (const Index v : free_) {
      mesh_.VertexStar(v, star_);
      region_.insert(region_.end(), star_.begin(), star_.end());
    }
    std::sort(region_.begin(), region_.end());
    region_.erase(std::unique(region_.begin(), region_.end()), region_.end());
    *before = kInfinity;
    for (const Index t : region_) *before = std::min(*before, cache_[t]);

    // The copy: the kept tets of the neighbourhood and the plan's new ones.
    MeshData data;
    const auto local = [&](Index v) {
      if (local_of_[v] == kNoIndex) {
        local_of_[v] = static_cast<Index>(data.points.size());
        data.points.push_back(mesh_.Point(v));
        globals_.push_back(v);
      }
      return local_of_[v];
    };
    globals_.clear();
    const auto add = [&](const Tet& v, int region) {
      data.tets.push_back({local(v[0]), local(v[1]), local(v[2]), local(v[3])});
      data.regions.push_back(region);
    };
    const auto removed = plan.old_tets.begin(), removed_end = plan.old_tets.begin() + plan.num_old;
    for (const Index t : region_)
      if (std::find(removed, removed_end, t) == removed_end) add(mesh_.TetVertices(t), mesh_.Region(t));
    for (int i = 0; i < plan.num_new; ++i) add(plan.new_tets[i], plan.region);
    TetMesh copy;
    try {
      copy = TetMesh::Build(std::move(data));
    } catch (const Error&) {
      Reset();
      return -kInfinity;  // not a valid neighbourhood; the plan is not taken
    }
    SmoothTopology topology{BuildIncidence(copy), std::vector<char>(copy.NumVertices(), 1)};
    // Sliding vertices keep their facet's or segment's freedom on the copy,
    // whose own boundary is elsewhere.
    local_slide_.kind.assign(copy.NumVertices(), SlideKind::kFixed);
    local_slide_.direction.assign(copy.NumVertices(), Eigen::Vector3d::Zero());
    for (const Index v : free_) {
      if (!context_.IsFixed(v)) {
        topology.boundary[local_of_[v]] = 0;
      } else {
        local_slide_.kind[local_of_[v]] = options_.slide->kind[v];
        local_slide_.direction[local_of_[v]] = options_.slide->direction[v];
      }
    }
    const auto smoother = MakeVertexSmoother(smooth_, copy, topology);
    const double base_change = context_.volume_change() + plan.volume_change;
    BoundarySlider slider(smooth_, copy, topology, local_slide_, context_.volume_budget(), base_change);
    for (int sweep = 0; sweep < options_.sweeps; ++sweep) {
      bool moved = false;
      for (const Index v : free_) {
        const Index x = local_of_[v];
        const MoveResult result = context_.IsFixed(v) ? slider.Move(x) : smoother->Move(x);
        ++calls_;
        moved = result == MoveResult::kApplied || moved;
      }
      if (!moved) break;
    }
    *volume_change = slider.volume_change() - base_change;
    double after = kInfinity;
    for (Index t = 0; t < copy.NumTetSlots(); ++t) after = std::min(after, TetQualityOf(copy, quality, t));
    for (const Index v : free_)
      if (copy.Point(local_of_[v]) != mesh_.Point(v)) moves->push_back({v, copy.Point(local_of_[v])});
    Reset();
    return after;
  }

  /// Vertex moves tried on copies so far.
  std::int64_t calls() const { return calls_; }

 private:
  bool IsFree(Index v) const {
    return !context_.IsFixed(v) || (options_.slide != nullptr && options_.slide->IsSlidable(v));
  }

  void Reset() {
    for (const Index v : globals_) local_of_[v] = kNoIndex;
    globals_.clear();
  }

  const TetMesh& mesh_;
  const SwapContext& context_;
  const TetQualityCache& cache_;
  const LookaheadOptions& options_;
  SmoothOptions smooth_;  // options_.smooth with the lookahead's iteration limit
  std::vector<Index> local_of_, globals_, free_, region_, star_;
  SlideConstraints local_slide_;
  std::int64_t calls_ = 0;
};

}  // namespace

LookaheadSummary LookaheadPass(TetMesh& mesh, SwapContext& context, const LookaheadOptions& options) {
  LookaheadSummary summary;
  std::optional<TetQualityCache> own_cache;
  TetQualityCache& cache = options.cache != nullptr ? *options.cache : own_cache.emplace(mesh, options.rules.quality);
  ReconnectRules rules = options.rules;
  rules.require_improvement = false;

  const double worst_quality = cache.Min();
  summary.worst_before = summary.worst_after = worst_quality;
  std::vector<std::pair<double, Index>> worst;
  for (Index t = 0; t < mesh.NumTetSlots(); ++t)  // a dead slot's +infinity is never below
    if (cache[t] < worst_quality + options.window) worst.emplace_back(cache[t], t);
  std::sort(worst.begin(), worst.end());
  if (static_cast<int>(worst.size()) > options.max_tets) worst.resize(std::max(options.max_tets, 0));
  std::vector<Tet> tried;
  for (const auto& [q, t] : worst) tried.push_back(mesh.TetVertices(t));

  PlanScorer scorer(mesh, context, cache, options);
  std::vector<Index> star;
  std::vector<Move> moves, best_moves;
  for (std::size_t i = 0; i < worst.size(); ++i) {
    if (options.stop != nullptr && options.stop->ShouldStop()) break;
    const Index t = worst[i].second;
    // An earlier plan may have removed it (and its slot be reused).
    if (!mesh.IsLive(t) || mesh.TetVertices(t) != tried[i]) continue;
    ++summary.tets_tried;
    Reconnection plan, best;
    double best_gain = 0.0, best_volume = 0.0;
    const auto consider = [&](ReconnectResult result) {
      if (result != ReconnectResult::kApplied) return;
      ++summary.plans_scored;
      double before = 0.0, volume = 0.0;
      const double after = scorer.Score(plan, &before, &moves, &volume);
      const double gain = after - before;
      if (after > before + rules.relative_margin * std::abs(before) && gain > best_gain) {
        best_gain = gain;
        best = plan;
        best_moves = moves;
        best_volume = volume;
      }
    };
    const Tet v = mesh.TetVertices(t);
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) consider(PlanEdgeRemoval(mesh, context, rules, t, v[a], v[b], &plan));
    for (int f = 0; f < 4; ++f)
      if (!mesh.IsBoundaryFace(t, f)) consider(PlanMultiFaceRemoval(mesh, context, rules, t, f, &plan));
    if (!(best_gain > 0.0)) continue;
    std::array<Index, kMaxNewTets> ids;
    if (ApplyReconnection(mesh, context, best, ids.data()) != ReconnectResult::kApplied) continue;
    for (const Move& m : best_moves) mesh.SetPoint(m.v, m.x);
    cache.Refresh(std::span<const Index>(best.old_tets.data(), best.num_old));
    cache.Refresh(std::span<const Index>(ids.data(), best.num_new));
    for (const Move& m : best_moves) cache.RefreshStar(m.v, star);
    context.Spend(best_volume);
    ++summary.applied;
    summary.moves += static_cast<std::int64_t>(best_moves.size());
    if (options.touched_vertices != nullptr) {
      for (int k = 0; k < best.num_new; ++k)
        for (const Index x : mesh.TetVertices(ids[k])) (*options.touched_vertices)[x] = 1;
      for (const Move& m : best_moves) (*options.touched_vertices)[m.v] = 1;
    }
  }
  summary.smoothing_calls = scorer.calls();
  summary.worst_after = cache.Min();
  return summary;
}

}  // namespace tetopt
