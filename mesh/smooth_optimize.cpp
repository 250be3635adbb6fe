// Optimization-based smoothing: the vertex patch's minimax problem (maximize
// the minimum of the criterion over the incident tets) solved by the
// active-set method of minimax/solver.h from the current position. One
// Solver is reused for every vertex, so a move allocates nothing once the
// solver's workspace has grown to the largest patch.
#include <memory>

#include "mesh/vertex_smoother.h"
#include "minimax/solver.h"

namespace tetopt {
namespace {

template <typename E>
class OptimizeSmoother final : public BasicVertexSmoother<E> {
  using Base = BasicVertexSmoother<E>;

 public:
  OptimizeSmoother(const typename Base::Options& options, typename E::Mesh& mesh,
                   const SmoothTopology& topology)
      : Base(options, mesh, topology), solver_(options.solver) {}

 private:
  bool Propose(Index, const typename E::Patch& patch, typename Base::Proposal* proposal) override {
    const minimax::Summary s = solver_.Solve(patch, proposal->x);
    SmoothCounters& c = this->mutable_counters();
    ++c.terminations[static_cast<int>(s.termination)];
    c.solver_iterations += s.iterations;
    c.function_evaluations += s.function_evaluations;
    c.gradient_evaluations += s.gradient_evaluations;
    // The solver's values are the patch's own: no need to evaluate again.
    proposal->before = s.initial_value;
    proposal->after = s.final_value;
    return s.iterations > 0;
  }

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
