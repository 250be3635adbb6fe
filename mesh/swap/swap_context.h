// What a face swap must respect besides its own five points, built once per
// swapping run: the faces that must stay (ConstrainedFaces), the vertices
// that never move, the planar boundary facets within which a boundary
// quadrilateral that is planar only up to rounding may be swapped, and the
// domain volume those swaps may change.
#pragma once

#include <vector>

#include "mesh/core/boundary_facets.h"
#include "mesh/swap/constrained_faces.h"
#include "mesh/core/near_coplanar.h"
#include "mesh/core/tet_mesh.h"

namespace tetopt {

/// The tolerances of swapping points that are coplanar only up to rounding.
struct CoplanarRules {
  /// Fold tolerance in radians (mesh/core/near_coplanar.h): an edge of a face's
  /// five points folded by at most this counts as coplanar, and so does a
  /// pair of boundary triangles when grouping facets. 0: exact coplanarity only.
  double tolerance = kDefaultCoplanarTolerance;
  /// Net change of the domain's volume that near-coplanar boundary 2-2
  /// swaps may always make, relative to the reference volume (unitless).
  /// Each such swap changes the volume by that of the flat tet between the
  /// two diagonals; one that would take the net change past the budget is
  /// refused (FlipResult::kVolumeBudget). With budget_within_rounding the
  /// budget is raised to the volume that the input's own rounding leaves
  /// undefined (BoundaryFacets::NoiseVolume) when that is larger, so that a
  /// file written with 9 digits may be swapped within its precision.
  double volume_budget = 1e-12;
  /// Also allow the volume that the input's rounding leaves undefined
  /// (BoundaryFacets::NoiseVolume). false: volume_budget alone, for users
  /// who need the volume kept to it even on coarsely written files, at the
  /// price of their near-coplanar boundary swaps.
  bool budget_within_rounding = true;
};

class SwapContext {
 public:
  /// For mesh as it is now. reference_volume is the volume the budget is
  /// relative to (0: mesh's volume); volume_change the net change already
  /// made by earlier runs on the same domain (absolute).
  explicit SwapContext(const TetMesh& mesh, const CoplanarRules& rules = {}, double reference_volume = 0.0,
                       double volume_change = 0.0);

  const ConstrainedFaces& constraints() const { return constraints_; }
  const BoundaryFacets& facets() const { return facets_; }
  const CoplanarRules& rules() const { return rules_; }
  /// True if v never moves: it lies on the boundary, an interface triangle
  /// or a face between regions (TetMesh::BoundaryVertexFlags). A tet whose
  /// four vertices are fixed can never be repaired by smoothing.
  bool IsFixed(Index v) const { return fixed_[v] != 0; }
  /// True if all four vertices of tet v are fixed: no smoothing can change it.
  bool IsLocked(const Tet& v) const { return IsFixed(v[0]) && IsFixed(v[1]) && IsFixed(v[2]) && IsFixed(v[3]); }

  /// The smallest dihedral sine a new tet of four fixed vertices must have,
  /// unless a fixed tet it replaces was already below it (0: no floor
  /// beyond the worst tet replaced). Such a tet can never be smoothed.
  double locked_floor() const { return locked_floor_; }
  void set_locked_floor(double sine) { locked_floor_ = sine; }

  /// True if a further net volume change of `change` stays within the budget.
  bool WithinBudget(double change) const;
  /// Records a volume change made by a swap (absolute units).
  void Spend(double change);
  /// Net change of the domain's volume so far, earlier runs included (absolute).
  double volume_change() const { return volume_change_; }
  /// Sum of the absolute changes of this run's swaps (absolute).
  double volume_moved() const { return volume_moved_; }
  double reference_volume() const { return reference_volume_; }
  /// The largest |net volume change| allowed (absolute units).
  double volume_budget() const { return budget_; }

 private:
  CoplanarRules rules_;
  ConstrainedFaces constraints_;
  BoundaryFacets facets_;
  std::vector<char> fixed_;
  double reference_volume_ = 0.0;
  double volume_change_ = 0.0;
  double volume_moved_ = 0.0;
  double budget_ = 0.0;
  double locked_floor_ = 0.0;
};

}  // namespace tetopt
