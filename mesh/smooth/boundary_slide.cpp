#include "mesh/smooth/boundary_slide.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <tuple>

#include "mesh/core/enum_names.h"
#include "mesh/core/near_coplanar.h"

namespace tetopt {

const char* ToString(SlideKind kind) {
  switch (kind) {
    case SlideKind::kInterior: return "interior";
    case SlideKind::kFacet: return "facet";
    case SlideKind::kSegment: return "segment";
    case SlideKind::kFixed: return "fixed";
  }
  return "unknown";
}

bool FromString(std::string_view name, SlideKind* kind) {
  return FromStringAmong(name, {SlideKind::kInterior, SlideKind::kFacet, SlideKind::kSegment, SlideKind::kFixed},
                         kind);
}

SlideConstraints SlideConstraints::Build(const TetMesh& mesh, const BoundaryFacets& facets, double tolerance) {
  const Index n = mesh.NumVertices();
  // Vertices of interfaces and region boundaries never slide.
  std::vector<char> hard(n, 0);
  for (const TaggedTriangle& t : mesh.Interfaces())
    for (const Index v : t.v) hard[v] = 1;
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
    if (!mesh.IsLive(t)) continue;
    for (int f = 0; f < 4; ++f) {
      if (mesh.IsBoundaryFace(t, f)) continue;
      if (mesh.Region(FaceTet(mesh.Neighbor(t, f))) == mesh.Region(t)) continue;
      for (const Index v : mesh.FaceVertices(t, f)) hard[v] = 1;
    }
  }
  std::vector<BoundaryPolygon> polygons(mesh.NumBoundaryFaces());
  for (Index b = 0; b < mesh.NumBoundaryFaces(); ++b) {
    const FaceRef f = mesh.Boundary(b).face;
    const Triangle tri = mesh.FaceVertices(FaceTet(f), FaceCorner(f));
    polygons[b] = {{tri[0], tri[1], tri[2], kNoIndex}, 3, facets.FacetOf(b)};
  }
  std::vector<FacetPlane> planes(facets.NumFacets());
  for (int k = 0; k < facets.NumFacets(); ++k) planes[k] = {facets.Normal(k), facets.IsPlanar(k)};
  return Classify(mesh.Points(), mesh.BoundaryVertexFlags(), hard, polygons, planes, tolerance);
}

SlideConstraints SlideConstraints::Classify(std::span<const Eigen::Vector3d> points, std::span<const char> boundary,
                                            std::span<const char> hard, std::span<const BoundaryPolygon> polygons,
                                            std::span<const FacetPlane> facets, double tolerance) {
  const Index n = static_cast<Index>(points.size());
  SlideConstraints c;
  c.kind.assign(n, SlideKind::kInterior);
  c.direction.assign(n, Eigen::Vector3d::Zero());

  // The facets around each vertex (two at most are told apart), and the
  // boundary edges, each with the facet of one of its polygons.
  std::vector<std::array<int, 2>> around(n, {-1, -1});
  std::vector<char> many(n, 0);
  std::vector<std::tuple<Index, Index, int>> edges;
  edges.reserve(4 * polygons.size());
  for (const BoundaryPolygon& poly : polygons) {
    const int k = poly.facet;
    for (int i = 0; i < poly.size; ++i) {
      const Index v = poly.v[i];
      auto& a = around[v];
      if (a[0] == -1 || a[0] == k) a[0] = k;
      else if (a[1] == -1 || a[1] == k) a[1] = k;
      else many[v] = 1;
      const Index w = poly.v[(i + 1) % poly.size];
      edges.emplace_back(std::min(v, w), std::max(v, w), k);
    }
  }
  // Crease edges: boundary edges whose two polygons lie in different facets.
  std::sort(edges.begin(), edges.end());
  std::vector<int> creases(n, 0);
  std::vector<std::array<Index, 2>> ends(n, {kNoIndex, kNoIndex});
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const auto& [u, w, k] = edges[i];
    const auto& [u2, w2, k2] = edges[i + 1];
    if (u != u2 || w != w2) continue;
    if (k != k2) {
      for (const auto& [x, y] : {std::pair{u, w}, std::pair{w, u}}) {
        if (creases[x] < 2) ends[x][creases[x]] = y;
        ++creases[x];
      }
    }
    ++i;
  }

  for (Index v = 0; v < n; ++v) {
    if (!boundary[v]) continue;
    c.kind[v] = SlideKind::kFixed;
    const auto& a = around[v];
    if (hard[v] || many[v] || a[0] == -1) continue;
    if (a[1] == -1) {
      if (facets[a[0]].planar) {
        c.kind[v] = SlideKind::kFacet;
        c.direction[v] = facets[a[0]].normal;
      }
      continue;
    }
    if (!facets[a[0]].planar || !facets[a[1]].planar || creases[v] != 2) continue;
    const Eigen::Vector3d in = points[v] - points[ends[v][0]];
    const Eigen::Vector3d out = points[ends[v][1]] - points[v];
    const double angle = std::atan2(in.cross(out).norm(), in.dot(out));
    if (!(angle <= tolerance)) continue;
    // The crease's direction, from the facets: the same for every vertex
    // of the segment and in every round, whatever the neighbours' rounding.
    const Eigen::Vector3d crease = facets[a[0]].normal.cross(facets[a[1]].normal);
    if (!(crease.norm() > 0.1)) continue;  // nearly parallel facets: no well-defined line
    c.kind[v] = SlideKind::kSegment;
    c.direction[v] = crease.normalized();
  }
  return c;
}

