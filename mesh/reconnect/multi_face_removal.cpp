#include "mesh/reconnect/multi_face_removal.h"

#include <algorithm>
#include <cmath>
#include <limits>


namespace tetopt {
namespace {

constexpr double kForbidden = -std::numeric_limits<double>::infinity();

// A sandwiched face (u, v, w), ordered so that (a, u, v, w) is positive,
// with its two tets. Edge e is (verts[e], verts[(e + 1) % 3]).
struct SandwichFace {
  Triangle verts{};
  Index ta = kNoIndex, tb = kNoIndex;
  int parent = -1;       // index of the parent face, -1 for the root
  int parent_edge = -1;  // this face's edge shared with the parent
  std::array<int, 3> child{-1, -1, -1};
  std::array<double, 3> edge_score{};  // quality of the new tet on edge e if it bounds the selection
  std::array<bool, 3> take{};          // the child on edge e is in the selection
  double value = 0.0;
};

// The face of tet `t` opposite vertex x, as a sandwiched-face triangle.
Triangle FaceOpposite(const TetMesh& mesh, Index t, Index x) {
  return mesh.FaceVertices(t, CornerOf(mesh.TetVertices(t), x));
}

}  // namespace

ReconnectResult PlanMultiFaceRemoval(const TetMesh& mesh, const SwapContext& context,
                                     const ReconnectRules& rules, Index t, int f, Reconnection* plan) {
  if (mesh.IsBoundaryFace(t, f)) return ReconnectResult::kNotApplicable;
  const ConstrainedFaces& constraints = context.constraints();
  if (constraints.IsConstrained(mesh, t, f)) return ReconnectResult::kConstrained;
  const FaceRef nb = mesh.Neighbor(t, f);
  const Index t2 = FaceTet(nb);
  const Index a = mesh.TetVertices(t)[f];
  const Index b = mesh.TetVertices(t2)[FaceCorner(nb)];
  const int region = mesh.Region(t);
  if (mesh.Region(t2) != region) return ReconnectResult::kConstrained;

  std::array<SandwichFace, kMaxSandwich> faces;
  int n = 0;
  faces[n++] = {mesh.FaceVertices(t, f), t, t2};

  // Grow the tree breadth first.
  for (int i = 0; i < n; ++i) {
    for (int e = 0; e < 3; ++e) {
      SandwichFace& face = faces[i];
      if (e == face.parent_edge || n >= kMaxSandwich) continue;
      const Index u = face.verts[e], v = face.verts[(e + 1) % 3], w = face.verts[(e + 2) % 3];
      const int fa = CornerOf(mesh.TetVertices(face.ta), w);
      const int fb = CornerOf(mesh.TetVertices(face.tb), w);
      if (mesh.IsBoundaryFace(face.ta, fa) || mesh.IsBoundaryFace(face.tb, fb)) continue;
      const Index na = FaceTet(mesh.Neighbor(face.ta, fa));
      const Index nbt = FaceTet(mesh.Neighbor(face.tb, fb));
      const Tet& va = mesh.TetVertices(na);
      Index x = kNoIndex;
      for (const Index y : va) {
        if (y != a && y != u && y != v) x = y;
      }
      if (x == b || CornerOf(mesh.TetVertices(nbt), x) < 0) continue;
      // na = (a, u, v, x) and nbt = (b, u, v, x) must share face (u, v, x).
      const int ca = CornerOf(va, a);
      if (mesh.IsBoundaryFace(na, ca) || FaceTet(mesh.Neighbor(na, ca)) != nbt) continue;
      bool seen = false;
      for (int j = 0; j < n && !seen; ++j) seen = faces[j].ta == na;
      if (seen || mesh.Region(na) != region || mesh.Region(nbt) != region) continue;
      if (constraints.IsConstrained(mesh, face.ta, fa) || constraints.IsConstrained(mesh, face.tb, fb) ||
          constraints.IsConstrained(mesh, na, ca))
        continue;
      SandwichFace child;
      child.verts = FaceOpposite(mesh, na, a);
      child.ta = na;
      child.tb = nbt;
      child.parent = i;
      // The child's edge shared with this face holds u and v.
      for (int ce = 0; ce < 3; ++ce) {
        const Index cu = child.verts[ce], cv = child.verts[(ce + 1) % 3];
        if ((cu == u && cv == v) || (cu == v && cv == u)) child.parent_edge = ce;
      }
      faces[i].child[e] = n;
      faces[n++] = child;
    }
  }

  double worst_locked = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    for (const Index ti : {faces[i].ta, faces[i].tb}) {
      if (context.IsLocked(mesh.TetVertices(ti)))
        worst_locked = std::min(worst_locked, TetQualityOf(mesh, rules.quality, ti));
    }
  }
  const double locked_limit = std::min(rules.locked_floor, worst_locked);
  bool locked_rejected = false;
  const auto score = [&](Index u, Index v) {
    return NewTetScore(mesh, context, rules, {a, b, u, v}, locked_limit, &locked_rejected);
  };

