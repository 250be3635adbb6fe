// Options of mesh smoothing (mesh/smooth/smooth.h) and of the per-vertex smoothers
// (mesh/smooth/vertex_smoother.h).
#pragma once

#include <limits>

#include "mesh/core/run_limits.h"
#include "mesh/smooth/smooth_spec.h"
#include "minimax/options.h"

namespace tetopt {

/// Options of the Ceres baseline (ceres:<criterion>): it maximizes the
/// soft minimum S_p = -(1/p) log sum_i exp(-p f_i) of the patch functions
/// with Ceres' L-BFGS (minimax/ceres_smooth.h), then the move goes through
/// the same exact validity and improvement checks as every other smoother.
/// Mirrors minimax::SmoothOptions so that this header needs no Ceres.
struct SmoothCeresOptions {
  /// Sharpness p of the soft minimum, in 1 / (criterion units): S_p lies
  /// within log(m) / p below the true minimum of the patch's m functions.
  double sharpness = 1000.0;
  /// Maximum L-BFGS iterations per vertex.
  int max_iterations = 100;
  /// Ceres function tolerance: stop when |delta S_p| / |S_p| falls below it.
  double function_tolerance = 1e-10;
  /// Ceres gradient tolerance on the max-norm of grad S_p (criterion units per unit length).
  double gradient_tolerance = 1e-10;
  /// Ceres parameter tolerance on the relative step length.
  double parameter_tolerance = 1e-12;
  /// Number of L-BFGS correction pairs kept.
  int lbfgs_rank = 20;
};

/// The minimax::Options that smoothing uses by default. A vertex patch has
/// about 6 x 20 functions, many of them nearly equal near the optimum:
///  - active_tolerance 1e-4 (criterion units) treats functions that close
///    to the minimum as active, so the solver does not take one tiny step
///    per nearby kink (about half the iterations of 1e-8, same quality);
///  - forward-difference slopes replace the m inactive gradients per
///    iteration by one extra Values call;
///  - max_iterations 100 cuts the long tail of slowly converging patches;
///    the next pass visits the vertex again anyway.
/// The parabolic step search with kkt_tolerance 3e-4 (--opt-step-search
/// parabolic --opt-kkt-tolerance 3e-4) cuts the mean time per call 2.3-fold
/// at the same quality (issue 18, docs/PERFORMANCE.md) but is not the
/// default: on one rotated 9-digit copy of rand1 (the placement test, clang
/// build, kkt 1e-4) it left a largest angle 3.8 degrees above the unmoved
/// mesh's. bench/bench_smooth, scripts/bench_patch_speed.py and
/// docs/PERFORMANCE.md give the measurements.
inline minimax::Options SmoothSolverDefaults() {
  minimax::Options o;
  o.active_tolerance = 1e-4;
  o.slopes = minimax::SlopeSource::kForwardDifference;
  o.max_iterations = 100;
  return o;
}

/// Options of global smoothing (global:<criterion>, mesh/smooth/global_smooth.h).
struct GlobalSmoothOptions {
  /// p in the barrier sum over corners of (1 / mean ratio)^p; larger
  /// weighs the worst corners more (1 is Mesquite's inverse mean ratio).
  /// 8 measured best on rand2 among 1, 2, 4, 8, 16, 32 (docs/SMOOTHING.md).
  double barrier_power = 8.0;
  /// L-BFGS iterations per pass.
  int max_iterations = 200;
  /// Ceres function tolerance: stop when |delta F| / F falls below it.
  double function_tolerance = 1e-10;
  /// Ceres gradient tolerance on the max-norm of grad F (1 / length).
  double gradient_tolerance = 1e-10;
  /// Ceres parameter tolerance on the relative step length.
  double parameter_tolerance = 1e-12;
  /// Number of L-BFGS correction pairs kept.
  int lbfgs_rank = 20;
  /// Halvings of the step tried by the never-worse test before it is dropped.
  int max_halvings = 12;
};

/// The dihedral angle band of a never-worse run (tets only), in degrees.
/// When enabled, a move whose patch has every dihedral angle within
/// [min_degrees, max_degrees] is refused (MoveResult::kOutsideBand) if it
/// takes any of them out. Every angle a move changes is in its patch, so
/// an angle inside the band stays inside: with the band set to the input's
/// extreme angles (ImproveMesh does this), smoothing cannot create an
/// angle worse than the input's, whatever the criterion or the method.
/// Patches already outside the band (slivers that swapping left) are left
/// to the criterion, which is what repairs them.
struct AngleBand {
  bool enabled = false;
  double min_degrees = 0.0;    ///< lower edge of the band
  double max_degrees = 180.0;  ///< upper edge of the band
};

/// Options of SmoothMesh, for the criterion type of the element (tets:
/// quality::Criterion, hexes: quality::HexCriterion). Every field has a
/// working default; the default smoother is opt:maxmin-sine for tets,
/// opt:maxmin-scaled-jacobian for hexes, six passes in mesh order.
template <typename C>
struct BasicSmoothOptions {
  /// Method and criterion.
  BasicSmoothSpec<C> spec;
  /// Number of passes; a pass visits every interior vertex once (the paper
  /// uses up to 6).
  int passes = 6;
  /// A pass that raises the global minimum of the criterion over the
  /// movable tets (tets with at least one interior vertex) by less than
  /// this, in criterion units (radians for the angle criteria), ends the
  /// run as converged. The default (-infinity) never stops early for that
  /// reason; a pass that accepts no move always ends the run.
  double min_pass_improvement = -std::numeric_limits<double>::infinity();
  /// Visiting order of the interior vertices within a pass.
  SmoothOrder order = SmoothOrder::kMeshOrder;
  /// A pass visits only the interior vertices whose local minimum (the
  /// smallest criterion value of their cells, taken before the pass) is
  /// below this, in criterion units (radians for the angle criteria, the
  /// scaled Jacobian for hexes). +infinity: every interior vertex. Lets an
  /// expensive smoother work on the bad cells only, after a cheap one.
  double focus_below = std::numeric_limits<double>::infinity();
  /// In (0, 1]: a pass also visits only the vertices of the worst fraction
  /// of the movable cells, ranked before the pass (0.01: the worst 1 %),
  /// whatever their quality. 0: off. With focus_below, the lower of the two
  /// thresholds applies.
  double focus_worst = 0.0;
  /// 0: serial schedule in `order`; N >= 1: coloured schedule on N threads, same result for every N (mesh/smooth/smooth_schedule.h).
  int threads = 0;
  /// Flatness margin of every move: a candidate must leave each incident
  /// tet with 6 x volume > flat_tolerance x L^3 (L: its longest edge); for
  /// hexes, each moving corner's tet (the corner and its three neighbours).
  /// Flatter tets have dihedral angles that doubles cannot evaluate
  /// reliably (see SmoothOrient in mesh/smooth/vertex_smoother.h). A vertex whose
  /// tets already break the margin is held to exact positivity only. 0
  /// accepts every exactly positive tet; otherwise use at least 1e-13.
  double flat_tolerance = 1e-8;
  /// Start of each opt:<criterion> solve.
  OptStart opt_start = OptStart::kCurrent;
  /// Dihedral angle band every move keeps to (tet meshes; ignored for hexes).
  AngleBand angle_band;
  /// Options of the active-set minimax solver (opt:<criterion>).
  minimax::Options solver = SmoothSolverDefaults();
  /// Options of the Ceres baseline (ceres:<criterion>).
  SmoothCeresOptions ceres;
  /// Options of global smoothing (global:<criterion>).
  GlobalSmoothOptions global;
  /// Hex meshes: after each pass, boundary vertices slide within their
  /// planar facets and along straight creases (mesh/smooth/hex_boundary_slide.h);
  /// corners never move. Tet meshes slide in the aggressive schedule
  /// (ImproveOptions) and ignore this.
  bool slide_boundary = false;
  /// Facet tolerance of sliding: radians between joined boundary faces, and
  /// the relative flatness of a planar facet (the --coplanar-tolerance default).
  double slide_tolerance = 1e-5;
  /// If set (not owned), polled before each vertex move; when it says
  /// stop, the run ends as SmoothTermination::kStopped after the moves
  /// made so far (each move is atomic, so the mesh is valid).
  StopCheck* stop = nullptr;
};
using SmoothOptions = BasicSmoothOptions<quality::Criterion>;
using HexSmoothOptions = BasicSmoothOptions<quality::HexCriterion>;

}  // namespace tetopt
