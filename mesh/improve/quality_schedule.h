// The quality-driven schedule of the aggressive preset: rounds of a
// worst-first reconnection pass (edge removal, multi-face removal) and
// focused smoothing of the vertices of the tets still below the threshold,
// worst first, until a round no longer pays. Every operation is accepted
// only if it raises the local minimum quality of what it touches, so the
// worst quality never decreases from round to round.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/core/run_limits.h"
#include "mesh/core/tet_mesh.h"
#include "mesh/reconnect/reconnect_pass.h"
#include "mesh/smooth/smooth_options.h"
#include "mesh/swap/swap_context.h"

namespace tetopt {

/// What the schedule may do with boundary vertices.
enum class BoundaryMode {
  kFixed,  ///< boundary vertices never move
  kSlide,  ///< they slide within their planar facets and along straight creases; corners stay
};
/// "fixed" or "slide".
const char* ToString(BoundaryMode mode);
bool FromString(std::string_view name, BoundaryMode* mode);

struct ScheduleOptions {
  /// The reconnection pass; its threshold is the schedule's (quality units).
  ReconnectOptions reconnect;
  /// The smoother of the focused smoothing (its passes and order are unused).
  SmoothOptions smooth;
  /// Boundary vertices fixed, or sliding (mesh/smooth/boundary_slide.h).
  BoundaryMode boundary = BoundaryMode::kFixed;
  /// Smoothing visits the vertices of tets below threshold + margin (quality units).
  double threshold_margin = 0.15;
  /// Focused smoothing visits only tets below worst + window, where worst
  /// is the mesh's minimum quality after the round's reconnection (quality
  /// units; +infinity: no window), so that the smoothing is spent where the
  /// minimum is. A round that does not raise the worst quality doubles the
  /// window: the worst tets are stuck, and their neighbours' turn has come.
  double focus_window = 0.1;
  /// After the first round, a reconnection pass queues only tets near what
  /// changed since the last pass (a vertex moved by smoothing or a
  /// lookahead, a lookahead's new tet, or a vertex sharing a tet with one);
  /// the end pass queues all again.
  bool incremental = true;
  /// First renumber the tets in Morton order of their centroids
  /// (mesh/core/spatial_order.h). The worst-first queue jumps across the
  /// mesh; with neighbours close in memory each jump costs fewer cache
  /// misses, which is what made a try dearer on bigger meshes. The vertices
  /// keep their numbers.
  bool spatial_order = true;
  /// Most rounds.
  int max_rounds = 40;
  /// Iteration limit of each opt:<criterion> solve of the focused smoothing
  /// (0: the smoother's own). Most of a bad vertex's gain comes early, and
  /// the next round visits it again.
  int solver_max_iterations = 30;
  /// Smoothing sweeps per round over the selected vertices.
  int smoothing_sweeps = 2;
  /// Total smoothing calls allowed, as a multiple of the vertex count.
  double smoothing_calls_per_vertex = 1.0;
  /// A round whose window covers threshold + margin converges when it
  /// raises the worst quality by less than this (quality units)...
  double min_worst_gain = 1e-4;
  /// ...and shrinks the deficit (the sum over tets of how far each is below
  /// the threshold) by less than this fraction of it (unitless).
  double min_deficit_gain = 0.01;
  /// Once the worst quality stalls (or the schedule ends) with the
  /// reconnections' locked floor above it, drop the floor (and reconnect
  /// once more at the end): a tet of four fixed vertices that beats the
  /// worst is then a gain.
  bool release_locked_floor = true;
  /// When the worst quality stalls, a lookahead pass (mesh/improve/lookahead.h)
  /// tries the reconnections of this many worst tets that pay only after
  /// smoothing (0: none). With boundary sliding, the lookahead slides the
  /// plans' boundary vertices too.
  int lookahead_tets = 24;
  /// After a round that did raise the worst quality, a lookahead pass on
  /// this many worst tets, at most lookahead_tets (0: the lookahead runs at
  /// stalls only, as before session 17). The greedy rounds can raise a creeping worst quality by
  /// little for many smoothing calls, where a lookahead that pays makes a
  /// step at once; half of lookahead_tets keeps its cost down.
  int lookahead_round_tets = 12;
  /// If set (not owned; built for this mesh with reconnect.rules.quality),
  /// every stage reads the tets' qualities from it and keeps it valid, the
  /// final compaction included; if not set, the schedule keeps its own.
  TetQualityCache* cache = nullptr;
  /// If set (not owned), polled by both stages.
  StopCheck* stop = nullptr;
};

/// Why RunQualitySchedule returned.
enum class ScheduleTermination {
  kConverged,    ///< a round improved neither the worst quality nor the deficit enough
  kRoundsDone,   ///< max_rounds rounds ran
  kBudgetSpent,  ///< the smoothing budget was used up
  kStopped,      ///< options.stop said stop
};
const char* ToString(ScheduleTermination termination);
bool FromString(std::string_view name, ScheduleTermination* termination);

/// What one round did.
struct ScheduleRound {
  ReconnectSummary reconnect;
  std::int64_t smoothing_calls = 0;  ///< vertex moves tried
  std::int64_t smoothing_moves = 0;  ///< vertex moves accepted
  std::int64_t lookahead_applied = 0;  ///< reconnections of the round's lookahead pass, if it ran
  double worst = 0.0;    ///< minimum quality after the round and its lookahead (quality units)
  double deficit = 0.0;  ///< sum of (threshold - quality) over tets below the threshold, after
  double reconnect_seconds = 0.0;  ///< wall time of the reconnection pass
  double smoothing_seconds = 0.0;  ///< of the focused smoothing's sweeps (ranking included)
  double lookahead_seconds = 0.0;  ///< of the lookahead pass, if it ran
  double seconds = 0.0;            ///< of the whole round: those, compaction, topology, measuring
};

struct ScheduleSummary {
  ScheduleTermination termination = ScheduleTermination::kRoundsDone;
  std::vector<ScheduleRound> rounds;
  double worst_before = 0.0, worst_after = 0.0;  ///< minimum quality (quality units)
  double deficit_before = 0.0, deficit_after = 0.0;
  std::int64_t reconnections = 0;    ///< operations applied, all rounds
  std::int64_t smoothing_moves = 0;  ///< accepted vertex moves, all rounds
  std::int64_t smoothing_calls = 0;
  std::int64_t boundary_moves = 0;   ///< accepted moves of sliding boundary vertices, all rounds
  int floor_released = 0;            ///< 1 if the locked floor was dropped (release_locked_floor)
  std::int64_t lookahead_passes = 0;   ///< lookahead passes run
  std::int64_t lookahead_applied = 0;  ///< reconnections the lookahead applied, with their smoothing
  std::int64_t lookahead_smoothing_calls = 0;  ///< vertex moves the lookahead tried on its copies (not in the budget)
  double seconds = 0.0;
};

/// An empty string if the options are usable, otherwise what is wrong with
/// the first bad one, naming its field (for the API boundary to report).
std::string CheckScheduleOptions(const ScheduleOptions& options);

/// Runs the schedule on mesh in place, with context built for this mesh.
/// Boundary vertices move only with BoundaryMode::kSlide, and then only
/// within their facets and segments; the volume change that sliding on
/// facets planar only up to rounding makes is spent from the context's
/// budget. The mesh is compacted at the end.
ScheduleSummary RunQualitySchedule(TetMesh& mesh, SwapContext& context, const ScheduleOptions& options);

}  // namespace tetopt
