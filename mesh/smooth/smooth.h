// Mesh smoothing: passes of local vertex moves by one of the paper's
// smoothers (Laplacian, smart Laplacian, optimization-based for a
// criterion) or the Ceres baseline. Boundary vertices never move and the
// connectivity never changes; every accepted move keeps all tets positive
// and, except for plain Laplacian, strictly raises the local minimum of the
// criterion (see mesh/smooth/vertex_smoother.h). The same driver serves tet and hex
// meshes: the statistics are templates over the element traits of
// mesh/smooth/smooth_element.h, and SmoothMesh has one overload per mesh type.
#pragma once

#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "mesh/measure/fixed_tet_floor.h"
#include "mesh/core/hex_mesh.h"
#include "mesh/measure/quality_report.h"
#include "mesh/smooth/smooth_element.h"
#include "mesh/smooth/smooth_options.h"
#include "mesh/core/tet_mesh.h"
#include "mesh/smooth/vertex_smoother.h"

namespace tetopt {

/// Why SmoothMesh stopped.
enum class SmoothTermination {
  kPassesDone,     ///< SmoothOptions::passes passes were run
  kConverged,      ///< a pass accepted no move, or raised the minimum by less than the tolerance
  kNothingToMove,  ///< the mesh has no interior vertex
  kStopped,        ///< SmoothOptions::stop said stop (its reason() says why)
};

/// Stable name: "passes_done", "converged", "nothing_to_move" or "stopped".
const char* ToString(SmoothTermination termination);
/// Parses a name written by ToString; false (and *termination unchanged) otherwise.
bool FromString(std::string_view name, SmoothTermination* termination);

/// Statistics of one pass over a mesh of element type E.
template <typename E>
struct BasicSmoothPassStats {
  int pass = 0;                 ///< 1 for the first pass of its stage
  int stage = 0;                ///< its stage's index in SmoothStages (0 for SmoothMesh)
  /// Vertices visited: the interior vertices, fewer in a stopped pass.
  std::int64_t calls = 0;
  std::int64_t accepted = 0;    ///< moves applied
  double seconds = 0.0;         ///< time of the moves (ranking and statistics excluded)
  double us_per_call = 0.0;     ///< microseconds per call
  /// Minimum of the criterion over the movable cells (those with an
  /// interior vertex) after the pass (criterion units: radians for the angle
  /// criteria, minus the largest angle for minmax-angle, the scaled Jacobian
  /// for hexes).
  double criterion_minimum = 0.0;
  /// Boundary vertices slid after the pass (hex meshes with slide_boundary).
  std::int64_t slid = 0;
  SmoothCounters counters;      ///< this pass's outcomes and solver counts
  typename E::Report quality;   ///< the whole mesh after the pass
};

/// What SmoothMesh did.
template <typename E>
struct BasicSmoothSummary {
  SmoothTermination termination = SmoothTermination::kPassesDone;
  BasicSmoothSpec<typename E::Criterion> spec;
  Index interior_vertices = 0;    ///< vertices a pass visits
  int colours = 0;                ///< colours of the coloured schedule's last pass (0: serial schedule)
  std::vector<BasicSmoothPassStats<E>> passes;
  SmoothCounters counters;        ///< over all passes
  typename E::Report before;
  typename E::Report after;
  double criterion_minimum_before = 0.0;  ///< over the movable cells, as in SmoothPassStats
  double criterion_minimum_after = 0.0;
  /// The quality range of the cells no smoother can change.
  typename E::Floor fixed_floor;
  double seconds = 0.0;           ///< wall time of the whole run, statistics included
};

using SmoothPassStats = BasicSmoothPassStats<TetElement>;
using SmoothSummary = BasicSmoothSummary<TetElement>;
using HexSmoothPassStats = BasicSmoothPassStats<HexElement>;
using HexSmoothSummary = BasicSmoothSummary<HexElement>;

/// Called after each pass, e.g. to print progress (SmoothMesh never prints).
using SmoothPassCallback = std::function<void(const SmoothPassStats&)>;
using HexSmoothPassCallback = std::function<void(const HexSmoothPassStats&)>;

/// Smooths the interior vertices of mesh in place. Throws tetopt::Error if
/// options.passes or options.threads is negative.
SmoothSummary SmoothMesh(TetMesh& mesh, const SmoothOptions& options,
                         const SmoothPassCallback& on_pass = {});
/// The same for a hex mesh (lap, or smartlap / opt / ceres with a hex criterion).
HexSmoothSummary SmoothMesh(HexMesh& mesh, const HexSmoothOptions& options,
                            const HexSmoothPassCallback& on_pass = {});

/// Runs smoothing stages in order in one run (e.g. lap, then opt on the
/// vertices of the bad cells: `--smooth lap,opt:... --focus-below inf,0.5`).
/// Returns their summaries, one per stage run; a stopped stage is the last.
/// The passes of every stage go to on_pass.
std::vector<SmoothSummary> SmoothStages(TetMesh& mesh, const std::vector<SmoothOptions>& stages,
                                        const SmoothPassCallback& on_pass = {});
std::vector<HexSmoothSummary> SmoothStages(HexMesh& mesh, const std::vector<HexSmoothOptions>& stages,
                                           const HexSmoothPassCallback& on_pass = {});

/// The stages of one run as one summary: the first's `before`, the last's
/// `after`, spec and termination, all passes in order, counts and times
/// summed. A single stage is returned as it is.
SmoothSummary CombineStages(const std::vector<SmoothSummary>& stages);
HexSmoothSummary CombineStages(const std::vector<HexSmoothSummary>& stages);

}  // namespace tetopt
