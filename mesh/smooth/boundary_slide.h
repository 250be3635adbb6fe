// Boundary sliding: a boundary vertex may move within its planar facet, or
// along the straight segment where two planar facets meet; corners (and
// vertices on curved facets, interfaces or region boundaries) never move.
// The move is the opt:<criterion> minimax solve of the vertex's patch in
// the facet's 2-D or the segment's 1-D parameter space
// (minimax/affine_subspace.h), with the checks of every smoother: exact
// positivity with the flatness margin, a strict rise of the local minimum,
// the angle band. A move also changes the domain's volume only by what the
// facet's own rounding allows, within a budget.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "mesh/core/boundary_facets.h"
#include "mesh/core/tet_mesh.h"
#include "mesh/smooth/vertex_smoother.h"
#include "minimax/affine_subspace.h"
#include "minimax/solver.h"

namespace tetopt {

/// Where a vertex may go.
enum class SlideKind : std::uint8_t {
  kInterior,  ///< not on the boundary: the ordinary smoothers move it
  kFacet,     ///< within the plane of its one planar facet
  kSegment,   ///< along the straight crease between two planar facets
  kFixed,     ///< a corner, a vertex of a curved facet, an interface or a region boundary
};
/// Stable name: "interior", "facet", "segment" or "fixed".
const char* ToString(SlideKind kind);
bool FromString(std::string_view name, SlideKind* kind);

/// The sliding freedom of every vertex of a mesh, from its facets.
struct SlideConstraints {
  std::vector<SlideKind> kind;
  /// kFacet: the facet's unit normal; kSegment: the segment's unit
  /// direction, the cross product of its two facets' normals.
  std::vector<Eigen::Vector3d> direction;

  /// Classifies the vertices. A crease vertex slides only if exactly two
  /// crease edges meet there and they are straight within `tolerance`
  /// radians (the coplanar tolerance of the facets).
  static SlideConstraints Build(const TetMesh& mesh, const BoundaryFacets& facets, double tolerance);

  bool IsSlidable(Index v) const { return kind[v] == SlideKind::kFacet || kind[v] == SlideKind::kSegment; }
};

/// Slides boundary vertices of one mesh. Not thread-safe; after warm-up a
/// move allocates nothing.
class BoundarySlider {
 public:
  /// mesh, topology and constraints must outlive the slider. The net domain
  /// volume change of the moves is held within +-volume_budget (absolute),
  /// counting from volume_change (the change already made).
  BoundarySlider(const SmoothOptions& options, TetMesh& mesh, const SmoothTopology& topology,
                 const SlideConstraints& constraints, double volume_budget, double volume_change);

  /// Tries to slide vertex v; kConstrained if it may not slide.
  MoveResult Move(Index v);

  /// Undoes the last applied move, which moved v from `position`.
  void Undo(Index v, const Eigen::Vector3d& position) {
    mesh_.SetPoint(v, position);
    volume_change_ -= last_change_;
    last_change_ = 0.0;
  }

  /// Net volume change of all moves so far, earlier ones included (absolute).
  double volume_change() const { return volume_change_; }
  const SmoothCounters& counters() const { return counters_; }

 private:
  template <int K>
  MoveResult Slide(Index v, const SmoothPatch& patch, const Eigen::Matrix<double, 3, K>& basis,
                   minimax::Solver<minimax::AffineSubspace<SmoothPatch, K>>& solver);

  SmoothSpec spec_;
  SmoothOrient orient_;
  AngleBand band_;
  TetMesh& mesh_;
  const SmoothTopology& topology_;
  const SlideConstraints& constraints_;
  double volume_budget_;
  double volume_change_;
  double last_change_ = 0.0;
  VertexPatchGather gather_;
  std::vector<Eigen::Vector3d> scratch_;
  minimax::Solver<minimax::AffineSubspace<SmoothPatch, 2>> plane_solver_;
  minimax::Solver<minimax::AffineSubspace<SmoothPatch, 1>> line_solver_;
  SmoothCounters counters_;
};

}  // namespace tetopt
