#include "mesh/swap/swap.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "mesh/swap/constrained_faces.h"
#include "mesh/core/enum_names.h"

namespace tetopt {
namespace {

// A queued face. The tet slot's generation at queue time tells whether the
// tet has since been replaced (its slot freed, possibly reused).
struct QueuedFace {
  FaceRef face;
  std::uint32_t generation;
};

// The buffers of the swap loop, sized once and reused across rounds and stages.
struct SwapWorkspace {
  std::vector<QueuedFace> current, next;
  std::vector<std::uint32_t> generation;  // per tet slot
  std::vector<double> max_dihedral_key;   // per tet slot, minmax stages only

  void Reset(const TetMesh& mesh) {
    const std::size_t capacity = 2 * static_cast<std::size_t>(mesh.NumTetSlots()) + 64;
    generation.assign(mesh.NumTetSlots(), 0);
    generation.reserve(capacity);
    max_dihedral_key.clear();
    current.clear();
    next.clear();
    current.reserve(2 * capacity);
    next.reserve(2 * capacity);
  }
};

// Every interior face once, from the side of the lower tet slot.
void QueueAllFaces(const TetMesh& mesh, SwapWorkspace& w) {
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
    if (!mesh.IsLive(t)) continue;
    for (int f = 0; f < 4; ++f)
      if (!mesh.IsBoundaryFace(t, f) && FaceTet(mesh.Neighbor(t, f)) > t)
        w.current.push_back({MakeFaceRef(t, f), w.generation[t]});
  }
}

// Marks the new tets as new and queues the faces they share with old tets.
// A face between two new tets of a 2-3, 3-2 or 2-2 swap has the same five
// points as the swap itself, so only the reverse swap, which the criterion
// has just rejected, could apply there. The four tets of a 4-4 swap also
// pair up across faces with other five points; those are queued once.
// ApplyFlip makes every new tet (a, x, y, b) with corners 0 and 3 on the
// cavity's surface and corners 1 and 2 around the edge ab; only the 3-2
// takes two of those (tet 0's corner 2, tet 1's corner 1) from the cavity's
// surface, so no search for the new tets is needed.
void QueueNewTets(const TetMesh& mesh, const FlipOutcome& flip, SwapWorkspace& w) {
  const int n = flip.num_new;
  for (int i = 0; i < n; ++i) {
    const Index t = flip.new_tets[i];
    if (static_cast<std::size_t>(t) >= w.generation.size()) w.generation.resize(t + 1, 0);
    ++w.generation[t];
  }
  for (int i = 0; i < n; ++i) {
    const Index t = flip.new_tets[i];
    const std::uint32_t generation = w.generation[t];
    for (int f = 0; f < 4; ++f) {
      if (mesh.IsBoundaryFace(t, f)) continue;
      bool outer = f == 0 || f == 3;
      if (!outer && flip.kind == FlipKind::k32) outer = (i == 0 && f == 2) || (i == 1 && f == 1);
      if (!outer && !(flip.kind == FlipKind::k44 && FaceTet(mesh.Neighbor(t, f)) > t)) continue;
      w.next.push_back({MakeFaceRef(t, f), generation});
    }
  }
}

// The queue visits tets in no useful memory order, and each try stalls on
// loading its two tets. Two steps ahead of use: entry i + 16's tet, then, once
// that has arrived, entry i + 8's neighbour across the queued face.
void Prefetch(const TetMesh& mesh, const SwapWorkspace& w, std::size_t i) {
  constexpr std::size_t kFar = 16, kNear = 8;
  if (i + kFar < w.current.size()) {
    const Index t = FaceTet(w.current[i + kFar].face);
    mesh.PrefetchTet(t);
    __builtin_prefetch(&w.generation[t]);
  }
  if (i + kNear < w.current.size()) {
    const FaceRef face = w.current[i + kNear].face;
    const Index t = FaceTet(face);
    if (!mesh.IsLive(t) || mesh.IsBoundaryFace(t, FaceCorner(face))) return;
    const Index u = FaceTet(mesh.Neighbor(t, FaceCorner(face)));
    if (u >= 0 && u < mesh.NumTetSlots()) mesh.PrefetchTet(u);
  }
}

SwapStageSummary RunStage(TetMesh& mesh, SwapContext& context, SwapCriterion criterion,
                          const SwapOptions& options, SwapWorkspace& w) {
  const auto start = std::chrono::steady_clock::now();
  SwapStageSummary s;
  s.criterion = criterion;
  const std::int64_t limit = options.max_swaps_per_stage > 0 ? options.max_swaps_per_stage
                                                             : 20 * static_cast<std::int64_t>(mesh.NumTets());
  FlipOptions flip_options;
  flip_options.criterion = criterion;
  flip_options.freeze_boundary = options.freeze_boundary;
  flip_options.minmax_relative_margin = options.minmax_relative_margin;

  w.Reset(mesh);
  const bool cache_keys = criterion == SwapCriterion::kMinMax;
  if (cache_keys) {
    w.max_dihedral_key.reserve(w.generation.capacity());
    w.max_dihedral_key.resize(mesh.NumTetSlots(), 0.0);
    for (Index t = 0; t < mesh.NumTetSlots(); ++t)
      if (mesh.IsLive(t)) w.max_dihedral_key[t] = TetMaxDihedralKey(mesh, t);
  }
  QueueAllFaces(mesh, w);
  std::int64_t total = 0;
  const double change_before = context.volume_change(), moved_before = context.volume_moved();
  while (!w.current.empty() && s.termination == SwapTermination::kConverged) {
    ++s.passes;
    const std::size_t count = w.current.size();
    for (std::size_t i = 0; i < count; ++i) {
      Prefetch(mesh, w, i);
      const QueuedFace& q = w.current[i];
      const Index t = FaceTet(q.face);
      if (!mesh.IsLive(t) || w.generation[t] != q.generation) {
        ++s.stale_entries;
        continue;
      }
      if (options.stop != nullptr && options.stop->ShouldStop()) {
        s.termination = SwapTermination::kStopped;
        break;
      }
      ++s.faces_tried;
      const FlipOutcome flip =
          TryFlip(mesh, context, t, FaceCorner(q.face), flip_options, w.max_dihedral_key);
      ++s.outcomes[static_cast<int>(flip.result)];
      if (flip.result != FlipResult::kApplied) continue;
      ++s.swaps[static_cast<int>(flip.kind)];
      s.near_coplanar_swaps += flip.near_coplanar;
      QueueNewTets(mesh, flip, w);
      if (cache_keys) {
        w.max_dihedral_key.resize(w.generation.size(), 0.0);
        for (int i = 0; i < flip.num_new; ++i)
          w.max_dihedral_key[flip.new_tets[i]] = TetMaxDihedralKey(mesh, flip.new_tets[i]);
      }
      if (++total >= limit) {
        s.termination = SwapTermination::kSwapLimit;
        break;
      }
    }
    std::swap(w.current, w.next);
    w.next.clear();
  }
  mesh.Compact();
  s.volume_change = context.volume_change() - change_before;
  s.volume_moved = context.volume_moved() - moved_before;
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace

const char* ToString(SwapTermination termination) {
  switch (termination) {
    case SwapTermination::kConverged: return "converged";
    case SwapTermination::kSwapLimit: return "swap-limit";
    case SwapTermination::kStopped: return "stopped";
  }
  return "unknown";
}

bool FromString(std::string_view name, SwapTermination* termination) {
  return FromStringAmong(
      name, {SwapTermination::kConverged, SwapTermination::kSwapLimit, SwapTermination::kStopped},
      termination);
}

std::int64_t SwapStageSummary::TotalSwaps() const {
  std::int64_t n = 0;
  for (std::int64_t k : swaps) n += k;
  return n;
}

SwapSummary SwapFaces(TetMesh& mesh, const SwapOptions& options) {
  SwapSummary summary;
  SwapContext context(mesh, options.coplanar, options.volume_reference, options.volume_change_so_far);
  context.set_locked_floor(options.locked_floor);
  summary.facets = context.facets().NumFacets();
  summary.planar_facets = context.facets().NumPlanar();
  summary.volume_reference = context.reference_volume();
  summary.volume_budget = context.volume_budget();
  SwapWorkspace workspace;
  for (const SwapCriterion criterion : options.criteria) {
    summary.stages.push_back(RunStage(mesh, context, criterion, options, workspace));
    summary.volume_change += summary.stages.back().volume_change;
    summary.seconds += summary.stages.back().seconds;
    const SwapTermination t = summary.stages.back().termination;
    if (t == SwapTermination::kStopped) {
      summary.termination = t;
      break;
    }
    if (t == SwapTermination::kSwapLimit) summary.termination = t;
  }
  return summary;
}

}  // namespace tetopt
