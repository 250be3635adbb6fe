#include "mesh/swap/flip.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "mesh/core/near_coplanar.h"
#include "quality/tet_dihedral.h"

namespace tetopt {
namespace {

// Removing a face between two old tets is allowed only between tets of one
// region and never for an interface triangle.
bool RemovesConstrainedFace(const TetMesh& mesh, const ConstrainedFaces& constraints,
                            const FaceConfig& c) {
  if (constraints.None()) return false;
  const auto first = c.old_tets.begin(), last = c.old_tets.begin() + c.num_old;
  for (auto it = first; it != last; ++it) {
    for (int k = 0; k < 4; ++k) {
      if (mesh.IsBoundaryFace(*it, k)) continue;
      const Index other = FaceTet(mesh.Neighbor(*it, k));
      if (other > *it && std::find(first, last, other) != last && constraints.IsConstrained(mesh, *it, k))
        return true;
    }
  }
  return false;
}

int CornerOf(const Tet& v, Index x) {
  return v[0] == x ? 0 : v[1] == x ? 1 : v[2] == x ? 2 : 3;
}

// Where one new tet (a, x, y, b) takes its two outer faces from: the old
// tets holding {a, x, y} and {x, y, b}, and the vertex z opposite that face
// in both (the face vertex, or s, that is not x or y).
struct OuterSource {
  Index tet_a, tet_b, z;
};

void LinkOuter(TetMesh& mesh, Index t, int f, std::int32_t adjacent) {
  if (adjacent >= 0) {
    mesh.Link(t, f, FaceTet(adjacent), FaceCorner(adjacent));
  } else {
    mesh.SetBoundaryFace(t, f, -1 - adjacent);
  }
}

}  // namespace

void ApplyFlip(TetMesh& mesh, const FaceConfig& c, int region, Index* new_ids) {
  // Every new tet is (a, x, y, b) (face_config.cpp): its face opposite b
  // (corner 3) is {a, x, y} and its face opposite a (corner 0) is
  // {x, y, b}, both on the cavity's surface; the faces opposite x and y
  // (corners 1 and 2) contain the edge ab and pair up around it.
  const int n = c.num_new;
  std::array<OuterSource, 4> source;
  if (c.kind == FaceConfigKind::kConvex) {
    for (int i = 0; i < 3; ++i) source[i] = {c.old_tets[0], c.old_tets[1], c.face[(i + 2) % 3]};
  } else {
    const Index p = c.face[c.edge], q = c.face[(c.edge + 1) % 3];
    source[0] = {c.old_tets[0], c.old_tets[1], p};  // (a, q, r, b)
    source[1] = {c.old_tets[0], c.old_tets[1], q};  // (a, r, p, b)
    if (c.kind == FaceConfigKind::kBackedQuad) {
      source[2] = {c.old_tets[2], c.old_tets[3], p};  // (a, s, q, b)
      source[3] = {c.old_tets[2], c.old_tets[3], q};  // (a, p, s, b)
    }
  }
  std::array<std::int32_t, 4> outer_a, outer_b;
  for (int i = 0; i < n; ++i) {
    const OuterSource& o = source[i];
    outer_a[i] = mesh.Adjacent(o.tet_a, CornerOf(mesh.TetVertices(o.tet_a), o.z));
    outer_b[i] = mesh.Adjacent(o.tet_b, CornerOf(mesh.TetVertices(o.tet_b), o.z));
  }
  // 3-2: the third tet w = {a, b, p, q} holds the faces {a, b, p} (opposite q)
  // and {a, b, q} (opposite p) that close the two new tets' sides.
  std::int32_t side_p = 0, side_q = 0;
  if (c.kind == FaceConfigKind::kReflexEdge) {
    const Tet& w = mesh.TetVertices(c.old_tets[2]);
    side_q = mesh.Adjacent(c.old_tets[2], CornerOf(w, c.face[c.edge]));
    side_p = mesh.Adjacent(c.old_tets[2], CornerOf(w, c.face[(c.edge + 1) % 3]));
  }

  // The same slot order as ReplaceTets: remove in order, create in order.
  for (int i = 0; i < c.num_old; ++i) mesh.RemoveTet(c.old_tets[i]);
  std::array<Index, 4> ids;
  for (int i = 0; i < n; ++i) ids[i] = mesh.NewTet(c.new_tets[i], region);
  for (int i = 0; i < n; ++i) {
    LinkOuter(mesh, ids[i], 3, outer_a[i]);
    LinkOuter(mesh, ids[i], 0, outer_b[i]);
  }
  switch (c.kind) {
    case FaceConfigKind::kConvex:  // (a, f_i, f_i+1, b): corner 1 faces tet i+1's corner 2
      for (int i = 0; i < 3; ++i) mesh.Link(ids[i], 1, ids[(i + 1) % 3], 2);
      break;
    case FaceConfigKind::kReflexEdge:  // {a, r, b} between the two; the sides from w
      mesh.Link(ids[0], 1, ids[1], 2);
      LinkOuter(mesh, ids[0], 2, side_q);
      LinkOuter(mesh, ids[1], 1, side_p);
      break;
    case FaceConfigKind::kBoundaryQuad:  // the sides are the new boundary diagonal's two triangles
      mesh.Link(ids[0], 1, ids[1], 2);
      mesh.SetBoundaryFace(ids[0], 2, c.quad_boundary[0]);
      mesh.SetBoundaryFace(ids[1], 1, c.quad_boundary[1]);
      break;
    default:  // 4-4: the ring (a, q, r, b), (a, r, p, b), (a, p, s, b), (a, s, q, b)
      mesh.Link(ids[0], 1, ids[1], 2);
      mesh.Link(ids[1], 1, ids[3], 2);
      mesh.Link(ids[3], 1, ids[2], 2);
      mesh.Link(ids[2], 1, ids[0], 2);
      break;
  }
  if (new_ids)
    for (int i = 0; i < n; ++i) new_ids[i] = ids[i];
}

namespace {

bool AllNewTetsPositive(const FaceConfig& c) {
  for (int i = 0; i < c.num_new; ++i)
    if (c.new_orientation[i] <= 0) return false;
  return true;
}

// The smallest dihedral sine, computed on the tet moved to the origin and
// scaled to unit size: the sine does not depend on either, and the normals'
// products neither underflow nor overflow at any scale.
double MinSine(const TetMesh& mesh, const Tet& v) {
  const Eigen::Vector3d& o = mesh.Point(v[0]);
  Eigen::Vector3d d[3];
  double size = 0.0;
  for (int k = 0; k < 3; ++k) {
    d[k] = mesh.Point(v[k + 1]) - o;
    size = std::max(size, d[k].cwiseAbs().maxCoeff());
  }
  if (!(size > 0.0 && std::isfinite(size))) return 0.0;
  double sines[6];
  quality::DihedralSines(Eigen::Vector3d::Zero(), d[0] / size, d[1] / size, d[2] / size, sines);
  return *std::min_element(sines, sines + 6);
}

// The locked-sliver rule: a new tet whose four vertices never move stays
// as it is created, so it must be no worse than the worst tet removed, and
// must reach the context's locked floor unless a locked tet removed was
// already below it.
bool CreatesLockedSliver(const TetMesh& mesh, const SwapContext& context, const FaceConfig& c) {
  double limit = -1.0;
  for (int i = 0; i < c.num_new; ++i) {
    const Tet& v = c.new_tets[i];
    if (!context.IsLocked(v)) continue;
    if (limit < 0.0) {
      double worst_old = 2.0, worst_locked = 2.0;
      for (int k = 0; k < c.num_old; ++k) {
        const Tet& old = mesh.TetVertices(c.old_tets[k]);
        const double q = MinSine(mesh, old);
        worst_old = std::min(worst_old, q);
        if (context.IsLocked(old)) worst_locked = std::min(worst_locked, q);
      }
      limit = std::max(worst_old, std::min(context.locked_floor(), worst_locked));
    }
    if (!(MinSine(mesh, v) >= limit)) return true;
  }
  return false;
}

// A near-coplanar boundary quadrilateral may be swapped only inside one
// planar facet, and only if its new diagonal is as flat as the old one
// is allowed to be (a skinny new triangle can fold far more).
bool StaysInPlanarFacet(const TetMesh& mesh, const SwapContext& context, const FaceConfig& c) {
  const BoundaryFacets& facets = context.facets();
  const int k = facets.FacetOf(c.quad_boundary[0]);
  if (k != facets.FacetOf(c.quad_boundary[1]) || !facets.IsPlanar(k)) return false;
  const Index p = c.face[c.edge], q = c.face[(c.edge + 1) % 3];
  return FoldAngle(mesh.Point(c.a), mesh.Point(c.b), mesh.Point(p), mesh.Point(q)) <= context.rules().tolerance;
}

}  // namespace

double FlipVolumeChange(const FaceConfig& c) {
  // The new pair is the old pair less the flat tet (a, p, q, b) when its
  // determinant is positive, plus it when negative.
  return c.kind == FaceConfigKind::kBoundaryQuad && c.near_coplanar ? -c.edge_det / 6.0 : 0.0;
}

FlipResult CheckFlip(const TetMesh& mesh, const SwapContext& context, const FaceConfig& c, bool freeze_boundary) {
  if (c.kind == FaceConfigKind::kBoundaryQuad) {
    if (freeze_boundary || mesh.Boundary(c.quad_boundary[1]).tag != mesh.Boundary(c.quad_boundary[0]).tag)
      return FlipResult::kConstrained;
    if (c.near_coplanar && !StaysInPlanarFacet(mesh, context, c)) return FlipResult::kConstrained;
  }
  // Two old tets share only (t, f), which the caller checks; 3-2 and 4-4 remove more faces.
  if (c.num_old > 2 && RemovesConstrainedFace(mesh, context.constraints(), c)) return FlipResult::kConstrained;
  if (!AllNewTetsPositive(c)) return FlipResult::kWouldInvert;
  for (int i = 0; i < c.num_new; ++i)
    if (!NewTetCertainlyPositive(mesh, c, i)) return FlipResult::kWouldInvert;
  if (CreatesLockedSliver(mesh, context, c)) return FlipResult::kLockedSliver;
  if (!context.WithinBudget(FlipVolumeChange(c))) return FlipResult::kVolumeBudget;
  return FlipResult::kApplied;
}

const char* ToString(FlipKind kind) {
  switch (kind) {
    case FlipKind::k23: return "2-3";
    case FlipKind::k32: return "3-2";
    case FlipKind::k22: return "2-2";
    case FlipKind::k44: return "4-4";
  }
  return "unknown";
}

const char* ToString(FlipResult result) {
  switch (result) {
    case FlipResult::kApplied: return "applied";
    case FlipResult::kNoImprovement: return "no-improvement";
    case FlipResult::kWouldInvert: return "would-invert";
    case FlipResult::kConstrained: return "constrained";
    case FlipResult::kNotSwappable: return "not-swappable";
    case FlipResult::kLockedSliver: return "locked-sliver";
    case FlipResult::kVolumeBudget: return "volume-budget";
  }
  return "unknown";
}

FlipKind FlipKindOf(FaceConfigKind kind) {
  switch (kind) {
    case FaceConfigKind::kReflexEdge: return FlipKind::k32;
    case FaceConfigKind::kBoundaryQuad: return FlipKind::k22;
    case FaceConfigKind::kBackedQuad: return FlipKind::k44;
    default: return FlipKind::k23;
  }
}

FlipOutcome TryFlip(TetMesh& mesh, SwapContext& context, Index t, int f, const FlipOptions& options,
                    std::span<const double> max_dihedral_keys) {
  FlipOutcome out;
  if (mesh.IsBoundaryFace(t, f)) return out;
  if (context.constraints().IsConstrained(mesh, t, f)) {
    out.result = FlipResult::kConstrained;
    return out;
  }
  // A locally Delaunay face keeps its configuration whatever its kind, so
  // the in-sphere criterion looks at the sign before classifying.
  const bool in_sphere = options.criterion == SwapCriterion::kInSphere;
  const int face_in_sphere = in_sphere ? FaceInSphere(mesh, t, f) : 0;
  if (in_sphere && face_in_sphere < 0) {
    out.result = FlipResult::kNoImprovement;
    return out;
  }
  const FaceConfig c = ClassifyFace(mesh, t, f, context.rules().tolerance);
  if (!IsReconfigurable(c.kind)) return out;
  out.kind = FlipKindOf(c.kind);
  out.near_coplanar = c.near_coplanar;
  // The cheap constraint first: most boundary quadrilaterals of a frozen
  // or multi-tag boundary stop here.
  if (c.kind == FaceConfigKind::kBoundaryQuad &&
      (options.freeze_boundary ||
       mesh.Boundary(c.quad_boundary[1]).tag != mesh.Boundary(c.quad_boundary[0]).tag)) {
    out.result = FlipResult::kConstrained;
    return out;
  }
  const bool prefers_new =
      in_sphere ? InSpherePrefersNew(face_in_sphere, c)
                : MinMaxPrefersNew(mesh, c, options.minmax_relative_margin, max_dihedral_keys);
  if (!prefers_new) {
    out.result = FlipResult::kNoImprovement;
    return out;
  }
  out.result = CheckFlip(mesh, context, c, options.freeze_boundary);
  if (out.result != FlipResult::kApplied) return out;
  context.Spend(FlipVolumeChange(c));
  ApplyFlip(mesh, c, mesh.Region(t), out.new_tets.data());
  out.num_new = c.num_new;
  return out;
}

}  // namespace tetopt
