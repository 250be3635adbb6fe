// One face swap: classify the face, check the constraints, ask the
// criterion, check every new tet exactly, and reconnect through ReplaceTets.
#pragma once

#include <array>
#include <span>

#include "mesh/constrained_faces.h"
#include "mesh/face_config.h"
#include "mesh/swap_criterion.h"
#include "mesh/tet_mesh.h"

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
  kWouldInvert,    ///< a new tet would have Orient3d <= 0
  kConstrained,    ///< a region boundary, interface triangle or frozen/mixed-tag boundary is in the way
  kNotSwappable,   ///< boundary face, or the five points have no second configuration
};

inline constexpr int kNumFlipResults = 5;

const char* ToString(FlipResult result);

struct FlipOptions {
  /// Which configuration is better.
  SwapCriterion criterion = SwapCriterion::kInSphere;
  /// If true, no 2-2 swaps of boundary faces: the boundary triangulation stays as it is.
  bool freeze_boundary = false;
  /// Relative improvement of the largest dihedral angle that minmax requires (unitless).
  double minmax_relative_margin = 1e-12;
};

struct FlipOutcome {
  FlipResult result = FlipResult::kNotSwappable;
  FlipKind kind = FlipKind::k23;  ///< meaningful when the face was reconfigurable
  int num_new = 0;                ///< tets created, when applied
  std::array<Index, 4> new_tets{};  ///< their slots, when applied
};

/// The reconnection a reconfigurable kind leads to.
FlipKind FlipKindOf(FaceConfigKind kind);

/// Replaces the old tets of a reconfigurable, already checked FaceConfig by
/// its new tets (all of region `region`) and links them, knowing from the
/// kind which face goes where (no face matching). Makes the same slot
/// choices as ReplaceTets (mesh/cavity.h) would for the same tets. A 2-2
/// swap keeps the two boundary face numbers and their tag. Writes the new
/// slots to new_ids (if not null). Allocates nothing.
void ApplyFlip(TetMesh& mesh, const FaceConfig& c, int region, Index* new_ids = nullptr);

/// Tries to swap the face (t, f). Changes the mesh only when the result is
/// kApplied. Boundary geometry never changes: a 2-2 swap on the boundary
/// keeps the plane and the tag, only the triangulation changes.
/// max_dihedral_keys, if not empty, holds MaxDihedralKey of every live tet
/// slot (see PrefersNewConfiguration); the caller updates it for the new
/// tets. Allocates nothing.
FlipOutcome TryFlip(TetMesh& mesh, const ConstrainedFaces& constraints, Index t, int f,
                    const FlipOptions& options, std::span<const double> max_dihedral_keys = {});

}  // namespace tetopt
