// A planned local reconnection: the tets it removes, the tets it creates and
// their quality, checked but not yet applied. Edge removal and multi-face
// removal both plan one; the pass compares plans and applies the best.
#pragma once

#include <array>
#include <limits>
#include <string_view>

#include "mesh/core/tet_mesh.h"
#include "mesh/swap/swap_context.h"
#include "quality/tet_quality.h"

namespace tetopt {

/// The outcome of planning or applying one reconnection.
enum class ReconnectResult {
  kApplied,        ///< the plan is valid and raises the local minimum (or was applied)
  kNoImprovement,  ///< every valid choice leaves the local minimum where it is or lower
  kWouldInvert,    ///< no choice has only exactly positive tets with certainly positive volumes
  kConstrained,    ///< a region boundary, interface triangle, frozen or non-planar boundary is in the way
  kNotApplicable,  ///< the edge or face has no such reconnection (ring too large, no sandwich)
  kLockedSliver,   ///< the best choice creates a tet of four fixed vertices below the locked floor
  kVolumeBudget,   ///< a near-coplanar boundary edge removal would change the volume past the budget
};
inline constexpr int kNumReconnectResults = 7;

/// Stable name, e.g. "no_improvement".
const char* ToString(ReconnectResult result);
/// Parses a name written by ToString; false (and *result unchanged) otherwise.
bool FromString(std::string_view name, ReconnectResult* result);

/// The two operations.
enum class ReconnectKind {
  kEdgeRemoval,       ///< n tets around an edge -> 2n - 4 (boundary edge: m tets -> 2m - 2)
  kMultiFaceRemoval,  ///< 2k tets on k faces sandwiched between two vertices -> k + 2 around a new edge
};
/// "edge_removal" or "multi_face_removal".
const char* ToString(ReconnectKind kind);
bool FromString(std::string_view name, ReconnectKind* kind);

/// Limits of the fixed-size plans (no allocation).
inline constexpr int kMaxRing = 10;      ///< most ring vertices of an edge removal
inline constexpr int kMaxSandwich = 12;  ///< most sandwiched faces of a multi-face removal
inline constexpr int kMaxOldTets = 2 * kMaxSandwich;
inline constexpr int kMaxNewTets = 2 * kMaxRing - 4;

/// Settings every reconnection decision shares.
struct ReconnectRules {
  /// Quality of one tet (larger is better); min dihedral sine by default.
  quality::TetQuality quality;
  /// A choice must raise the minimum quality of the tets it touches by more
  /// than this fraction of its absolute value (unitless; the swaps' tie rule).
  double relative_margin = 1e-12;
  /// A new tet whose four vertices are fixed (SwapContext::IsFixed) must
  /// reach this quality, or the worst fixed tet removed, whichever is lower
  /// (quality units): smoothing can never repair it. -infinity: no floor.
  double locked_floor = -std::numeric_limits<double>::infinity();
  /// No boundary edge removal: the boundary triangulation stays as it is.
  bool freeze_boundary = false;
  /// False: a plan is the best valid choice even if it lowers the minimum
  /// (the lookahead of mesh/improve/lookahead.h smooths before it decides).
  bool require_improvement = true;
};

struct Reconnection {
  ReconnectKind kind = ReconnectKind::kEdgeRemoval;
  int num_old = 0;
  int num_new = 0;
  std::array<Index, kMaxOldTets> old_tets{};
  std::array<Tet, kMaxNewTets> new_tets{};
  int region = 0;
  double old_min = 0.0;  ///< minimum quality of the removed tets
  double new_min = 0.0;  ///< minimum quality of the new tets
  /// Domain volume change (absolute, new - old); nonzero only for a
  /// near-coplanar boundary edge removal.
  double volume_change = 0.0;
  bool boundary = false;  ///< changes the boundary triangulation
  int boundary_tag = 0;   ///< tag of the new boundary faces
  /// The ring size (edge removal) or number of sandwiched faces.
  int size = 0;
};

/// Applies a plan that PlanEdgeRemoval or PlanMultiFaceRemoval accepted on
/// the mesh as it is now, and spends its volume change from the context.
/// Writes the new tets' slots to new_ids (if not null, num_new entries).
/// Returns kApplied, or kNotApplicable if the cavity no longer matches
/// (nothing changed then). Allocates nothing.
ReconnectResult ApplyReconnection(TetMesh& mesh, SwapContext& context, const Reconnection& plan,
                                  Index* new_ids = nullptr);

/// The quality of tet t of mesh by rules.quality.
double TetQualityOf(const TetMesh& mesh, const quality::TetQuality& quality, Index t);

/// The corner of tet v that holds vertex x, or -1.
inline int CornerOf(const Tet& v, Index x) {
  for (int i = 0; i < 4; ++i) {
    if (v[i] == x) return i;
  }
  return -1;
}

/// The score of a planned new tet v: its quality, or -infinity if it is
/// not positive beyond doubt (exactly, and in doubles), or if it is a tet
/// of four fixed vertices below `locked_limit` (then *locked_rejected is set).
double NewTetScore(const TetMesh& mesh, const SwapContext& context, const ReconnectRules& rules, const Tet& v,
                   double locked_limit, bool* locked_rejected);

}  // namespace tetopt
