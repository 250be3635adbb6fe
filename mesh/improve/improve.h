// The whole improvement pipeline of `tetopt improve` in one call: face
// swapping by the given criteria, then smoothing, repeated for a number of
// cycles. One cycle is the paper's pipeline (section 4.3: in-sphere, then
// minmax, then six passes of opt:maxmin-sine). A later cycle swaps the
// smoothed mesh again, whose moved vertices often allow swaps the first
// did not, and smooths again. With more than one cycle the best mesh of
// all cycles is the one returned, so extra cycles never make it worse than
// the first (docs/SWAPPING.md has the measurements).
//
// Never worse: the mesh returned never has a smaller minimum or a larger
// maximum dihedral angle than the input. When the pipeline's result would
// (a Laplacian pass, an in-sphere stage stopped by a time limit), the best
// mesh of the run that is not worse is returned instead, the input at
// worst, and the summary says which stage's mesh that is and why. Every
// stage that makes the worst angles worse is listed with its figures.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/measure/quality_report.h"
#include "mesh/core/run_limits.h"
#include "mesh/improve/quality_schedule.h"
#include "mesh/smooth/smooth.h"
#include "mesh/swap/swap.h"
#include "mesh/core/tet_mesh.h"

namespace tetopt {

struct ImproveOptions {
  /// The swap criteria of each cycle, in order; empty: no swapping.
  std::vector<SwapCriterion> swap = {SwapCriterion::kInSphere, SwapCriterion::kMinMax};
  /// The other swap options (their `criteria` and `stop` are ignored: `swap` and `stop` below decide).
  SwapOptions swap_options;
  /// Smooth after the swaps of each cycle.
  bool smooth = true;
  /// The smoothing options (their `stop` is ignored).
  SmoothOptions smooth_options;
  /// Further whole-mesh smoothing stages, run in order after smooth_options
  /// in each cycle (`--smooth lap,opt:maxmin-sine`); empty: one stage. The
  /// schedule's focused smoothing uses smooth_options.
  std::vector<SmoothOptions> more_smooth_stages;
  /// After the swaps and the smoothing of each cycle, run the quality-driven
  /// schedule (edge removal, multi-face removal, focused smoothing; the
  /// aggressive preset).
  bool schedule = false;
  /// Its options (their `stop` is ignored; the smoother and the boundary
  /// rule are taken from smooth_options and swap_options).
  ScheduleOptions schedule_options;
  /// Swap-then-smooth cycles, at least 1 (1: the paper's pipeline).
  int cycles = 1;
  /// Threads of the quality report after each stage (the result does not depend on it).
  int threads = 1;
  /// Return a mesh no worse than the input (see the file comment). false
  /// returns the pipeline's own result even when it is worse, for studies
  /// of the stages themselves.
  bool never_worse = true;
  /// If set (not owned), polled by every stage; once it says stop, the
  /// current cycle's stages end at their first safe point and no further
  /// cycle starts.
  StopCheck* stop = nullptr;
};

/// The aggressive preset (`tetopt improve --preset aggressive`): in-sphere
/// then minmax swaps, no whole-mesh smoothing, then the quality-driven
/// schedule with min sine decisions. Tets of four fixed vertices, which no
/// smoothing can repair, are held to the schedule's threshold by the swaps
/// and by the reconnections alike.
ImproveOptions AggressiveOptions();

/// Why ImproveMesh returned.
enum class ImproveTermination {
  kCyclesDone,  ///< ImproveOptions::cycles cycles ran
  kConverged,   ///< a cycle made no swap and moved no vertex, so the next would repeat it
  kStopped,     ///< ImproveOptions::stop said stop (its reason() says why)
};

/// Stable name: "cycles_done", "converged" or "stopped".
const char* ToString(ImproveTermination termination);
/// Parses a name written by ToString; false (and *termination unchanged) otherwise.
bool FromString(std::string_view name, ImproveTermination* termination);

/// One swap stage and the mesh's quality after it.
struct ImproveSwapStage {
  SwapStageSummary summary;
  QualityReport quality;
};

/// What one cycle did.
struct ImproveCycle {
  int cycle = 1;                            ///< 1 for the first
  std::vector<ImproveSwapStage> swap_stages;  ///< one per criterion, in order
  bool smoothed = false;                    ///< whether `smooth` holds a run
  SmoothSummary smooth;                     ///< every smoothing stage together (CombineStages)
  std::vector<SmoothSummary> smooth_stages;  ///< each stage's own run, when there are several
  bool scheduled = false;                   ///< whether `schedule` holds a run
  ScheduleSummary schedule;
  QualityReport schedule_quality;           ///< the mesh after the schedule
  QualityReport after;                      ///< the mesh after the cycle
};

/// A stage of the run: the input (cycle 0), or a swap criterion or the
/// smoothing of a cycle.
struct ImproveStageRef {
  int cycle = 0;                 ///< 1 for the first cycle, 0 for the input
  std::string stage = "input";   ///< "input", "swap insphere", "swap minmax", "smooth" or "schedule"
};

/// A stage whose mesh has a smaller minimum or a larger maximum dihedral
/// angle than the mesh it started from (degrees).
struct ImproveRegression {
  ImproveStageRef stage;
  double min_before = 0.0, max_before = 0.0;
  double min_after = 0.0, max_after = 0.0;
};

struct ImproveSummary {
  ImproveTermination termination = ImproveTermination::kCyclesDone;
  std::vector<ImproveCycle> cycles;
  /// The cycle whose mesh was returned (1-based). With one cycle it is 1;
  /// with more, the best by ImproveRankBetter, which may be an earlier one.
  int kept_cycle = 1;
  QualityReport before;
  QualityReport after;  ///< the returned mesh
  double seconds = 0.0;  ///< wall time, quality reports included
  /// The stage whose mesh was returned.
  ImproveStageRef written;
  /// True if the pipeline's own result was worse than the input, so that
  /// `written` names an earlier mesh (ImproveOptions::never_worse).
  bool fell_back = false;
  /// The pipeline's own result, when fell_back: what it would have returned.
  QualityReport result;
  /// Every stage that made the worst angles worse, in order.
  std::vector<ImproveRegression> regressions;
  /// Net change of the domain's volume made by near-coplanar boundary 2-2
  /// swaps over the whole run (absolute units), and the budget they had.
  double volume_change = 0.0;
  double volume_budget = 0.0;
  /// The input's boundary as facets, and how many are planar (mesh/core/boundary_facets.h).
  int facets = 0;
  int planar_facets = 0;
};

/// True if `after` is no worse than `before`: its minimum dihedral angle is
/// at least before's and its maximum at most before's.
bool NoWorseThan(const QualityReport& after, const QualityReport& before);

/// The worst dihedral angle counted from either end, in degrees:
/// min(min dihedral, 180 - max dihedral). The sine criterion maximizes it.
double WorstEndAngle(const QualityReport& report);

/// True when a is a better mesh than b: a larger WorstEndAngle, or the same
/// one and a smaller share of angles below 12 or above 168 degrees.
bool ImproveRankBetter(const QualityReport& a, const QualityReport& b);

/// Progress hooks; ImproveMesh never prints.
struct ImproveCallbacks {
  /// After each swap stage.
  std::function<void(int cycle, const ImproveSwapStage&)> on_swap_stage;
  /// After each smoothing pass.
  std::function<void(int cycle, const SmoothPassStats&)> on_smooth_pass;
  /// After each cycle's smoothing.
  std::function<void(int cycle, const SmoothSummary&)> on_smooth;
  /// After each cycle's schedule, with the mesh's quality after it.
  std::function<void(int cycle, const ScheduleSummary&, const QualityReport&)> on_schedule;
};

/// Runs the cycles on mesh in place. Every stage keeps the guarantees of
/// SwapFaces and SmoothMesh. Throws tetopt::Error if options.cycles < 1,
/// or the smoothing or (with `schedule`) the schedule options are invalid.
ImproveSummary ImproveMesh(TetMesh& mesh, const ImproveOptions& options,
                           const ImproveCallbacks& callbacks = {});

}  // namespace tetopt
