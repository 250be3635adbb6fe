// Classification of the five points around an interior face, the first step
// of every face swap (Freitag & Ollivier-Gooch, section 2).
//
// Face (t, f) has corners p, q, r (outward from t, so (a, p, q, r) is
// positive), a = apex of t and b = apex of the neighbour u. For each face
// edge i = (face[i], face[i+1]) the exact sign
//   s_i = Orient3d(a, face[i], face[i+1], b)
// is the orientation of the tet that a 2-3 swap would create on that edge,
// and it tells on which side of the edge segment ab crosses plane pqr:
//   all s_i > 0                  convex: 2 tets <-> 3 tets around edge ab
//   one s_i < 0, two > 0         edge i is reflex: 3 tets -> 2 if exactly
//                                three tets surround it
//   one s_i = 0, two > 0         a, b and edge i are coplanar: a 2-2 swap of
//                                the quadrilateral's diagonal, on the
//                                boundary, or a 4-4 when another pair of
//                                tets backs the quadrilateral
//   anything else                not swappable (a swap would make flat tets)
// Exact predicates decide, with one exception that the caller asks for: an
// edge whose fold FoldAngle(p, q, a, b) is at most the coplanar tolerance
// counts as s_i = 0 (mesh/core/near_coplanar.h), so that points that are
// coplanar up to rounding get the reconnections of coplanar points, not a
// 2-3 swap that would create a tet lying flat in their plane. A reflex edge
// with three tets around it stays a 3-2 (it removes the flat tet). The new
// tets' orientations are exact in every case.
#pragma once

#include <array>

#include "mesh/core/predicates.h"
#include "mesh/core/tet_mesh.h"

namespace tetopt {

enum class FaceConfigKind {
  kConvex,        ///< 2-3 possible: old {t, u}, new 3 tets around edge ab
  kReflexEdge,    ///< 3-2 possible: old {t, u, w} around edge i, new 2 tets
  kBoundaryQuad,  ///< 2-2 possible: faces of t and u across edge i are boundary faces
  kBackedQuad,    ///< 4-4 possible: old {t, u, t', u'}, new 4 tets around edge ab
  kReflexBusy,    ///< reflex edge with more than three tets around it, or on the boundary
  kUnbackedQuad,  ///< coplanar quadrilateral that is neither boundary nor backed
  kDegenerate,    ///< other sign patterns: no valid reconnection of the five points
  kBoundaryFace,  ///< (t, f) is a boundary face: nothing on the other side
};

const char* ToString(FaceConfigKind kind);

/// True for the four kinds that have a second valid configuration.
constexpr bool IsReconfigurable(FaceConfigKind kind) {
  return kind == FaceConfigKind::kConvex || kind == FaceConfigKind::kReflexEdge ||
         kind == FaceConfigKind::kBoundaryQuad || kind == FaceConfigKind::kBackedQuad;
}

/// The five points of face (t, f), their classification and, when
/// reconfigurable, both configurations as tet lists. new_orientation holds
/// the exact Orient3d sign of every new tet: the s_i for the tets on the
/// face's edges, two extra predicates for the mirror half of a 4-4. A flip
/// applies only if all of them are positive.
struct FaceConfig {
  FaceConfigKind kind = FaceConfigKind::kDegenerate;
  Index a = kNoIndex;              ///< apex of t, opposite the face
  Index b = kNoIndex;              ///< apex of the neighbour u
  Triangle face{};                 ///< p, q, r: outward from t
  std::array<int, 3> signs{};      ///< s_i, see the file comment
  int edge = -1;                   ///< the reflex or coplanar edge i, else -1
  Index s = kNoIndex;              ///< kBackedQuad: the apex shared by t' and u'
  std::array<Index, 4> old_tets{};  ///< the tets the swap removes
  int num_old = 0;
  std::array<Tet, 4> new_tets;     ///< the tets the swap creates (the first num_new)
  std::array<int, 4> new_orientation{};  ///< exact Orient3d sign of each new tet
  int num_new = 0;
  /// The rounded determinants of the fan (a, face[i], face[i+1], b) as
  /// Orient3dFan computed them; NewTetCertainlyPositive reads them, so that
  /// the many faces classified and never flipped pay nothing for it.
  FanDeterminants fan;
  /// kBoundaryQuad: boundary face numbers of t's and u's faces across edge i.
  std::array<Index, 2> quad_boundary{kNoIndex, kNoIndex};
  /// True if edge i's s_i is not zero but its fold is within the coplanar
  /// tolerance (a quadrilateral kind that exact signs alone would not give).
  bool near_coplanar = false;
  /// Rounded value of the determinant of (a, p, q, b) for edge i (six times
  /// that tet's signed volume; 0 unless near_coplanar). A boundary 2-2 swap
  /// changes the domain's volume by -det / 6.
  double edge_det = 0.0;
};

/// Classifies the interior face (t, f) of a valid mesh, with
/// coplanar_tolerance in radians (0: exact signs only). Reads only the
/// mesh; allocates nothing. Regions, interfaces, boundary tags and facets
/// are not looked at here (see flip.h).
FaceConfig ClassifyFace(const TetMesh& mesh, Index t, int f, double coplanar_tolerance = 0.0);

/// Whether new tet i of a reconfigurable c has a double-precision volume
/// (corner 0 as base) that is certainly positive (CertainlyPositive in
/// mesh/core/near_coplanar.h): from the fan's determinants for the tets on
/// the face's edges, from the points for the mirror half of a 4-4.
bool NewTetCertainlyPositive(const TetMesh& mesh, const FaceConfig& c, int i);

}  // namespace tetopt
