#include "mesh/core/boundary_facets.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "mesh/core/near_coplanar.h"
#include "mesh/core/predicates.h"

namespace tetopt {
namespace {

// One boundary edge occurrence: the edge's sorted vertices, the boundary
// face, and the face's third vertex.
struct EdgeUse {
  std::array<Index, 2> edge;
  Index face;
  Index apex;
  bool operator<(const EdgeUse& o) const { return edge != o.edge ? edge < o.edge : face < o.face; }
};

int Find(std::vector<int>& parent, int x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

}  // namespace

BoundaryFacets::BoundaryFacets(const TetMesh& mesh, double tolerance) : tolerance_(tolerance) {
  const Index nb = mesh.NumBoundaryFaces();
  std::vector<Triangle> tri(nb);
  std::vector<EdgeUse> uses;
  uses.reserve(3 * static_cast<std::size_t>(nb));
  for (Index b = 0; b < nb; ++b) {
    const FaceRef f = mesh.Boundary(b).face;
    tri[b] = mesh.FaceVertices(FaceTet(f), FaceCorner(f));
    for (int k = 0; k < 3; ++k) {
      const Index u = tri[b][k], v = tri[b][(k + 1) % 3];
      uses.push_back({{std::min(u, v), std::max(u, v)}, b, tri[b][(k + 2) % 3]});
    }
  }
  std::sort(uses.begin(), uses.end());
  const double sine = std::sin(std::min(tolerance, M_PI / 2));
  std::vector<int> parent(nb);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i + 1 < uses.size(); ++i) {
    const EdgeUse &x = uses[i], &y = uses[i + 1];
    if (x.edge != y.edge || (i + 2 < uses.size() && uses[i + 2].edge == x.edge) ||
        (i > 0 && uses[i - 1].edge == x.edge))
      continue;  // not an edge of exactly two boundary faces
    if (mesh.Boundary(x.face).tag != mesh.Boundary(y.face).tag) continue;
    // Orient the edge as it runs in x's triangle: then (p, q, x.apex) and
    // (q, p, y.apex) are the two outward triangles.
    Index p = x.edge[0], q = x.edge[1];
    const Triangle& t = tri[x.face];
    for (int k = 0; k < 3; ++k)
      if (t[k] == q && t[(k + 1) % 3] == p) std::swap(p, q);
    const Eigen::Vector3d &pp = mesh.Point(p), &pq = mesh.Point(q);
    const Eigen::Vector3d &pa = mesh.Point(x.apex), &pb = mesh.Point(y.apex);
    // Exactly coplanar and not folded back (a fold below pi / 2), or folded
    // within the tolerance.
    const bool join = Orient3d(pp, pq, pa, pb) == 0 ? WithinFoldSine(pp, pq, pa, pb, 1.0)
                                                     : WithinFoldSine(pp, pq, pa, pb, sine);
    if (join) parent[Find(parent, x.face)] = Find(parent, y.face);
  }

  facet_of_.assign(nb, -1);
  std::vector<int> root_facet(nb, -1);
  for (Index b = 0; b < nb; ++b) {
    const int r = Find(parent, b);
    if (root_facet[r] < 0) {
      root_facet[r] = static_cast<int>(facets_.size());
      facets_.emplace_back();
    }
    facet_of_[b] = root_facet[r];
  }
  // Fitted planes: the area-weighted normal through the mean vertex.
  std::vector<Eigen::Vector3d> lo(facets_.size(), Eigen::Vector3d::Constant(INFINITY));
  std::vector<Eigen::Vector3d> hi(facets_.size(), Eigen::Vector3d::Constant(-INFINITY));
  for (Index b = 0; b < nb; ++b) {
    Facet& facet = facets_[facet_of_[b]];
    const Eigen::Vector3d &x0 = mesh.Point(tri[b][0]), &x1 = mesh.Point(tri[b][1]), &x2 = mesh.Point(tri[b][2]);
    const Eigen::Vector3d n = (x1 - x0).cross(x2 - x0);
    facet.normal += n;
    facet.area += 0.5 * n.norm();
    ++facet.faces;
  }
  // Each vertex counts once per facet it lies on.
  std::vector<std::vector<Index>> vertices(facets_.size());
  for (Index b = 0; b < nb; ++b) {
    const int k = facet_of_[b];
    for (Index v : tri[b]) vertices[k].push_back(v);
  }
  for (std::size_t k = 0; k < facets_.size(); ++k) {
    std::vector<Index>& vs = vertices[k];
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    Facet& facet = facets_[k];
    const double norm = facet.normal.norm();
    if (norm > 0.0) facet.normal /= norm;
    for (Index v : vs) {
      facet.origin += mesh.Point(v);
      lo[k] = lo[k].cwiseMin(mesh.Point(v));
      hi[k] = hi[k].cwiseMax(mesh.Point(v));
    }
    facet.origin /= static_cast<double>(vs.size());
    double deviation = 0.0;
    for (Index v : vs) deviation = std::max(deviation, std::abs(facet.normal.dot(mesh.Point(v) - facet.origin)));
    const double diameter = (hi[k] - lo[k]).norm();
    facet.deviation = deviation;
    facet.flatness = diameter > 0.0 ? deviation / diameter : 0.0;
    // Rounding of the fit itself is a few units in the last place of the
    // coordinates, which can exceed a tolerance of zero.
    const double rounding = 16.0 * 0x1p-52 * std::max(lo[k].cwiseAbs().maxCoeff(), hi[k].cwiseAbs().maxCoeff());
    facet.planar = norm > 0.0 && deviation <= tolerance * diameter + rounding;
  }
}

double BoundaryFacets::NoiseVolume() const {
  double v = 0.0;
  for (const Facet& f : facets_)
    if (f.planar) v += f.area * f.deviation;
  return v;
}

int BoundaryFacets::NumPlanar() const {
  int n = 0;
  for (const Facet& f : facets_) n += f.planar;
  return n;
}

}  // namespace tetopt
