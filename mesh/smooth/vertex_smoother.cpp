#include "mesh/smooth/vertex_smoother.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <span>

#include "mesh/core/error.h"

namespace tetopt {

const char* ToString(MoveResult result) {
  switch (result) {
    case MoveResult::kApplied: return "applied";
    case MoveResult::kWouldInvert: return "would_invert";
    case MoveResult::kNoImprovement: return "no_improvement";
    case MoveResult::kConstrained: return "constrained";
    case MoveResult::kNotFinite: return "not_finite";
    case MoveResult::kOutsideBand: return "outside_band";
  }
  return "unknown";
}

bool FromString(std::string_view name, MoveResult* result) {
  for (int k = 0; k < kNumMoveResults; ++k) {
    const auto candidate = static_cast<MoveResult>(k);
    if (name == ToString(candidate)) {
      *result = candidate;
      return true;
    }
  }
  return false;
}

SmoothTopology SmoothTopology::Build(const TetMesh& mesh) {
  return {BuildIncidence(mesh), mesh.BoundaryVertexFlags()};
}

SmoothTopology SmoothTopology::Build(const HexMesh& mesh) {
  return {BuildIncidence(mesh), mesh.BoundaryVertexFlags()};
}

std::int64_t SmoothCounters::Calls() const {
  return std::accumulate(results.begin(), results.end(), std::int64_t{0});
}

void SmoothCounters::Add(const SmoothCounters& other) {
  for (int k = 0; k < kNumMoveResults; ++k) results[k] += other.results[k];
  for (int k = 0; k < kNumSolverTerminations; ++k) terminations[k] += other.terminations[k];
  solver_iterations += other.solver_iterations;
  function_evaluations += other.function_evaluations;
  gradient_evaluations += other.gradient_evaluations;
}

template <typename E>
MoveResult BasicVertexSmoother<E>::Move(Index v) {
  const MoveResult result = TryMove(v);
  ++counters_.results[static_cast<int>(result)];
  return result;
}

template <typename E>
double BasicVertexSmoother<E>::LocalMinimum(Index v) {
  return PatchOf(v).MinValue(mesh_.Point(v));
}

template <typename E>
typename E::Patch BasicVertexSmoother<E>::PatchOf(Index v) {
  const auto cells = E::Gather(gather_, mesh_, topology_.incidence, v);
  const Patch with_margin = E::MakePatch(gather_, cells, spec_.criterion, orient_);
  if (orient_.tolerance == 0.0 || with_margin.IsFeasible(mesh_.Point(v))) return with_margin;
  return E::MakePatch(gather_, cells, spec_.criterion, SmoothOrient{0.0});
}

template <typename E>
bool BasicVertexSmoother<E>::NeighbourMean(Index v, Eigen::Vector3d* mean) {
  const std::span<const Index> neighbours = gather_.Neighbours(mesh_, topology_.incidence, v);
  if (neighbours.empty()) return false;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Index w : neighbours) sum += mesh_.Point(w);
  *mean = sum / static_cast<double>(neighbours.size());
  return true;
}

template <typename E>
MoveResult BasicVertexSmoother<E>::TryMove(Index v) {
  if (!topology_.IsMovable(v)) return MoveResult::kConstrained;
  const Patch patch = PatchOf(v);
  const Eigen::Vector3d current = mesh_.Point(v);
  constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  Proposal proposal{current, kUnknown, kUnknown};
  if (!Propose(v, patch, &proposal)) return MoveResult::kNoImprovement;
  if (!proposal.x.allFinite()) return MoveResult::kNotFinite;
  if (proposal.x == current) return MoveResult::kNoImprovement;
  if (!patch.IsFeasible(proposal.x)) return MoveResult::kWouldInvert;
  if (spec_.RequiresImprovement()) {
    if (std::isnan(proposal.before)) proposal.before = patch.MinValue(current);
    if (std::isnan(proposal.after)) proposal.after = patch.MinValue(proposal.x);
    if (!std::isfinite(proposal.after)) return MoveResult::kNotFinite;
    if (!(proposal.after > proposal.before)) return MoveResult::kNoImprovement;
  }
  if (band_.enabled && !E::KeepsAngleBand(patch, current, proposal.x, band_)) return MoveResult::kOutsideBand;
  mesh_.SetPoint(v, proposal.x);
  return MoveResult::kApplied;
}

template class BasicVertexSmoother<TetElement>;
template class BasicVertexSmoother<HexElement>;

namespace {

template <typename Options, typename Mesh>
auto MakeSmoother(const Options& options, Mesh& mesh, const SmoothTopology& topology)
    -> decltype(MakeOptimizeSmoother(options, mesh, topology)) {
  switch (options.spec.method) {
    case SmoothMethod::kLaplacian:
    case SmoothMethod::kSmartLaplacian:
      return MakeLaplacianSmoother(options, mesh, topology);
    case SmoothMethod::kOptimize:
      return MakeOptimizeSmoother(options, mesh, topology);
    case SmoothMethod::kCeres:
      return MakeCeresSmoother(options, mesh, topology);
    case SmoothMethod::kGlobal:
      throw Error("smoothing: " + ToString(options.spec) +
                  " moves every vertex at once and has no per-vertex smoother");
  }
  return nullptr;
}

}  // namespace

std::unique_ptr<VertexSmoother> MakeVertexSmoother(const SmoothOptions& options, TetMesh& mesh,
                                                   const SmoothTopology& topology) {
  return MakeSmoother(options, mesh, topology);
}

std::unique_ptr<HexVertexSmoother> MakeVertexSmoother(const HexSmoothOptions& options, HexMesh& mesh,
                                                      const SmoothTopology& topology) {
  return MakeSmoother(options, mesh, topology);
}

}  // namespace tetopt
