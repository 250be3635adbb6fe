// Global smoothing (global:<criterion>): every free vertex moves at once to
// minimize a smooth barrier, the sum over element corners of the inverse mean
// ratio to a power (quality/mean_ratio.h), by Ceres' L-BFGS. The barrier is
// infinite on a flat or inverted corner, so no accepted iterate inverts an
// element; the result is then held to the never-worse rule of the local
// smoothers: the step from the start is halved until the criterion's minimum
// over the movable cells is no lower than before, or dropped.
//
// Local minimax smoothing (opt:) raises the worst element of each patch;
// the global barrier improves the whole distribution, with the worst
// elements weighted most as the power grows. docs/SMOOTHING.md compares them.
#pragma once

#include <cstdint>
#include <string_view>

#include "mesh/core/hex_mesh.h"
#include "mesh/core/tet_mesh.h"
#include "mesh/smooth/smooth_options.h"
#include "mesh/smooth/vertex_smoother.h"

namespace tetopt {

/// Why a global pass ended.
enum class GlobalTermination {
  kConverged,        ///< Ceres met a tolerance, and the step was kept (perhaps shortened)
  kIterationLimit,   ///< Ceres ran GlobalSmoothOptions::max_iterations, and the step was kept
  kNoImprovement,    ///< no fraction of the step kept the criterion's minimum: nothing moved
  kInfeasibleStart,  ///< a corner was flat or inverted at the start (the barrier is infinite)
  kNothingToMove,    ///< no free vertex
  kStopped,          ///< options.stop said stop during the solve; the step so far was kept (perhaps shortened)
};

/// Stable name: "converged", "iteration_limit", "no_improvement",
/// "infeasible_start", "nothing_to_move", "stopped".
const char* ToString(GlobalTermination termination);
bool FromString(std::string_view name, GlobalTermination* termination);

/// What one global pass did.
struct GlobalPassResult {
  GlobalTermination termination = GlobalTermination::kNothingToMove;
  int iterations = 0;                 ///< L-BFGS iterations
  std::int64_t evaluations = 0;       ///< objective evaluations (each with its gradient)
  double objective_before = 0.0;      ///< the barrier at the start (>= number of corners)
  double objective_after = 0.0;       ///< the barrier at the kept positions
  double step_kept = 0.0;             ///< fraction of Ceres' step that was kept: 1, 1/2, ... or 0
  Index moved = 0;                    ///< free vertices whose position changed
  Index invalid_iterates = 0;         ///< accepted iterates with a non-positive corner (exact test): always 0
};

/// One global pass over the movable vertices of `topology` (interior
/// vertices; boundary vertices never move). Every corner whose tet is
/// within the flatness margin of `options.flat_tolerance` at the start stays
/// within it; the others stay exactly positive.
GlobalPassResult GlobalSmoothPass(TetMesh& mesh, const SmoothTopology& topology, const SmoothOptions& options);
GlobalPassResult GlobalSmoothPass(HexMesh& mesh, const SmoothTopology& topology, const HexSmoothOptions& options);

}  // namespace tetopt
