// One face swap: classify the face, check the constraints, ask the
// criterion, check every new tet exactly, and reconnect through ReplaceTets.
#pragma once

#include <array>
#include <span>

#include "mesh/swap/face_config.h"
#include "mesh/swap/swap_context.h"
#include "mesh/swap/swap_criterion.h"
#include "mesh/core/tet_mesh.h"

namespace tetopt {

/// The four reconnections, named by old and new tet counts.
enum class FlipKind {
  k23,  ///< 2 tets -> 3 tets around a new edge
  k32,  ///< 3 tets around an edge -> 2 tets
  k22,  ///< 2 tets -> 2 on a boundary quadrilateral (its diagonal is exchanged)
  k44,  ///< 4 tets around an edge of a planar quadrilateral -> 4 around the other diagonal
};

inline constexpr int kNumFlipKinds = 4;

/// "2-3", "3-2", "2-2", "4-4".
const char* ToString(FlipKind kind);

enum class FlipResult {
  kApplied,        ///< the mesh holds the new configuration
  kNoImprovement,  ///< the criterion keeps the current configuration
  kWouldInvert,    ///< a new tet would have Orient3d <= 0, or a volume whose sign doubles cannot certify
  kConstrained,    ///< a region boundary, interface triangle, frozen/mixed-tag boundary or non-planar facet is in the way
  kNotSwappable,   ///< boundary face, or the five points have no second configuration
  kLockedSliver,   ///< a new tet with four fixed vertices would be worse than the worst tet removed
  kVolumeBudget,   ///< a near-coplanar boundary 2-2 would change the domain's volume past the budget
};

inline constexpr int kNumFlipResults = 7;

const char* ToString(FlipResult result);

struct FlipOptions {
  /// Which configuration is better.
  SwapCriterion criterion = SwapCriterion::kInSphere;
  /// If true, no 2-2 swaps of boundary faces: the boundary triangulation stays as it is.
  bool freeze_boundary = false;
  /// Relative improvement of the largest dihedral angle that minmax requires (unitless).
  double minmax_relative_margin = 1e-12;
};

/// The checks of a flip after the criterion: everything but the criterion
/// that decides whether the reconfigurable c may be applied in context.
/// Returns kApplied when it may. Does not change the mesh or the context.
/// These are the rules that make a face "reconfigurable" in the end-state
/// sense (docs/SWAPPING.md):
///  - a boundary 2-2 keeps to one boundary tag and is not frozen; a
///    near-coplanar one also keeps to one planar facet, its new diagonal
///    folds by at most the tolerance, and its volume change fits the budget;
///  - 3-2 and 4-4 remove no constrained face;
///  - every new tet is exactly positive, with a double-precision volume
///    (corner 0 as base) that is certainly positive;
///  - no new tet with four fixed vertices has a smaller minimum dihedral
///    sine than the worst tet removed.
FlipResult CheckFlip(const TetMesh& mesh, const SwapContext& context, const FaceConfig& c, bool freeze_boundary);

/// The domain volume change of applying the near-coplanar boundary 2-2 c
/// (absolute units); 0 for every other configuration.
double FlipVolumeChange(const FaceConfig& c);

struct FlipOutcome {
  FlipResult result = FlipResult::kNotSwappable;
  FlipKind kind = FlipKind::k23;  ///< meaningful when the face was reconfigurable
  int num_new = 0;                ///< tets created, when applied
  std::array<Index, 4> new_tets{};  ///< their slots, when applied
  bool near_coplanar = false;     ///< the configuration needed the coplanar tolerance
};

/// The reconnection a reconfigurable kind leads to.
FlipKind FlipKindOf(FaceConfigKind kind);

/// Replaces the old tets of a reconfigurable, already checked FaceConfig by
/// its new tets (all of region `region`) and links them, knowing from the
/// kind which face goes where (no face matching). Makes the same slot
/// choices as ReplaceTets (mesh/core/cavity.h) would for the same tets. A 2-2
/// swap keeps the two boundary face numbers and their tag. Writes the new
/// slots to new_ids (if not null). Allocates nothing.
void ApplyFlip(TetMesh& mesh, const FaceConfig& c, int region, Index* new_ids = nullptr);

/// Tries to swap the face (t, f), classified with the context's coplanar
/// tolerance. Changes the mesh (and spends the context's volume budget)
/// only when the result is kApplied. A 2-2 swap on the boundary keeps the
/// plane (exactly, or within a planar facet up to the tolerance) and the
/// tag; only the triangulation changes. max_dihedral_keys, if not empty,
/// holds MaxDihedralKey of every live tet slot (see
/// PrefersNewConfiguration); the caller updates it for the new tets.
/// Allocates nothing.
FlipOutcome TryFlip(TetMesh& mesh, SwapContext& context, Index t, int f, const FlipOptions& options,
                    std::span<const double> max_dihedral_keys = {});

}  // namespace tetopt
