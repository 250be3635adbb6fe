#include "mesh/reconnect/reconnect_pass.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <optional>
#include <queue>
#include <utility>
#include <vector>

#include "mesh/core/enum_names.h"
#include "mesh/reconnect/edge_removal.h"
#include "mesh/reconnect/multi_face_removal.h"

namespace tetopt {

const char* ToString(ReconnectTermination termination) {
  switch (termination) {
    case ReconnectTermination::kQueueEmpty: return "queue_empty";
    case ReconnectTermination::kOperationLimit: return "operation_limit";
    case ReconnectTermination::kStopped: return "stopped";
  }
  return "unknown";
}

bool FromString(std::string_view name, ReconnectTermination* termination) {
  return FromStringAmong(name,
                         {ReconnectTermination::kQueueEmpty, ReconnectTermination::kOperationLimit,
                          ReconnectTermination::kStopped},
                         termination);
}

namespace {

// A cache hint for the tet planned next: the points of its vertices and
// its face neighbours, the first things its plans read. A large mesh's
// worst-first order jumps across memory; loading these while the current
// tet is planned hides part of that.
void PrefetchNeighbourhood(const TetMesh& mesh, Index t) {
  if (!mesh.IsLive(t)) return;
  for (const Index v : mesh.TetVertices(t)) __builtin_prefetch(mesh.Point(v).data());
  for (int f = 0; f < 4; ++f)
    if (!mesh.IsBoundaryFace(t, f)) mesh.PrefetchTet(FaceTet(mesh.Neighbor(t, f)));
}

}  // namespace

ReconnectSummary ReconnectPass(TetMesh& mesh, SwapContext& context, const ReconnectOptions& options) {
  ReconnectSummary summary;
  std::optional<TetQualityCache> own_cache;
  TetQualityCache& cache = options.cache != nullptr ? *options.cache : own_cache.emplace(mesh, options.rules.quality);
  using Entry = std::pair<double, Index>;
  std::vector<Entry> heap;
  double worst = std::numeric_limits<double>::infinity();
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
    const double q = cache[t];  // +infinity for a dead slot: never queued
    worst = std::min(worst, q);
    if (!(q < options.threshold)) continue;
    if (!options.active_vertices.empty()) {
      const Tet& v = mesh.TetVertices(t);
      if (!(options.active_vertices[v[0]] || options.active_vertices[v[1]] || options.active_vertices[v[2]] ||
            options.active_vertices[v[3]]))
        continue;
    }
    heap.emplace_back(q, t);
  }
  summary.worst_before = worst;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue(std::greater<>{}, std::move(heap));
  const double limit = options.max_operations_per_tet * static_cast<double>(mesh.NumTets());
  const double volume_start = context.volume_change();

  Reconnection plan, best;
  std::array<Index, kMaxNewTets> new_ids;
  while (!queue.empty()) {
    if (options.stop != nullptr && options.stop->ShouldStop()) {
      summary.termination = ReconnectTermination::kStopped;
      break;
    }
    if (static_cast<double>(summary.Applied()) >= limit) {
      summary.termination = ReconnectTermination::kOperationLimit;
      break;
    }
    const auto [key, t] = queue.top();
    queue.pop();
    if (!mesh.IsLive(t)) continue;
    const double q = cache[t];
    if (q != key) continue;  // the slot now holds another tet, queued on its own
    ++summary.tets_tried;
    bool found = false;
    const auto consider = [&](ReconnectResult r) {
      ++summary.plans[static_cast<int>(r)];
      if (r == ReconnectResult::kApplied && (!found || plan.new_min > best.new_min)) {
        best = plan;
        found = true;
      }
    };
    const Tet v = mesh.TetVertices(t);
    // The next tet's own entries first; by the time the edge removals are
    // planned they are loaded, and its neighbourhood can follow.
    if (!queue.empty()) mesh.PrefetchTet(queue.top().second);
    if (options.edge_removal) {
      for (const auto& e : kEdgeCorners)
        consider(PlanEdgeRemoval(mesh, context, options.rules, t, v[e[0]], v[e[1]], &plan));
    }
    if (!queue.empty()) PrefetchNeighbourhood(mesh, queue.top().second);
    if (options.multi_face_removal) {
      for (int f = 0; f < 4; ++f) {
        if (!mesh.IsBoundaryFace(t, f)) consider(PlanMultiFaceRemoval(mesh, context, options.rules, t, f, &plan));
      }
    }
    if (!found || ApplyReconnection(mesh, context, best, new_ids.data()) != ReconnectResult::kApplied) continue;
    if (best.kind == ReconnectKind::kMultiFaceRemoval) {
      ++summary.multi_face_removals;
      ++summary.multi_face_by_size[best.size];
    } else if (best.boundary) {
      ++summary.boundary_edge_removals;
    } else {
      ++summary.edge_removals;
      ++summary.edge_removals_by_size[best.size];
    }
    cache.Refresh(std::span<const Index>(best.old_tets.data(), best.num_old));
    cache.Refresh(std::span<const Index>(new_ids.data(), best.num_new));
    for (int i = 0; i < best.num_new; ++i) {
      if (options.touched_vertices != nullptr)
        for (const Index v : best.new_tets[i]) (*options.touched_vertices)[v] = 1;
      const double qn = cache[new_ids[i]];
      if (qn < options.threshold) queue.emplace(qn, new_ids[i]);
    }
  }
  summary.worst_after = cache.Min();
  summary.volume_change = context.volume_change() - volume_start;
  return summary;
}

}  // namespace tetopt
