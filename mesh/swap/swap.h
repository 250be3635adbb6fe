// Face swapping over a whole mesh (Freitag & Ollivier-Gooch, section 2):
// every interior face is tried once, and each swap queues the faces of the
// tets it created, until no queued face can be swapped. Criteria run as
// stages in the given order, e.g. in-sphere then minmax.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "mesh/swap/flip.h"
#include "mesh/core/run_limits.h"
#include "mesh/swap/swap_context.h"
#include "mesh/swap/swap_criterion.h"
#include "mesh/core/tet_mesh.h"

namespace tetopt {

struct SwapOptions {
  /// The stages, run in this order, each until no face can be swapped.
  std::vector<SwapCriterion> criteria = {SwapCriterion::kInSphere, SwapCriterion::kMinMax};
  /// If true, no 2-2 swaps of boundary faces (the boundary triangulation is kept).
  bool freeze_boundary = false;
  /// Safety limit on swaps per stage; 0 means 20 times the tet count at the stage's start.
  std::int64_t max_swaps_per_stage = 0;
  /// Relative improvement of the largest dihedral angle that a minmax swap
  /// must reach (unitless); keeps rounding from undoing swaps.
  double minmax_relative_margin = 1e-12;
  /// Tolerances for points that are coplanar only up to rounding (fold
  /// tolerance, radians, and the domain volume budget of near-coplanar
  /// boundary 2-2 swaps); tolerance 0 gives the exact-only rules.
  CoplanarRules coplanar;
  /// Volume the budget is relative to; 0: the mesh's volume at the call.
  /// A pipeline that swaps several times passes the input's volume here...
  double volume_reference = 0.0;
  /// ...and here the net volume change of its earlier calls (absolute), so
  /// that the budget holds for the whole pipeline.
  double volume_change_so_far = 0.0;
  /// Dihedral sine that a new tet of four fixed vertices must reach unless a
  /// fixed tet it replaces was already below it (SwapContext::locked_floor;
  /// 0: only the worst tet replaced bounds it).
  double locked_floor = 0.0;
  /// If set (not owned), polled before each tried face; when it says stop,
  /// the stage ends as kStopped and later stages do not run. The mesh is
  /// valid there: every swap is atomic.
  StopCheck* stop = nullptr;
};

enum class SwapTermination {
  kConverged,  ///< the queue ran empty: no queued face could be swapped
  kSwapLimit,  ///< max_swaps_per_stage was reached
  kStopped,    ///< SwapOptions::stop said stop (its reason() says why)
};

/// "converged", "swap-limit" or "stopped".
const char* ToString(SwapTermination termination);
bool FromString(std::string_view name, SwapTermination* termination);

/// What one criterion's stage did.
struct SwapStageSummary {
  SwapCriterion criterion = SwapCriterion::kInSphere;
  /// Swaps made, indexed by FlipKind (2-3, 3-2, 2-2, 4-4).
  std::array<std::int64_t, kNumFlipKinds> swaps{};
  /// Rounds of the queue: round 1 holds every interior face, round k + 1
  /// the faces queued by the swaps of round k.
  std::int64_t passes = 0;
  /// Queue entries examined (live faces tried).
  std::int64_t faces_tried = 0;
  /// Queue entries skipped because their tet had been replaced.
  std::int64_t stale_entries = 0;
  /// Outcomes of the tried faces, indexed by FlipResult.
  std::array<std::int64_t, kNumFlipResults> outcomes{};
  double seconds = 0.0;  ///< wall-clock time of the stage
  SwapTermination termination = SwapTermination::kConverged;
  /// Net change of the domain's volume made by the stage's near-coplanar
  /// boundary 2-2 swaps (absolute units), and the sum of their absolute changes.
  double volume_change = 0.0;
  double volume_moved = 0.0;
  /// Near-coplanar swaps applied (their classification needed the tolerance).
  std::int64_t near_coplanar_swaps = 0;

  std::int64_t Swaps(FlipKind kind) const { return swaps[static_cast<int>(kind)]; }
  std::int64_t TotalSwaps() const;
};

struct SwapSummary {
  std::vector<SwapStageSummary> stages;  ///< one per criterion, in order
  double seconds = 0.0;                  ///< total swapping time
  /// kStopped if a stage was stopped, else kSwapLimit if any stage
  /// reached its limit, else kConverged.
  SwapTermination termination = SwapTermination::kConverged;
  /// The boundary as facets (mesh/core/boundary_facets.h), at the start.
  int facets = 0;
  int planar_facets = 0;
  /// Volume the budget was relative to, and the net change of all stages
  /// (absolute units; earlier calls' volume_change_so_far not included).
  double volume_reference = 0.0;
  double volume_change = 0.0;
  /// The largest |net volume change| the run allowed (absolute units).
  double volume_budget = 0.0;
};

/// Runs the stages on mesh. Never creates a tet with Orient3d <= 0 or with
/// a double-precision volume that is not certainly positive, never creates
/// a tet of four fixed vertices worse than the tets it replaces, never
/// removes a boundary face, a face between regions or an interface
/// triangle, and never moves a vertex. Compacts the mesh at the end.
SwapSummary SwapFaces(TetMesh& mesh, const SwapOptions& options = {});

}  // namespace tetopt
