// Laplacian and smart Laplacian smoothing: the candidate is the arithmetic
// mean of the distinct neighbour vertices (eq. 1 of the paper; for hexes,
// the vertices joined to it by a hex edge). The
// VertexSmoother base rejects it if a tet would invert and, for smart
// Laplacian, unless it raises the local minimum of the criterion.
#include <memory>

#include "mesh/smooth/vertex_smoother.h"

namespace tetopt {
namespace {

template <typename E>
class LaplacianSmoother final : public BasicVertexSmoother<E> {
  using Base = BasicVertexSmoother<E>;

 public:
  using Base::Base;

 private:
  bool Propose(Index v, const typename E::Patch&, typename Base::Proposal* proposal) override {
    return this->NeighbourMean(v, &proposal->x);
  }
};

}  // namespace

std::unique_ptr<VertexSmoother> MakeLaplacianSmoother(const SmoothOptions& options, TetMesh& mesh,
                                                      const SmoothTopology& topology) {
  return std::make_unique<LaplacianSmoother<TetElement>>(options, mesh, topology);
}

std::unique_ptr<HexVertexSmoother> MakeLaplacianSmoother(const HexSmoothOptions& options, HexMesh& mesh,
                                                         const SmoothTopology& topology) {
  return std::make_unique<LaplacianSmoother<HexElement>>(options, mesh, topology);
}

}  // namespace tetopt
