// The Ceres baseline: the vertex patch's soft-minimum surrogate maximized by
// L-BFGS (minimax/ceres_smooth.h). The only translation unit that includes
// Ceres. Ceres allocates on every solve; the baseline is for comparison, not
// for speed.
#include <memory>

#include "mesh/smooth/vertex_smoother.h"
#include "minimax/ceres_smooth.h"

namespace tetopt {
namespace {

minimax::SmoothOptions ToMinimax(const SmoothCeresOptions& o) {
  minimax::SmoothOptions m;
  m.sharpness = o.sharpness;
  m.max_iterations = o.max_iterations;
  m.function_tolerance = o.function_tolerance;
  m.gradient_tolerance = o.gradient_tolerance;
  m.parameter_tolerance = o.parameter_tolerance;
  m.lbfgs_rank = o.lbfgs_rank;
  return m;
}

template <typename E>
class CeresSmoother final : public BasicVertexSmoother<E> {
  using Base = BasicVertexSmoother<E>;

 public:
  CeresSmoother(const typename Base::Options& options, typename E::Mesh& mesh,
                const SmoothTopology& topology)
      : Base(options, mesh, topology), options_(ToMinimax(options.ceres)) {}

 private:
  bool Propose(Index, const typename E::Patch& patch, typename Base::Proposal* proposal) override {
    const minimax::Summary s = minimax::MaximizeSmooth(patch, proposal->x, options_);
    SmoothCounters& c = this->mutable_counters();
    ++c.terminations[static_cast<int>(s.termination)];
    c.solver_iterations += s.iterations;
    c.function_evaluations += s.function_evaluations;
    c.gradient_evaluations += s.gradient_evaluations;
    // The summary's values are the true minimum of the patch, not the surrogate.
    proposal->before = s.initial_value;
    proposal->after = s.final_value;
    return s.termination != minimax::Termination::kInfeasibleStart;
  }

  minimax::SmoothOptions options_;
};

}  // namespace

std::unique_ptr<VertexSmoother> MakeCeresSmoother(const SmoothOptions& options, TetMesh& mesh,
                                                  const SmoothTopology& topology) {
  return std::make_unique<CeresSmoother<TetElement>>(options, mesh, topology);
}

std::unique_ptr<HexVertexSmoother> MakeCeresSmoother(const HexSmoothOptions& options, HexMesh& mesh,
                                                     const SmoothTopology& topology) {
  return std::make_unique<CeresSmoother<HexElement>>(options, mesh, topology);
}

}  // namespace tetopt
