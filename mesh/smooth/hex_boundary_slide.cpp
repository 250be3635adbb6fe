#include "mesh/smooth/hex_boundary_slide.h"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <numeric>
#include <tuple>

namespace tetopt {
namespace {

/// Six times the volume that quad (a, b, c, d), outward, adds to the
/// divergence-theorem sum about the point o: both splits into two
/// triangles, averaged. Any o gives the same sum over a closed boundary;
/// a nearby one keeps the products small (far from the origin the
/// triple products of absolute coordinates cancel catastrophically).
double QuadVolume6(const Eigen::Vector3d& o, const Eigen::Vector3d& a_, const Eigen::Vector3d& b_,
                   const Eigen::Vector3d& c_, const Eigen::Vector3d& d_) {
  const Eigen::Vector3d a = a_ - o, b = b_ - o, c = c_ - o, d = d_ - o;
  return 0.5 * (a.dot(b.cross(c)) + a.dot(c.cross(d)) + b.dot(c.cross(d)) + b.dot(d.cross(a)));
}

Index Find(std::vector<Index>& parent, Index q) {
  while (parent[q] != q) q = parent[q] = parent[parent[q]];
  return q;
}

}  // namespace

SlideConstraints HexSlideConstraints(const HexMesh& mesh, double tolerance, double* noise_volume) {
  const std::vector<TaggedQuad>& quads = mesh.BoundaryQuads();
  const Index nq = static_cast<Index>(quads.size());
  std::vector<Eigen::Vector3d> area(nq);
  for (Index q = 0; q < nq; ++q) {
    const Quad& v = quads[q].v;
    area[q] = 0.5 * (mesh.Point(v[2]) - mesh.Point(v[0])).cross(mesh.Point(v[3]) - mesh.Point(v[1]));
  }
  // Join quads across edges that exactly two boundary quads share.
  std::vector<std::tuple<Index, Index, Index>> edges;
  edges.reserve(4 * static_cast<std::size_t>(nq));
  for (Index q = 0; q < nq; ++q) {
    const Quad& v = quads[q].v;
    for (int i = 0; i < 4; ++i) edges.emplace_back(std::min(v[i], v[(i + 1) % 4]), std::max(v[i], v[(i + 1) % 4]), q);
  }
  std::sort(edges.begin(), edges.end());
  std::vector<Index> parent(nq);
  std::iota(parent.begin(), parent.end(), Index{0});
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && std::get<0>(edges[j]) == std::get<0>(edges[i]) &&
           std::get<1>(edges[j]) == std::get<1>(edges[i]))
      ++j;
    if (j - i == 2) {
      const Index a = std::get<2>(edges[i]), b = std::get<2>(edges[i + 1]);
      const double angle = std::atan2(area[a].cross(area[b]).norm(), area[a].dot(area[b]));
      if (quads[a].tag == quads[b].tag && angle <= tolerance) parent[Find(parent, a)] = Find(parent, b);
    }
    i = j;
  }
  // Number the facets and fit their planes.
  std::vector<int> facet_of(nq, -1), root_facet(nq, -1);
  int facets = 0;
  for (Index q = 0; q < nq; ++q) {
    const Index r = Find(parent, q);
    if (root_facet[r] < 0) root_facet[r] = facets++;
    facet_of[q] = root_facet[r];
  }
  std::vector<Eigen::Vector3d> normal(facets, Eigen::Vector3d::Zero()), origin(facets, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> low(facets, Eigen::Vector3d::Constant(INFINITY)), high(facets, -low[0]);
  std::vector<int> corners(facets, 0);
  for (Index q = 0; q < nq; ++q) {
    const int k = facet_of[q];
    normal[k] += area[q];
    for (const Index v : quads[q].v) {
      origin[k] += mesh.Point(v);
      low[k] = low[k].cwiseMin(mesh.Point(v));
      high[k] = high[k].cwiseMax(mesh.Point(v));
      ++corners[k];
    }
  }
  std::vector<FacetPlane> planes(facets);
  for (int k = 0; k < facets; ++k) {
    origin[k] /= corners[k];
    planes[k].normal = normal[k].normalized();
    planes[k].planar = normal[k].norm() > 0.0;
  }
  std::vector<double> spread(facets, 0.0);
  for (Index q = 0; q < nq; ++q) {
    const int k = facet_of[q];
    const double diameter = (high[k] - low[k]).norm();
    for (const Index v : quads[q].v) {
      const double distance = std::abs((mesh.Point(v) - origin[k]).dot(planes[k].normal));
      spread[k] = std::max(spread[k], distance);
      if (!(distance <= tolerance * diameter)) planes[k].planar = false;
    }
  }
  if (noise_volume != nullptr) {
    *noise_volume = 0.0;
    for (int k = 0; k < facets; ++k) {
      if (planes[k].planar) *noise_volume += normal[k].norm() * spread[k];
    }
  }
  std::vector<BoundaryPolygon> polygons(nq);
  for (Index q = 0; q < nq; ++q) {
    const Quad& v = quads[q].v;
    polygons[q] = {{v[0], v[1], v[2], v[3]}, 4, facet_of[q]};
  }
  // Interfaces and the vertices of hexes of more than one region never slide.
  std::vector<char> hard(mesh.NumVertices(), 0);
  for (const TaggedQuad& q : mesh.Interfaces())
    for (const Index v : q.v) hard[v] = 1;
  for (Index v = 0; v < mesh.NumVertices(); ++v) {
    const auto hexes = mesh.Incidence().Of(v);
    for (const Index h : hexes) hard[v] |= static_cast<char>(mesh.Region(h) != mesh.Region(hexes.front()));
  }
  return SlideConstraints::Classify(mesh.Points(), mesh.BoundaryVertexFlags(), hard, polygons, planes, tolerance);
}

