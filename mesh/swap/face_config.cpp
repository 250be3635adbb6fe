#include "mesh/swap/face_config.h"

#include <algorithm>
#include <cmath>

#include "mesh/core/near_coplanar.h"
#include "mesh/core/predicates.h"

namespace tetopt {
namespace {

int CornerOf(const TetMesh& mesh, Index t, Index v) {
  const Tet& tv = mesh.TetVertices(t);
  for (int c = 0; c < 4; ++c)
    if (tv[c] == v) return c;
  return -1;
}

}  // namespace

const char* ToString(FaceConfigKind kind) {
  switch (kind) {
    case FaceConfigKind::kConvex: return "convex";
    case FaceConfigKind::kReflexEdge: return "reflex-edge";
    case FaceConfigKind::kBoundaryQuad: return "boundary-quad";
    case FaceConfigKind::kBackedQuad: return "backed-quad";
    case FaceConfigKind::kReflexBusy: return "reflex-busy";
    case FaceConfigKind::kUnbackedQuad: return "unbacked-quad";
    case FaceConfigKind::kDegenerate: return "degenerate";
    case FaceConfigKind::kBoundaryFace: return "boundary-face";
  }
  return "unknown";
}

FaceConfig ClassifyFace(const TetMesh& mesh, Index t, int f, double coplanar_tolerance) {
  FaceConfig c;
  if (mesh.IsBoundaryFace(t, f)) {
    c.kind = FaceConfigKind::kBoundaryFace;
    return c;
  }
  const FaceRef across = mesh.Neighbor(t, f);
  const Index u = FaceTet(across);
  const Tet& tv = mesh.TetVertices(t);
  c.a = tv[f];
  c.b = mesh.TetVertices(u)[FaceCorner(across)];
  c.face = {tv[kFaceCorners[f][0]], tv[kFaceCorners[f][1]], tv[kFaceCorners[f][2]]};
  const Eigen::Vector3d& pa = mesh.Point(c.a);
  const Eigen::Vector3d& pb = mesh.Point(c.b);
  const Eigen::Vector3d* const fan[3] = {&mesh.Point(c.face[0]), &mesh.Point(c.face[1]),
                                         &mesh.Point(c.face[2])};
  int signs[3];
  Orient3dFan(pa, pb, fan, signs, &c.fan);
  const FanDeterminants& dets = c.fan;
  // The signs as classified: an edge folded by at most the tolerance counts
  // as coplanar. Two such edges put all five points near one plane, where
  // no reconnection is sound: that is left to the sign pattern (degenerate).
  // One comparison rules out a fold for nearly every face.
  int sign[3] = {signs[0], signs[1], signs[2]};
  c.signs = {signs[0], signs[1], signs[2]};
  if (coplanar_tolerance > 0.0) {
    const double bound = MaybeFoldedBound(dets.max_difference, coplanar_tolerance);
    if (std::min({std::abs(dets.det[0]), std::abs(dets.det[1]), std::abs(dets.det[2])}) <= bound) {
      const double sine = std::sin(coplanar_tolerance);
      for (int i = 0; i < 3; ++i)
        if (signs[i] != 0 && std::abs(dets.det[i]) <= bound &&
            WithinFoldSine(*fan[i], *fan[(i + 1) % 3], pa, pb, sine))
          sign[i] = 0;
    }
  }
  int positive = 0, negative = 0;
  for (int i = 0; i < 3; ++i) {
    positive += sign[i] > 0;
    negative += sign[i] < 0;
  }
  c.old_tets[0] = t;
  c.old_tets[1] = u;
  c.num_old = 2;
  if (positive == 3) {
    c.kind = FaceConfigKind::kConvex;
    for (int i = 0; i < 3; ++i) {
      c.new_tets[i] = {c.a, c.face[i], c.face[(i + 1) % 3], c.b};
      c.new_orientation[i] = c.signs[i];
    }
    c.num_new = 3;
    return c;
  }
  if (positive != 2) {
    c.kind = FaceConfigKind::kDegenerate;
    return c;
  }
  int i = 0;
  while (sign[i] > 0) ++i;
  c.edge = i;
  const Index p = c.face[i], q = c.face[(i + 1) % 3], r = c.face[(i + 2) % 3];
  // The two tets that keep the faces of t and u on the other two edges.
  c.new_tets[0] = {c.a, q, r, c.b};
  c.new_tets[1] = {c.a, r, p, c.b};
  c.new_orientation[0] = c.signs[(i + 1) % 3];
  c.new_orientation[1] = c.signs[(i + 2) % 3];
  c.num_new = 2;
  // The faces of t and u across edge pq are the ones opposite r.
  const int ct = CornerOf(mesh, t, r), cu = CornerOf(mesh, u, r);
  const bool t_boundary = mesh.IsBoundaryFace(t, ct), u_boundary = mesh.IsBoundaryFace(u, cu);
  const bool three_around = !t_boundary && !u_boundary &&
                            FaceTet(mesh.Neighbor(t, ct)) == FaceTet(mesh.Neighbor(u, cu));
  if (c.signs[i] < 0 && three_around) {  // exactly reflex, nearly coplanar or not
    c.kind = FaceConfigKind::kReflexEdge;
    c.old_tets[2] = FaceTet(mesh.Neighbor(t, ct));
    c.num_old = 3;
    return c;
  }
  if (negative == 1) {
    c.kind = FaceConfigKind::kReflexBusy;
    return c;
  }
  // Otherwise the remaining sign counts as zero: a, b, p, q are coplanar,
  // exactly or within the tolerance.
  if (c.signs[i] != 0) {
    c.near_coplanar = true;
    c.edge_det = dets.det[i];
  }
  if (t_boundary && u_boundary) {
    c.kind = FaceConfigKind::kBoundaryQuad;
    c.quad_boundary = {mesh.BoundaryIndex(t, ct), mesh.BoundaryIndex(u, cu)};
    return c;
  }
  if (t_boundary || u_boundary) {
    c.kind = FaceConfigKind::kUnbackedQuad;
    return c;
  }
  const FaceRef tb = mesh.Neighbor(t, ct), ub = mesh.Neighbor(u, cu);
  const Index s_t = mesh.TetVertices(FaceTet(tb))[FaceCorner(tb)];
  const Index s_u = mesh.TetVertices(FaceTet(ub))[FaceCorner(ub)];
  if (s_t != s_u) {
    c.kind = FaceConfigKind::kUnbackedQuad;
    return c;
  }
  c.kind = FaceConfigKind::kBackedQuad;
  c.s = s_t;
  c.old_tets[2] = FaceTet(tb);
  c.old_tets[3] = FaceTet(ub);
  c.num_old = 4;
  // The mirror images of the first two across the quadrilateral's plane.
  c.new_tets[2] = {c.a, c.s, q, c.b};
  c.new_tets[3] = {c.a, p, c.s, c.b};
  const Eigen::Vector3d& ps = mesh.Point(c.s);
  c.new_orientation[2] = Orient3d(pa, ps, mesh.Point(q), pb);
  c.new_orientation[3] = Orient3d(pa, mesh.Point(p), ps, pb);
  c.num_new = 4;
  return c;
}

bool NewTetCertainlyPositive(const TetMesh& mesh, const FaceConfig& c, int i) {
  // The tets on the face's edges: new tet i is fan tet i for a 2-3, and the
  // fan tets after the reflex or coplanar edge otherwise (face_config.h).
  if (i < 2 || c.kind == FaceConfigKind::kConvex) {
    const int k = c.kind == FaceConfigKind::kConvex ? i : (c.edge + 1 + i) % 3;
    return CertainlyPositive(c.fan.det[k], c.fan.permanent[k]);
  }
  const Tet& v = c.new_tets[i];
  return CertainlyPositive(mesh.Point(v[0]), mesh.Point(v[1]), mesh.Point(v[2]), mesh.Point(v[3]));
}

}  // namespace tetopt
