#include "mesh/reconnect/edge_removal.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/core/near_coplanar.h"
#include "mesh/core/predicates.h"
#include "mesh/reconnect/ring_triangulation.h"

namespace tetopt {
namespace {

constexpr double kForbidden = -std::numeric_limits<double>::infinity();

// The vertex of v that is none of x, y, z.
Index OtherVertex(const Tet& v, Index x, Index y, Index z) {
  for (const Index w : v) {
    if (w != x && w != y && w != z) return w;
  }
  return kNoIndex;
}

// The tets around edge (a, b) in rotation order and the ring of their other
// vertices: tet i holds ring[i] and ring[i + 1] (mod n when closed).
struct EdgeRing {
  int num_tets = 0;
  int num_vertices = 0;
  bool closed = false;
  std::array<Index, kMaxRing> tets{};
  std::array<Index, kMaxRing + 1> vertices{};
};

// Walks from tet `from`, whose other vertices are `back` and `front`, across
// the face opposite `back`, appending tets and vertices. Returns false if the
// ring gets too long; stops at the boundary or when it closes.
bool Walk(const TetMesh& mesh, Index a, Index b, Index from, Index back, Index front,
          std::array<Index, kMaxRing + 1>& tets, std::array<Index, kMaxRing + 2>& verts, int& nt, int& nv,
          bool& closed, Index start_vertex) {
  Index cur = from;
  while (true) {
    const int f = CornerOf(mesh.TetVertices(cur), back);
    if (mesh.IsBoundaryFace(cur, f)) return true;
    const Index next = FaceTet(mesh.Neighbor(cur, f));
    const Index z = OtherVertex(mesh.TetVertices(next), a, b, front);
    if (z == start_vertex) {
      if (nt >= kMaxRing) return false;
      tets[nt++] = next;
      closed = true;
      return true;
    }
    if (nt >= kMaxRing || nv >= kMaxRing + 1) return false;
    tets[nt++] = next;
    verts[nv++] = z;
    cur = next;
    back = front;
    front = z;
  }
}

bool GatherRing(const TetMesh& mesh, Index t, Index a, Index b, EdgeRing* ring) {
  const Tet& v = mesh.TetVertices(t);
  Index c = kNoIndex, d = kNoIndex;
  for (const Index w : v) {
    if (w == a || w == b) continue;
    (c == kNoIndex ? c : d) = w;
  }
  std::array<Index, kMaxRing + 1> fwd_tets;
  std::array<Index, kMaxRing + 2> fwd_verts;
  int nt = 0, nv = 0;
  bool closed = false;
  fwd_tets[nt++] = t;
  fwd_verts[nv++] = c;
  fwd_verts[nv++] = d;
  if (!Walk(mesh, a, b, t, c, d, fwd_tets, fwd_verts, nt, nv, closed, c)) return false;
  if (closed) {
    ring->closed = true;
    ring->num_tets = nt;
    ring->num_vertices = nv;
    if (nt > kMaxRing) return false;
    std::copy_n(fwd_tets.begin(), nt, ring->tets.begin());
    std::copy_n(fwd_verts.begin(), nv, ring->vertices.begin());
    return true;
  }
  // Open: walk the other way from t (across the face opposite d).
  std::array<Index, kMaxRing + 1> back_tets;
  std::array<Index, kMaxRing + 2> back_verts;
  int bt = 0, bv = 0;
  bool unused = false;
  if (!Walk(mesh, a, b, t, d, c, back_tets, back_verts, bt, bv, unused, kNoIndex)) return false;
  if (nt + bt > kMaxRing - 1) return false;  // the polygon has num_tets + 1 vertices
  ring->closed = false;
  ring->num_tets = 0;
  ring->num_vertices = 0;
  for (int i = bt - 1; i >= 0; --i) {
    ring->tets[ring->num_tets++] = back_tets[i];
    ring->vertices[ring->num_vertices++] = back_verts[i];
  }
  for (int i = 0; i < nt; ++i) ring->tets[ring->num_tets++] = fwd_tets[i];
  for (int i = 0; i < nv; ++i) ring->vertices[ring->num_vertices++] = fwd_verts[i];
  return true;
}

double SignedVolume(const TetMesh& mesh, const Tet& v) {
  const Eigen::Vector3d& a = mesh.Point(v[0]);
  return (mesh.Point(v[1]) - a).cross(mesh.Point(v[2]) - a).dot(mesh.Point(v[3]) - a) / 6.0;
}

}  // namespace

ReconnectResult PlanEdgeRemoval(const TetMesh& mesh, const SwapContext& context, const ReconnectRules& rules,
                                Index t, Index a, Index b, Reconnection* plan) {
  EdgeRing ring;
  if (!GatherRing(mesh, t, a, b, &ring)) return ReconnectResult::kNotApplicable;
  const int n = ring.num_vertices;
  if (n < 3 || (!ring.closed && ring.num_tets < 2)) return ReconnectResult::kNotApplicable;

  const ConstrainedFaces& constraints = context.constraints();
  const int region = mesh.Region(ring.tets[0]);
  double old_min = std::numeric_limits<double>::infinity();
  double worst_locked = std::numeric_limits<double>::infinity();
  for (int i = 0; i < ring.num_tets; ++i) {
    const Index ti = ring.tets[i];
    if (mesh.Region(ti) != region) return ReconnectResult::kConstrained;
    const double q = TetQualityOf(mesh, rules.quality, ti);
    old_min = std::min(old_min, q);
    if (context.IsLocked(mesh.TetVertices(ti))) worst_locked = std::min(worst_locked, q);
    // The face (a, b, ring[i + 1]) between tet i and tet i + 1 disappears.
    if (ring.closed || i + 1 < ring.num_tets) {
      const int f = CornerOf(mesh.TetVertices(ti), ring.vertices[i]);
      if (constraints.IsConstrained(mesh, ti, f)) return ReconnectResult::kConstrained;
    }
  }

  Index ea = a, eb = b;  // (ea, eb, ring[0], ring[1]) positive
  if (Orient3d(mesh.Point(a), mesh.Point(b), mesh.Point(ring.vertices[0]), mesh.Point(ring.vertices[1])) < 0)
    std::swap(ea, eb);

  plan->boundary = !ring.closed;
  plan->boundary_tag = 0;
  plan->volume_change = 0.0;
  bool exactly_flat = true;
  if (!ring.closed) {
    if (rules.freeze_boundary) return ReconnectResult::kConstrained;
    const Index first = ring.tets[0], last = ring.tets[ring.num_tets - 1];
    const int f0 = CornerOf(mesh.TetVertices(first), ring.vertices[1]);
    const int f1 = CornerOf(mesh.TetVertices(last), ring.vertices[n - 2]);
    if (!mesh.IsBoundaryFace(first, f0) || !mesh.IsBoundaryFace(last, f1)) return ReconnectResult::kNotApplicable;
    const Index b0 = mesh.BoundaryIndex(first, f0), b1 = mesh.BoundaryIndex(last, f1);
    if (mesh.Boundary(b0).tag != mesh.Boundary(b1).tag) return ReconnectResult::kConstrained;
    const Eigen::Vector3d& r0 = mesh.Point(ring.vertices[0]);
    const Eigen::Vector3d& rm = mesh.Point(ring.vertices[n - 1]);
    exactly_flat = Orient3d(mesh.Point(a), mesh.Point(b), r0, rm) == 0;
    if (!exactly_flat) {
      const BoundaryFacets& facets = context.facets();
      const int k = facets.FacetOf(b0);
      if (k != facets.FacetOf(b1) || !facets.IsPlanar(k) ||
          !WithinFold(r0, rm, mesh.Point(a), mesh.Point(b), context.rules().tolerance))
        return ReconnectResult::kConstrained;
    }
    plan->boundary_tag = mesh.Boundary(b0).tag;
  }

  const double locked_limit = std::min(rules.locked_floor, worst_locked);
  bool locked_rejected = false;
  const auto& r = ring.vertices;
  // A triangle no better than the ring's worst tet cannot be part of an
  // improving triangulation: its second tet need not be scored.
  const double prune = rules.require_improvement ? old_min : -std::numeric_limits<double>::infinity();
  const RingTriangulation best = BestRingTriangulation(n, [&](int i, int j, int k) {
    const double q1 = NewTetScore(mesh, context, rules, {ea, r[i], r[j], r[k]}, locked_limit, &locked_rejected);
    if (!(q1 > prune)) return q1;
    return std::min(q1, NewTetScore(mesh, context, rules, {eb, r[i], r[k], r[j]}, locked_limit, &locked_rejected));
  });
  if (best.min_score == kForbidden)
    return locked_rejected ? ReconnectResult::kLockedSliver : ReconnectResult::kWouldInvert;
  if (rules.require_improvement && !(best.min_score > old_min + rules.relative_margin * std::abs(old_min)))
    return ReconnectResult::kNoImprovement;

  plan->kind = ReconnectKind::kEdgeRemoval;
  plan->region = region;
  plan->old_min = old_min;
  plan->new_min = best.min_score;
  plan->size = ring.closed ? n : ring.num_tets;
  plan->num_old = ring.num_tets;
  std::copy_n(ring.tets.begin(), ring.num_tets, plan->old_tets.begin());
  plan->num_new = 0;
  for (int s = 0; s < best.num_triangles; ++s) {
    const RingTriangle& tri = best.triangles[s];
    plan->new_tets[plan->num_new++] = {ea, r[tri.i], r[tri.j], r[tri.k]};
    plan->new_tets[plan->num_new++] = {eb, r[tri.i], r[tri.k], r[tri.j]};
  }
  if (!exactly_flat) {
    double change = 0.0;
    for (int i = 0; i < plan->num_new; ++i) change += SignedVolume(mesh, plan->new_tets[i]);
    for (int i = 0; i < plan->num_old; ++i) change -= mesh.TetVolume(plan->old_tets[i]);
    if (!context.WithinBudget(change)) return ReconnectResult::kVolumeBudget;
    plan->volume_change = change;
  }
  return ReconnectResult::kApplied;
}

}  // namespace tetopt
