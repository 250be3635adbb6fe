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

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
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

/// A boundary polygon (a triangle or a quad, `size` corners in v) and the
/// facet it belongs to, for SlideConstraints::Classify.
struct BoundaryPolygon {
  std::array<Index, 4> v{};
  int size = 3;
  int facet = -1;
};

/// What the classification needs of a facet.
struct FacetPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< unit, outward
  bool planar = false;
};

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

  /// The same classification from the boundary polygons of any mesh (tet
  /// triangles or hex quads): `boundary` flags the boundary vertices and
  /// `hard` those that never slide (interfaces, region boundaries).
  static SlideConstraints Classify(std::span<const Eigen::Vector3d> points, std::span<const char> boundary,
                                   std::span<const char> hard, std::span<const BoundaryPolygon> polygons,
                                   std::span<const FacetPlane> facets, double tolerance);

  bool IsSlidable(Index v) const { return kind[v] == SlideKind::kFacet || kind[v] == SlideKind::kSegment; }
};

/// Two unit vectors spanning the plane with unit normal d.
inline Eigen::Matrix<double, 3, 2> PlaneBasis(const Eigen::Vector3d& d) {
  const Eigen::Vector3d helper = std::abs(d.x()) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  Eigen::Matrix<double, 3, 2> basis;
  basis.col(0) = d.cross(helper).normalized();
  basis.col(1) = d.cross(basis.col(0)).normalized();
  return basis;
}

/// The part of a slide that tets and hexes share: the patch's opt solve in
/// the subspace origin + basis u, counted into `counters`, then the checks
/// of every smoother (a finite, feasible, different point that strictly
/// raises the local minimum). kApplied means that *x passed them; the
/// caller adds its own checks and moves the vertex.
template <typename Patch, int K>
MoveResult SolveSlide(const Patch& patch, const Eigen::Vector3d& origin, const Eigen::Matrix<double, 3, K>& basis,
                      minimax::Solver<minimax::AffineSubspace<Patch, K>>& solver,
                      std::vector<Eigen::Vector3d>& scratch, SmoothCounters& counters, Eigen::Vector3d* x) {
  const minimax::AffineSubspace<Patch, K> subspace(patch, origin, basis, scratch);
  Eigen::Matrix<double, K, 1> u = Eigen::Matrix<double, K, 1>::Zero();
  const minimax::Summary s = solver.Solve(subspace, u);
  ++counters.terminations[static_cast<int>(s.termination)];
  counters.solver_iterations += s.iterations;
  counters.function_evaluations += s.function_evaluations;
  counters.gradient_evaluations += s.gradient_evaluations;
  *x = subspace.Point(u);
  if (!x->allFinite()) return MoveResult::kNotFinite;
  if (*x == origin) return MoveResult::kNoImprovement;
  if (!patch.IsFeasible(*x)) return MoveResult::kWouldInvert;
  if (!std::isfinite(s.final_value)) return MoveResult::kNotFinite;
  if (!(s.final_value > s.initial_value)) return MoveResult::kNoImprovement;
  return MoveResult::kApplied;
}

/// The move of a boundary vertex that tets and hexes share: if v may slide,
/// gathers its patch (held to the flatness margin only if v's cells meet it
/// now, as for interior vertices) and returns slide(patch, basis) with the
/// segment's 3x1 or the facet's 3x2 basis; kConstrained otherwise.
template <typename E, typename SlideFn>
MoveResult SlideVertex(Index v, const SlideConstraints& constraints, const SmoothTopology& topology,
                       const typename E::Mesh& mesh, VertexPatchGather& gather, typename E::Criterion criterion,
                       const SmoothOrient& orient, SlideFn&& slide) {
  if (!constraints.IsSlidable(v) || topology.incidence.offsets[v + 1] <= topology.incidence.offsets[v])
    return MoveResult::kConstrained;
  const auto cells = E::Gather(gather, mesh, topology.incidence, v);
  const bool margin =
      orient.tolerance == 0.0 || E::MakePatch(gather, cells, criterion, orient).IsFeasible(mesh.Point(v));
  const typename E::Patch patch = E::MakePatch(gather, cells, criterion, margin ? orient : SmoothOrient{0.0});
  const Eigen::Vector3d& d = constraints.direction[v];
  if (constraints.kind[v] == SlideKind::kSegment) return slide(patch, Eigen::Matrix<double, 3, 1>(d));
  return slide(patch, PlaneBasis(d));
}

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
