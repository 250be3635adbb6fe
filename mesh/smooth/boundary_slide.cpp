#include "mesh/smooth/boundary_slide.h"

#include <algorithm>
#include <array>
#include <cmath>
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
  SlideConstraints c;
  c.kind.assign(n, SlideKind::kInterior);
  c.direction.assign(n, Eigen::Vector3d::Zero());
  const std::vector<char> boundary = mesh.BoundaryVertexFlags();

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

  // The facets around each vertex (two at most are told apart), and the
  // boundary edges, each with the facet of one of its faces.
  std::vector<std::array<int, 2>> around(n, {-1, -1});
  std::vector<char> many(n, 0);
  std::vector<std::tuple<Index, Index, int>> edges;
  edges.reserve(3 * static_cast<std::size_t>(mesh.NumBoundaryFaces()));
  for (Index b = 0; b < mesh.NumBoundaryFaces(); ++b) {
    const int k = facets.FacetOf(b);
    const FaceRef f = mesh.Boundary(b).face;
    const Triangle tri = mesh.FaceVertices(FaceTet(f), FaceCorner(f));
    for (int i = 0; i < 3; ++i) {
      const Index v = tri[i];
      auto& a = around[v];
      if (a[0] == -1 || a[0] == k) a[0] = k;
      else if (a[1] == -1 || a[1] == k) a[1] = k;
      else many[v] = 1;
      const Index w = tri[(i + 1) % 3];
      edges.emplace_back(std::min(v, w), std::max(v, w), k);
    }
  }
  // Crease edges: boundary edges whose two faces lie in different facets.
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
      if (facets.IsPlanar(a[0])) {
        c.kind[v] = SlideKind::kFacet;
        c.direction[v] = facets.Normal(a[0]);
      }
      continue;
    }
    if (!facets.IsPlanar(a[0]) || !facets.IsPlanar(a[1]) || creases[v] != 2) continue;
    const Eigen::Vector3d in = mesh.Point(v) - mesh.Point(ends[v][0]);
    const Eigen::Vector3d out = mesh.Point(ends[v][1]) - mesh.Point(v);
    const double angle = std::atan2(in.cross(out).norm(), in.dot(out));
    if (!(angle <= tolerance)) continue;
    // The crease's direction, from the facets: the same for every vertex
    // of the segment and in every round, whatever the neighbours' rounding.
    const Eigen::Vector3d crease = facets.Normal(a[0]).cross(facets.Normal(a[1]));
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
  MoveResult result = MoveResult::kConstrained;
  if (constraints_.IsSlidable(v) && topology_.incidence.offsets[v + 1] > topology_.incidence.offsets[v]) {
    const auto cells = TetElement::Gather(gather_, mesh_, topology_.incidence, v);
    SmoothPatch patch = TetElement::MakePatch(gather_, cells, spec_.criterion, orient_);
    // As for interior vertices: the flatness margin only if v's tets meet it now.
    if (orient_.tolerance != 0.0 && !patch.IsFeasible(mesh_.Point(v)))
      patch = TetElement::MakePatch(gather_, cells, spec_.criterion, SmoothOrient{0.0});
    const Eigen::Vector3d& d = constraints_.direction[v];
    if (constraints_.kind[v] == SlideKind::kSegment) {
      result = Slide<1>(v, patch, d, line_solver_);
    } else {
      // Two unit vectors spanning the facet's plane.
      const Eigen::Vector3d helper =
          std::abs(d.x()) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
      Eigen::Matrix<double, 3, 2> basis;
      basis.col(0) = d.cross(helper).normalized();
      basis.col(1) = d.cross(basis.col(0)).normalized();
      result = Slide<2>(v, patch, basis, plane_solver_);
    }
  }
  ++counters_.results[static_cast<int>(result)];
  return result;
}

template <int K>
MoveResult BoundarySlider::Slide(Index v, const SmoothPatch& patch, const Eigen::Matrix<double, 3, K>& basis,
                                 minimax::Solver<minimax::AffineSubspace<SmoothPatch, K>>& solver) {
  const Eigen::Vector3d origin = mesh_.Point(v);
  const minimax::AffineSubspace<SmoothPatch, K> subspace(patch, origin, basis, scratch_);
  Eigen::Matrix<double, K, 1> u = Eigen::Matrix<double, K, 1>::Zero();
  const minimax::Summary s = solver.Solve(subspace, u);
  ++counters_.terminations[static_cast<int>(s.termination)];
  counters_.solver_iterations += s.iterations;
  counters_.function_evaluations += s.function_evaluations;
  counters_.gradient_evaluations += s.gradient_evaluations;
  const Eigen::Vector3d x = subspace.Point(u);
  if (!x.allFinite()) return MoveResult::kNotFinite;
  if (x == origin) return MoveResult::kNoImprovement;
  if (!patch.IsFeasible(x)) return MoveResult::kWouldInvert;
  if (!std::isfinite(s.final_value)) return MoveResult::kNotFinite;
  if (!(s.final_value > s.initial_value)) return MoveResult::kNoImprovement;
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
