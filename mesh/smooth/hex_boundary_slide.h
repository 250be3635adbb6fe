// Boundary sliding for hex meshes: a boundary vertex moves within its
// planar facet, or along the straight crease between two, as for tets
// (mesh/smooth/boundary_slide.h, the same classification). The facets are
// groups of boundary quads of one tag joined across edges where their
// normals agree within a tolerance. The move is the opt:<criterion> solve
// of the vertex's hex patch in the facet's 2-D or the crease's 1-D space,
// with the checks of the interior smoothers (exact positivity of every
// moving corner with the flatness margin, a strict rise of the local
// minimum), and a budget on the domain's volume: a facet is planar only up
// to its vertices' rounding.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "mesh/core/hex_mesh.h"
#include "mesh/smooth/boundary_slide.h"
#include "mesh/smooth/smooth_element.h"
#include "mesh/smooth/vertex_smoother.h"
#include "minimax/affine_subspace.h"
#include "minimax/solver.h"

namespace tetopt {

/// The sliding freedom of every vertex of a hex mesh. Quads join a facet
/// when they share an edge (and no other boundary quad does), have the same
/// tag and their normals differ by at most `tolerance` radians; a facet is
/// planar when every vertex lies within tolerance x diameter of its plane.
/// With noise_volume not null, writes the volume that the planar facets'
/// spread about their planes leaves undefined (the sum of area x largest
/// distance): the uncertainty of the domain's volume the input carries.
SlideConstraints HexSlideConstraints(const HexMesh& mesh, double tolerance, double* noise_volume = nullptr);

/// The volume the boundary quads enclose (each quad split both ways and
/// averaged, so that the result does not depend on the diagonal).
double HexDomainVolume(const HexMesh& mesh);

/// Slides boundary vertices of a hex mesh. Not thread-safe; after warm-up
/// a move allocates nothing.
class HexBoundarySlider {
 public:
  /// mesh, topology and constraints must outlive the slider. The net change
  /// of the enclosed volume is held within +-volume_budget (absolute).
  HexBoundarySlider(const HexSmoothOptions& options, HexMesh& mesh, const SmoothTopology& topology,
                    const SlideConstraints& constraints, double volume_budget);

  /// Tries to slide vertex v; kConstrained if it may not slide.
  MoveResult Move(Index v);

  double volume_change() const { return volume_change_; }
  const SmoothCounters& counters() const { return counters_; }

 private:
  using Patch = HexElement::Patch;
  template <int K>
  MoveResult Slide(Index v, const Patch& patch, const Eigen::Matrix<double, 3, K>& basis,
                   minimax::Solver<minimax::AffineSubspace<Patch, K>>& solver);
  /// The change of the enclosed volume when v moves from `from` to `to`.
  double VolumeChange(Index v, const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;

  HexSmoothSpec spec_;
  SmoothOrient orient_;
  HexMesh& mesh_;
  const SmoothTopology& topology_;
  const SlideConstraints& constraints_;
  double volume_budget_;
  double volume_change_ = 0.0;
  /// CSR: the boundary quads at each vertex.
  std::vector<Index> quad_offsets_, quads_at_;
  VertexPatchGather gather_;
  std::vector<Eigen::Vector3d> scratch_;
  minimax::Solver<minimax::AffineSubspace<Patch, 2>> plane_solver_;
  minimax::Solver<minimax::AffineSubspace<Patch, 1>> line_solver_;
  SmoothCounters counters_;
};

}  // namespace tetopt