double HexDomainVolume(const HexMesh& mesh) {
  if (mesh.NumVertices() == 0) return 0.0;
  Eigen::Vector3d low = mesh.Point(0), high = mesh.Point(0);
  for (const Eigen::Vector3d& p : mesh.Points()) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  const Eigen::Vector3d centre = 0.5 * (low + high);
  double volume6 = 0.0;
  for (const TaggedQuad& q : mesh.BoundaryQuads())
    volume6 += QuadVolume6(centre, mesh.Point(q.v[0]), mesh.Point(q.v[1]), mesh.Point(q.v[2]), mesh.Point(q.v[3]));
  return volume6 / 6.0;
}

HexBoundarySlider::HexBoundarySlider(const HexSmoothOptions& options, HexMesh& mesh, const SmoothTopology& topology,
                                     const SlideConstraints& constraints, double volume_budget)
    : spec_(options.spec),
      orient_{options.flat_tolerance},
      mesh_(mesh),
      topology_(topology),
      constraints_(constraints),
      volume_budget_(volume_budget),
      plane_solver_(options.solver),
      line_solver_(options.solver) {
  const std::vector<TaggedQuad>& quads = mesh.BoundaryQuads();
  quad_offsets_.assign(mesh.NumVertices() + 1, 0);
  for (const TaggedQuad& q : quads)
    for (const Index v : q.v) ++quad_offsets_[v + 1];
  std::partial_sum(quad_offsets_.begin(), quad_offsets_.end(), quad_offsets_.begin());
  quads_at_.resize(quad_offsets_.back());
  std::vector<Index> fill(quad_offsets_.begin(), quad_offsets_.end() - 1);
  for (Index k = 0; k < static_cast<Index>(quads.size()); ++k)
    for (const Index v : quads[k].v) quads_at_[fill[v]++] = k;
}

double HexBoundarySlider::VolumeChange(Index v, const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  double change6 = 0.0;
  for (Index k = quad_offsets_[v]; k < quad_offsets_[v + 1]; ++k) {
    const Quad& q = mesh_.BoundaryQuads()[quads_at_[k]].v;
    Eigen::Vector3d p[4], r[4];
    for (int i = 0; i < 4; ++i) {
      p[i] = q[i] == v ? to : mesh_.Point(q[i]);
      r[i] = q[i] == v ? from : mesh_.Point(q[i]);
    }
    change6 += QuadVolume6(from, p[0], p[1], p[2], p[3]) - QuadVolume6(from, r[0], r[1], r[2], r[3]);
  }
  return change6 / 6.0;
}

MoveResult HexBoundarySlider::Move(Index v) {
  const MoveResult result = SlideVertex<HexElement>(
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
MoveResult HexBoundarySlider::Slide(Index v, const Patch& patch, const Eigen::Matrix<double, 3, K>& basis,
                                    minimax::Solver<minimax::AffineSubspace<Patch, K>>& solver) {
  const Eigen::Vector3d origin = mesh_.Point(v);
  Eigen::Vector3d x;
  const MoveResult solved = SolveSlide(patch, origin, basis, solver, scratch_, counters_, &x);
  if (solved != MoveResult::kApplied) return solved;
  const double change = VolumeChange(v, origin, x);
  if (!(std::abs(volume_change_ + change) <= volume_budget_)) return MoveResult::kConstrained;
  mesh_.SetPoint(v, x);
  volume_change_ += change;
  return MoveResult::kApplied;
}

}  // namespace tetopt
