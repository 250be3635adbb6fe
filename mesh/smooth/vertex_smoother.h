// One local smoothing move: relocate one interior vertex with one of the
// smoothers (Laplacian, smart Laplacian, optimization-based, Ceres), with
// the checks every smoother shares. SmoothMesh (mesh/smooth/smooth.h) drives these
// over whole passes; tests call Move directly to check the invariants after
// each accepted move. One design for both element types: the smoothers are
// templates over TetElement or HexElement (mesh/smooth/smooth_element.h), and
// VertexSmoother / HexVertexSmoother name the two instantiations (explicit
// instantiations in the .cpp files).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "mesh/core/hex_mesh.h"
#include "mesh/core/predicates.h"
#include "mesh/smooth/smooth_element.h"
#include "mesh/smooth/smooth_options.h"
#include "mesh/smooth/smooth_orient.h"
#include "mesh/core/tet_mesh.h"
#include "mesh/smooth/vertex_patch_gather.h"
#include "minimax/termination.h"
#include "quality/vertex_patch.h"

namespace tetopt {

/// The outcome of one local move.
enum class MoveResult {
  kApplied,        ///< the vertex moved; every check passed
  kWouldInvert,    ///< the candidate makes an incident tet (hex corner) non-positive
                   ///< (exact test) or too flat to evaluate (SmoothOptions::flat_tolerance)
  kNoImprovement,  ///< no candidate, the candidate is the current point, or it does not
                   ///< strictly raise the local minimum of the criterion
  kConstrained,    ///< a boundary vertex (or one without tets): never moved
  kNotFinite,      ///< the candidate position or its quality is not finite
  kOutsideBand,    ///< the candidate takes a patch angle out of SmoothOptions::angle_band
};
inline constexpr int kNumMoveResults = 6;

/// Stable name, e.g. "would_invert".
const char* ToString(MoveResult result);
/// Parses a name written by ToString; false (and *result unchanged) otherwise.
bool FromString(std::string_view name, MoveResult* result);

/// Number of minimax::Termination values (kInfeasibleStart is the last).
inline constexpr int kNumSolverTerminations =
    static_cast<int>(minimax::Termination::kInfeasibleStart) + 1;

/// The patch type every tet smoother evaluates: the criterion's functions
/// over the tets incident to the free vertex, feasibility by SmoothOrient.
using SmoothPatch = TetElement::Patch;
/// The hex counterpart: corner scaled Jacobians around the free vertex.
using HexSmoothPatch = HexElement::Patch;

/// What smoothing needs of the connectivity, built once: the CSR
/// vertex-to-cell incidence and the boundary flags. Valid while the mesh's
/// connectivity does not change (moving vertices is fine). Read-only during
/// smoothing, so one topology can serve several smoothers.
struct SmoothTopology {
  /// Vertex to tets (or hexes, for a hex mesh).
  VertexIncidence incidence;
  /// BoundaryVertexFlags of the mesh: 1 for a vertex on a boundary face or interface.
  std::vector<char> boundary;

  static SmoothTopology Build(const TetMesh& mesh);
  static SmoothTopology Build(const HexMesh& mesh);

  /// True for an interior vertex with at least one tet: the vertices smoothing may move.
  bool IsMovable(Index v) const {
    return boundary[v] == 0 && incidence.offsets[v + 1] > incidence.offsets[v];
  }
};

/// Counts that a smoother accumulates over its calls.
struct SmoothCounters {
  /// Calls by outcome, indexed by MoveResult.
  std::array<std::int64_t, kNumMoveResults> results{};
  /// Local solves by termination, indexed by minimax::Termination (opt and
  /// ceres only).
  std::array<std::int64_t, kNumSolverTerminations> terminations{};
  std::int64_t solver_iterations = 0;     ///< accepted solver steps (opt) or L-BFGS iterations (ceres)
  std::int64_t function_evaluations = 0;  ///< patch Values calls (all functions at one point)
  std::int64_t gradient_evaluations = 0;  ///< single-function gradients

  std::int64_t Calls() const;
  std::int64_t Accepted() const { return results[static_cast<int>(MoveResult::kApplied)]; }
  /// Adds other's counts to these.
  void Add(const SmoothCounters& other);
};

/// Moves single vertices of one mesh of element type E (TetElement or
/// HexElement). The common checks live here: a boundary vertex is never
/// moved; a candidate is rejected if it is not finite, equals the current
/// point, or gives an incident tet (hex corner) a non-positive exact
/// orientation (or a volume below the flatness margin of SmoothOrient, when
/// the vertex's cells all meet it at the start); for every method but plain
/// Laplacian it must also strictly raise the minimum of the criterion over
/// the vertex's patch. Subclasses only propose the candidate. Not
/// thread-safe (one per thread); after warm-up a move allocates nothing
/// (Ceres excepted).
template <typename E>
class BasicVertexSmoother {
 public:
  using Element = E;
  using Mesh = typename E::Mesh;
  using Patch = typename E::Patch;
  using Options = BasicSmoothOptions<typename E::Criterion>;
  using Spec = BasicSmoothSpec<typename E::Criterion>;

