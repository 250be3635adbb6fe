// The boundary of a tet mesh as planar facets: maximal groups of boundary
// triangles of one tag joined across edges where their planes agree within
// a fold tolerance. Face swapping lets a boundary 2-2 swap exchange the
// diagonal of a quadrilateral that is planar only up to rounding when both
// its triangles lie in one planar facet (mesh/swap/flip.h); boundary sliding
// moves vertices within them.
//
// A facet is planar when every vertex lies within tolerance x diameter of
// its fitted plane, so a gently curved surface whose neighbouring
// triangles each fold by less than the tolerance is a facet but not a
// planar one. Facet numbers follow boundary face numbers, which 2-2 swaps
// keep, so a BoundaryFacets stays valid through swapping.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "mesh/core/tet_mesh.h"

namespace tetopt {

class BoundaryFacets {
 public:
  BoundaryFacets() = default;

  /// Groups the boundary faces of mesh. Two boundary faces sharing an edge
  /// (and no other boundary face) join when their tags are equal and their
  /// outward normals differ by at most `tolerance` radians, or when they
  /// are exactly coplanar with normals that agree.
  BoundaryFacets(const TetMesh& mesh, double tolerance);

  int NumFacets() const { return static_cast<int>(facets_.size()); }
  /// The facet of boundary face b.
  int FacetOf(Index b) const { return facet_of_[b]; }
  /// True if every vertex of facet k lies within tolerance x diameter of its plane.
  bool IsPlanar(int k) const { return facets_[k].planar; }
  /// Unit normal of facet k's fitted plane, pointing out of the domain.
  const Eigen::Vector3d& Normal(int k) const { return facets_[k].normal; }
  /// A point of facet k's fitted plane (the mean of its vertices).
  const Eigen::Vector3d& Origin(int k) const { return facets_[k].origin; }
  /// The largest distance of a vertex of facet k from its plane, relative
  /// to the facet's diameter (its bounding box diagonal).
  double Flatness(int k) const { return facets_[k].flatness; }
  /// Number of boundary faces in facet k.
  Index NumFaces(int k) const { return facets_[k].faces; }
  /// Area of facet k.
  double Area(int k) const { return facets_[k].area; }
  /// Number of planar facets.
  int NumPlanar() const;
  /// The volume that the spread of the planar facets' vertices about their
  /// planes leaves undefined: the sum of area x largest distance from the
  /// plane over the planar facets. It is the uncertainty of the domain's
  /// volume that the input's coordinates already carry (about 1e-16 of a
  /// unit cube's volume when written with 17 digits, 1e-9 with 9).
  double NoiseVolume() const;
  double tolerance() const { return tolerance_; }

 private:
  struct Facet {
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    double flatness = 0.0;
    double deviation = 0.0;
    double area = 0.0;
    Index faces = 0;
    bool planar = false;
  };
  std::vector<int> facet_of_;
  std::vector<Facet> facets_;
  double tolerance_ = 0.0;
};

}  // namespace tetopt