  // Children come after their parents: fold values from the leaves up.
  for (int i = n - 1; i >= 0; --i) {
    SandwichFace& face = faces[i];
    face.value = std::numeric_limits<double>::infinity();
    for (int e = 0; e < 3; ++e) {
      if (e == face.parent_edge) continue;
      face.edge_score[e] = score(face.verts[e], face.verts[(e + 1) % 3]);
      double edge_value = face.edge_score[e];
      face.take[e] = false;
      if (face.child[e] >= 0 && faces[face.child[e]].value > edge_value) {
        edge_value = faces[face.child[e]].value;
        face.take[e] = true;
      }
      face.value = std::min(face.value, edge_value);
    }
  }
  if (faces[0].value == kForbidden)
    return locked_rejected ? ReconnectResult::kLockedSliver : ReconnectResult::kWouldInvert;

  // Collect the selection and the ring of its outline.
  std::array<int, kMaxSandwich> selected;
  int k = 0;
  selected[k++] = 0;
  plan->num_old = 0;
  plan->num_new = 0;
  double old_min = std::numeric_limits<double>::infinity();
  std::array<Index, kMaxSandwich + 2> ring;
  int ring_size = 0;
  for (int s = 0; s < k; ++s) {
    const SandwichFace& face = faces[selected[s]];
    plan->old_tets[plan->num_old++] = face.ta;
    plan->old_tets[plan->num_old++] = face.tb;
    old_min = std::min({old_min, TetQualityOf(mesh, rules.quality, face.ta), TetQualityOf(mesh, rules.quality, face.tb)});
    for (int e = 0; e < 3; ++e) {
      if (e == face.parent_edge) continue;
      if (face.take[e]) {
        selected[k++] = face.child[e];
        continue;
      }
      const Index u = face.verts[e], v = face.verts[(e + 1) % 3];
      if (plan->num_new >= kMaxNewTets || ring_size >= kMaxSandwich + 2) return ReconnectResult::kNotApplicable;
      plan->new_tets[plan->num_new++] = {a, b, u, v};
      ring[ring_size++] = u;
    }
  }
  // The outline must be one simple cycle: k + 2 distinct vertices.
  if (ring_size != k + 2) return ReconnectResult::kNotApplicable;
  std::sort(ring.begin(), ring.begin() + ring_size);
  if (std::adjacent_find(ring.begin(), ring.begin() + ring_size) != ring.begin() + ring_size)
    return ReconnectResult::kNotApplicable;
  if (rules.require_improvement && !(faces[0].value > old_min + rules.relative_margin * std::abs(old_min)))
    return ReconnectResult::kNoImprovement;

  plan->kind = ReconnectKind::kMultiFaceRemoval;
  plan->region = region;
  plan->old_min = old_min;
  plan->new_min = faces[0].value;
  plan->size = k;
  plan->volume_change = 0.0;
  plan->boundary = false;
  plan->boundary_tag = 0;
  return ReconnectResult::kApplied;
}

}  // namespace tetopt
