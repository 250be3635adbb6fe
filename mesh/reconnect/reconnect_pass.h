// The worst-first reconnection pass: every tet below a quality threshold
// goes into a priority queue; the worst is taken first, every edge removal
// and multi-face removal that would remove it is planned, and the plan with
// the best new minimum is applied. Its new tets below the threshold join
// the queue. Each applied operation raises the minimum quality of the tets
// it touches, so the mesh's worst quality never decreases.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "mesh/core/run_limits.h"
#include "mesh/reconnect/reconnection.h"
#include "mesh/reconnect/tet_quality_cache.h"

namespace tetopt {

struct ReconnectOptions {
  /// Decision rules: quality measure, tie margin, locked floor, frozen boundary.
  ReconnectRules rules;
  /// Tets whose quality is below this join the queue (quality units; for
  /// min sine, sin 40 degrees). +infinity queues every tet.
  double threshold = 0.6427876096865393;
  /// Try edge removal (interior and, unless frozen, boundary edges).
  bool edge_removal = true;
  /// Try multi-face removal.
  bool multi_face_removal = true;
  /// Most operations applied, as a multiple of the tet count (a safety
  /// bound: each operation raises a local minimum, so the pass ends anyway).
  double max_operations_per_tet = 4.0;
  /// If not empty (one flag per vertex), only tets with an active vertex
  /// are queued at the start; new tets always are. A schedule passes the
  /// vertices near what changed since its last pass: elsewhere every plan
  /// would fail again.
  std::span<const char> active_vertices;
  /// If set (not owned, one flag per vertex), the vertices of every new tet
  /// are flagged.
  std::vector<char>* touched_vertices = nullptr;
  /// If set (not owned; built for this mesh with rules.quality), the pass
  /// reads the tets' qualities from it and refreshes the slots it changes,
  /// so a caller that runs many passes scans no tet twice. If not set, the
  /// pass evaluates every tet once into a cache of its own.
  TetQualityCache* cache = nullptr;
  /// If set (not owned), polled before each queued tet.
  StopCheck* stop = nullptr;
};

/// Why ReconnectPass returned.
enum class ReconnectTermination {
  kQueueEmpty,      ///< no queued tet is left: each was improved or could not be
  kOperationLimit,  ///< max_operations_per_tet x tets operations were applied
  kStopped,         ///< options.stop said stop
};
const char* ToString(ReconnectTermination termination);
bool FromString(std::string_view name, ReconnectTermination* termination);

struct ReconnectSummary {
  ReconnectTermination termination = ReconnectTermination::kQueueEmpty;
  std::int64_t tets_tried = 0;           ///< queued tets taken from the queue while live
  std::int64_t edge_removals = 0;        ///< applied, interior edges
  std::int64_t boundary_edge_removals = 0;  ///< applied, boundary edges
  std::int64_t multi_face_removals = 0;  ///< applied
  /// Applied edge removals by ring size n (index n, 3 .. kMaxRing).
  std::array<std::int64_t, kMaxRing + 1> edge_removals_by_size{};
  /// Applied multi-face removals by number of faces (index k, 1 .. kMaxSandwich).
  std::array<std::int64_t, kMaxSandwich + 1> multi_face_by_size{};
  /// Plans by outcome, indexed by ReconnectResult.
  std::array<std::int64_t, kNumReconnectResults> plans{};
  double worst_before = 0.0;  ///< minimum quality over the mesh, before (quality units)
  double worst_after = 0.0;   ///< and after
  double volume_change = 0.0; ///< net domain volume change of boundary edge removals (absolute)
  std::int64_t Applied() const { return edge_removals + boundary_edge_removals + multi_face_removals; }
};

/// Runs one pass on mesh in place. context must have been built for this
/// mesh (its facets and fixed vertices); its volume budget is spent by
/// near-coplanar boundary edge removals. Never inverts a tet, never moves
/// a vertex and never lowers the minimum quality over the mesh.
ReconnectSummary ReconnectPass(TetMesh& mesh, SwapContext& context, const ReconnectOptions& options);

}  // namespace tetopt