BoundarySlider::BoundarySlider(const SmoothOptions& options, TetMesh& mesh, const SmoothTopology& topology,
                               const SlideConstraints& constraints, double volume_budget, double volume_change)
    : spec_(options.spec),
      orient_{options.flat_tolerance},
      band_(options.angle_band),
      mesh_(mesh),
      topology_(topology),
      constraints_(constraints),
      volume_budget_(volume_budget),
      volume_change_(volume_change),
      plane_solver_(options.solver),
      line_solver_(options.solver) {}

MoveResult BoundarySlider::Move(Index v) {
  const MoveResult result = SlideVertex<TetElement>(
      v, constraints_, topology_, mesh_, gather_, spec_.criterion, orient_, [&](const auto& patch, const auto& basis) {
        if constexpr (std::decay_t<decltype(basis)>::ColsAtCompileTime == 1) {
          return Slide<1>(v, patch, basis, line_solver_);
        } else {
          return Slide<2>(v, patch, basis, plane_solver_);
        }
      });
  ++counters_.results[static_cast<int>(result)];
  return result;
}

template <int K>
MoveResult BoundarySlider::Slide(Index v, const SmoothPatch& patch, const Eigen::Matrix<double, 3, K>& basis,
                                 minimax::Solver<minimax::AffineSubspace<SmoothPatch, K>>& solver) {
  const Eigen::Vector3d origin = mesh_.Point(v);
  Eigen::Vector3d x;
  const MoveResult solved = SolveSlide(patch, origin, basis, solver, scratch_, counters_, &x);
  if (solved != MoveResult::kApplied) return solved;
  if (band_.enabled && !TetElement::KeepsAngleBand(patch, origin, x, band_)) return MoveResult::kOutsideBand;
  // The facet is a plane only up to the input's rounding: moving along it
  // changes the domain's volume by about that much.
  double change = 0.0;
  for (const quality::OppositeFace& f : patch.faces()) {
    change += ((f[0] - x).cross(f[1] - x).dot(f[2] - x) - (f[0] - origin).cross(f[1] - origin).dot(f[2] - origin)) / 6.0;
  }
  if (!(std::abs(volume_change_ + change) <= volume_budget_)) return MoveResult::kConstrained;
  mesh_.SetPoint(v, x);
  volume_change_ += change;
  last_change_ = change;
  return MoveResult::kApplied;
}

}  // namespace tetopt
