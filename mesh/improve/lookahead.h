// Reconnection with lookahead: a topological change that lowers the worst
// quality at first, but lets smoothing then raise it above where it was.
// The greedy reconnection pass (mesh/reconnect/reconnect_pass.h) and the
// focused smoothing each accept only what raises the local minimum at
// once, so a vertex can sit at the best position its star allows while a
// different star would allow much better: a vertex that is the apex of
// three thin triangles of a fixed boundary facet, say, where no single
// apex serves all three. The lookahead plans every edge removal and
// multi-face removal of the worst tets without asking for an improvement,
// smooths the free vertices of each plan's new tets on a copy of their
// neighbourhood, and applies the plan (with the smoothed positions) that
// raises the neighbourhood's minimum the most. What it applies raises the
// minimum quality of every tet it touches, so the worst quality over the
// mesh never decreases.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/core/run_limits.h"
#include "mesh/core/tet_mesh.h"
#include "mesh/reconnect/reconnection.h"
#include "mesh/reconnect/tet_quality_cache.h"
#include "mesh/smooth/boundary_slide.h"
#include "mesh/smooth/smooth_options.h"
#include "mesh/swap/swap_context.h"

namespace tetopt {

struct LookaheadOptions {
  /// Decision rules (quality measure, tie margin, locked floor, frozen
  /// boundary); require_improvement is ignored: plans are scored after smoothing.
  ReconnectRules rules;
  /// The smoother of the free vertices (opt:<criterion>; its passes and order are unused).
  SmoothOptions smooth;
  /// The worst tets tried, at most (each tried tet plans up to 6 edge
  /// removals and 4 multi-face removals).
  int max_tets = 24;
  /// Only tets below the mesh's worst quality plus this are tried (quality units).
  double window = 0.05;
  /// Smoothing sweeps over a plan's free vertices. The schedule runs a pass
  /// after every round, so each pass is kept short: the focused smoothing
  /// of the next round refines what a plan starts.
  int sweeps = 2;
  /// Iteration limit of each solve on a copy (0: the smoother's own).
  int solver_max_iterations = 15;
  /// If set (not owned, for this mesh), the slidable boundary vertices of a
  /// plan (SlideConstraints::IsSlidable) are free too: they slide within
  /// their facet or segment on the copy, as the focused smoothing slides
  /// them (mesh/smooth/boundary_slide.h), within the context's volume budget.
  const SlideConstraints* slide = nullptr;
  /// If set (not owned, one flag per vertex), the vertices of every applied
  /// plan's tets are flagged.
  std::vector<char>* touched_vertices = nullptr;
  /// If set (not owned; built for this mesh with rules.quality), the pass
  /// finds the worst tets in it and refreshes what it changes; if not set,
  /// it evaluates every tet once into a cache of its own.
  TetQualityCache* cache = nullptr;
  /// If set (not owned), polled before each tried tet.
  StopCheck* stop = nullptr;
};

struct LookaheadSummary {
  std::int64_t tets_tried = 0;  ///< worst tets whose plans were scored
  std::int64_t plans_scored = 0;  ///< valid plans smoothed and scored
  std::int64_t smoothing_calls = 0;  ///< vertex moves tried on the copies
  std::int64_t applied = 0;     ///< plans applied
  std::int64_t moves = 0;       ///< vertex positions changed by the applied plans
  double worst_before = 0.0;    ///< minimum quality over the mesh (quality units)
  double worst_after = 0.0;
};

/// Runs one lookahead pass on mesh in place; context must have been built
/// for this mesh. Boundary and other fixed vertices (SwapContext::IsFixed)
/// never move, except the slidable ones with options.slide, which move
/// within their facet or segment. Never inverts a tet and never lowers the minimum quality
/// over the mesh.
LookaheadSummary LookaheadPass(TetMesh& mesh, SwapContext& context, const LookaheadOptions& options);

}  // namespace tetopt
