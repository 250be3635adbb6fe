// Optimization-based smoothing: the vertex patch's minimax problem (maximize
// the minimum of the criterion over the incident tets) solved by the
// active-set method of minimax/solver.h from the current position, or from
// the Laplacian point when that is better (SmoothOptions::opt_start). One
// Solver is reused for every vertex, so a move allocates nothing once the
// solver's workspace has grown to the largest patch.
#include <cmath>
#include <limits>
#include <memory>

#include "mesh/smooth/vertex_smoother.h"
#include "minimax/solver.h"

namespace tetopt {
namespace {

template <typename E>
class OptimizeSmoother final : public BasicVertexSmoother<E> {
  using Base = BasicVertexSmoother<E>;

 public:
  OptimizeSmoother(const typename Base::Options& options, typename E::Mesh& mesh,
                   const SmoothTopology& topology)
      : Base(options, mesh, topology), start_(options.opt_start), solver_(options.solver) {}

 private:
  bool Propose(Index v, const typename E::Patch& patch, typename Base::Proposal* proposal) override {
    const Eigen::Vector3d current = proposal->x;
    double before = std::numeric_limits<double>::quiet_NaN();
    if (start_ == OptStart::kLaplacian) {
      // The Laplacian point becomes the start only if it is itself an
      // acceptable move, so the solve can only add to what it gains.
      Eigen::Vector3d mean;
      before = patch.MinValue(current);
      if (this->NeighbourMean(v, &mean) && patch.IsFeasible(mean) && patch.MinValue(mean) > before)
        proposal->x = mean;
    }
    const minimax::Summary s = solver_.Solve(patch, proposal->x);
    SmoothCounters& c = this->mutable_counters();
    ++c.terminations[static_cast<int>(s.termination)];
    c.solver_iterations += s.iterations;
    c.function_evaluations += s.function_evaluations;
    c.gradient_evaluations += s.gradient_evaluations;
    // The solver's values are the patch's own: no need to evaluate again.
    proposal->before = std::isnan(before) ? s.initial_value : before;
    proposal->after = s.final_value;
    return s.iterations > 0 || proposal->x != current;
  }

  OptStart start_;
  minimax::Solver<typename E::Patch> solver_;
};

}  // namespace

std::unique_ptr<VertexSmoother> MakeOptimizeSmoother(const SmoothOptions& options, TetMesh& mesh,
                                                     const SmoothTopology& topology) {
  return std::make_unique<OptimizeSmoother<TetElement>>(options, mesh, topology);
}

std::unique_ptr<HexVertexSmoother> MakeOptimizeSmoother(const HexSmoothOptions& options, HexMesh& mesh,
                                                        const SmoothTopology& topology) {
  return std::make_unique<OptimizeSmoother<HexElement>>(options, mesh, topology);
}

}  // namespace tetopt