  /// The mesh and topology must outlive the smoother.
  BasicVertexSmoother(const Options& options, Mesh& mesh, const SmoothTopology& topology)
      : spec_(options.spec),
        orient_{options.flat_tolerance},
        band_(options.angle_band),
        mesh_(mesh),
        topology_(topology) {}
  virtual ~BasicVertexSmoother() = default;
  BasicVertexSmoother(const BasicVertexSmoother&) = delete;
  BasicVertexSmoother& operator=(const BasicVertexSmoother&) = delete;

  /// Tries to move vertex v and counts the outcome.
  MoveResult Move(Index v);

  /// The minimum of the criterion over v's patch at its current position
  /// (+infinity for a vertex without cells). For hexes the patch holds the
  /// corners that move with v; the others cannot change.
  double LocalMinimum(Index v);

  const Spec& spec() const { return spec_; }
  const SmoothCounters& counters() const { return counters_; }

 protected:
  /// A candidate position, and optionally the local minimum before and at
  /// it when the proposer already knows them (NaN: the base computes them).
  struct Proposal {
    Eigen::Vector3d x;
    double before;
    double after;
  };

  /// Sets proposal->x (it starts at the current position). Returns false
  /// when there is no candidate (e.g. the solver took no step).
  virtual bool Propose(Index v, const Patch& patch, Proposal* proposal) = 0;

  /// The mean of v's edge neighbours (eq. 1 of the paper); false if v has none.
  bool NeighbourMean(Index v, Eigen::Vector3d* mean);

  const Mesh& mesh() const { return mesh_; }
  const SmoothTopology& topology() const { return topology_; }
  VertexPatchGather& gather() { return gather_; }
  SmoothCounters& mutable_counters() { return counters_; }

 private:
  MoveResult TryMove(Index v);
  /// The patch of v, with the flatness margin only if v's cells meet it now
  /// (otherwise a vertex of an already flat cell could never move).
  Patch PatchOf(Index v);

  Spec spec_;
  SmoothOrient orient_;
  AngleBand band_;
  Mesh& mesh_;
  const SmoothTopology& topology_;
  VertexPatchGather gather_;
  SmoothCounters counters_;
};

extern template class BasicVertexSmoother<TetElement>;
extern template class BasicVertexSmoother<HexElement>;

/// The tet smoother.
using VertexSmoother = BasicVertexSmoother<TetElement>;
/// The hex smoother.
using HexVertexSmoother = BasicVertexSmoother<HexElement>;

/// lap or smartlap:<criterion>: the mean of the distinct (edge) neighbours (eq. 1).
std::unique_ptr<VertexSmoother> MakeLaplacianSmoother(const SmoothOptions& options, TetMesh& mesh,
                                                      const SmoothTopology& topology);
std::unique_ptr<HexVertexSmoother> MakeLaplacianSmoother(const HexSmoothOptions& options, HexMesh& mesh,
                                                         const SmoothTopology& topology);
/// opt:<criterion>: minimax::Solver (options.solver) on the patch from the
/// current position.
std::unique_ptr<VertexSmoother> MakeOptimizeSmoother(const SmoothOptions& options, TetMesh& mesh,
                                                     const SmoothTopology& topology);
std::unique_ptr<HexVertexSmoother> MakeOptimizeSmoother(const HexSmoothOptions& options, HexMesh& mesh,
                                                        const SmoothTopology& topology);
/// ceres:<criterion>: the soft-minimum surrogate (options.ceres) maximized by Ceres.
std::unique_ptr<VertexSmoother> MakeCeresSmoother(const SmoothOptions& options, TetMesh& mesh,
                                                  const SmoothTopology& topology);
std::unique_ptr<HexVertexSmoother> MakeCeresSmoother(const HexSmoothOptions& options, HexMesh& mesh,
                                                     const SmoothTopology& topology);

/// The smoother for options.spec.
std::unique_ptr<VertexSmoother> MakeVertexSmoother(const SmoothOptions& options, TetMesh& mesh,
                                                   const SmoothTopology& topology);
std::unique_ptr<HexVertexSmoother> MakeVertexSmoother(const HexSmoothOptions& options, HexMesh& mesh,
                                                      const SmoothTopology& topology);

}  // namespace tetopt
