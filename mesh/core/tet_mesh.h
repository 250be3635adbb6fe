// The tetrahedral mesh core: a compact array-based mesh that supports local
// replacement of tets.
//
// Layout (all arrays indexed by plain 32-bit indices):
//   points_[v]        vertex coordinates (Eigen::Vector3d, 24 bytes)
//   vertex_tag_[v]    integer vertex tag (Medit ref, TetGen marker), 0 if none
//   vertex_tet_[v]    one live tet incident to v (the seed of star walks)
//   tets_[t]          the 4 vertex indices, positively oriented (Orient3d > 0)
//   region_[t]        region tag of the tet
//   adj_[t][f]        what lies across face f (the face opposite corner f):
//                       >= 0: FaceRef(t2, f2) = 4 * t2 + f2 of the neighbour
//                       <  0: boundary face number b = -1 - adj_[t][f]
//   boundary_[b]      {tet face, tag} of boundary face b (a face with one tet)
//
// That is 16 + 16 + 4 = 36 bytes per tet plus 32 bytes per vertex.
//
// Local replacement: a swap or split removes a few tets (RemoveTet puts the
// slot on a free list and marks it dead with vertex -1), creates new ones
// (NewTet reuses a free slot first), and relinks only the faces of the cavity
// with Link / SetBoundaryFace. Nothing global is rebuilt; vertex_tet_ is kept
// valid by SetTet. Compact() squeezes out dead slots when an algorithm ends.
// Vertex-to-tet incidence is available either by walking the star of a
// vertex through adj_ (cheap, always valid) or as a CSR table built once by
// BuildIncidence() for algorithms that do not change connectivity.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tetopt {

using Index = std::int32_t;
inline constexpr Index kNoIndex = -1;

/// The face of tet t opposite corner f, encoded as 4 * t + f.
using FaceRef = std::int32_t;
inline constexpr FaceRef MakeFaceRef(Index t, int f) { return 4 * t + f; }
inline constexpr Index FaceTet(FaceRef r) { return r >> 2; }
inline constexpr int FaceCorner(FaceRef r) { return r & 3; }

/// Corners of the face opposite corner f, ordered so that the face's
/// right-hand normal points out of the tet: (tet[f], face...) is positive.
inline constexpr int kFaceCorners[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

/// The six edges of a tet as corner pairs; edge e is opposite edge 5 - e.
inline constexpr int kEdgeCorners[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

using Tet = std::array<Index, 4>;
using Triangle = std::array<Index, 3>;

/// A boundary face: the tet face it belongs to and its integer tag.
struct BoundaryFace {
  FaceRef face = 0;
  int tag = 0;
};

/// A tagged triangle as read from a file (boundary or interface triangle).
struct TaggedTriangle {
  Triangle v{};
  int tag = 0;
};

/// The 8 vertex indices of a hexahedron in VTK order (mesh/core/hex_mesh.h).
using HexCell = std::array<Index, 8>;
using Quad = std::array<Index, 4>;

/// A tagged quadrilateral as read from a file (boundary or interface quad).
struct TaggedQuad {
  Quad v{};
  int tag = 0;
};

/// Raw mesh data as it comes from a file or a generator, before validation.
/// A file may hold tets, hexes or both; TetMesh::Build uses the tets and
/// triangles, HexMesh::Build the hexes and quads (mesh_io.h selects).
struct MeshData {
  std::vector<Eigen::Vector3d> points;
  std::vector<int> vertex_tags;       ///< empty, or one per point
  std::vector<Tet> tets;
  std::vector<int> regions;           ///< empty, or one per tet
  std::vector<TaggedTriangle> triangles;  ///< tagged triangles (any order)
  std::vector<HexCell> hexes;         ///< VTK corner order
  std::vector<int> hex_regions;       ///< empty, or one per hex
  std::vector<TaggedQuad> quads;      ///< tagged quadrilaterals (any order)
};

/// What TetMesh::Build found and did.
struct BuildReport {
  bool flipped_all = false;         ///< every tet was negatively oriented and was flipped
  Index untagged_boundary_faces = 0;  ///< boundary faces with no input triangle (tag 0)
  Index interface_triangles = 0;    ///< input triangles between two tets (kept as interfaces)
};

class TetMesh {
 public:
  TetMesh() = default;

  /// Validates raw data and builds the mesh with its adjacency. Throws
  /// tetopt::Error with a one-line message naming the first bad element on:
  /// empty mesh, non-finite coordinates, out-of-range or repeated vertex
  /// indices, duplicate tets, a face shared by three or more tets, mixed or
  /// zero orientation (exact predicate). If every tet is negatively oriented
  /// all are flipped and report->flipped_all is set.
  static TetMesh Build(MeshData data, BuildReport* report = nullptr);

  // --- vertices --------------------------------------------------------
  Index NumVertices() const { return static_cast<Index>(points_.size()); }
  const Eigen::Vector3d& Point(Index v) const { return points_[v]; }
  void SetPoint(Index v, const Eigen::Vector3d& p) { points_[v] = p; }
  const std::vector<Eigen::Vector3d>& Points() const { return points_; }
  int VertexTag(Index v) const { return vertex_tag_[v]; }
  Index AddVertex(const Eigen::Vector3d& p, int tag = 0);
  /// One live tet incident to v, or kNoIndex for an isolated vertex.
  Index VertexTet(Index v) const { return vertex_tet_[v]; }

  // --- tets ------------------------------------------------------------
  /// Number of tet slots, live or dead; valid indices are [0, NumTetSlots()).
  Index NumTetSlots() const { return static_cast<Index>(tets_.size()); }
  /// Number of live tets.
  Index NumTets() const { return NumTetSlots() - static_cast<Index>(free_tets_.size()); }
  bool IsLive(Index t) const { return tets_[t][0] != kNoIndex; }
  const Tet& TetVertices(Index t) const { return tets_[t]; }
  int Region(Index t) const { return region_[t]; }
  /// The four corner points of tet t.
  std::array<Eigen::Vector3d, 4> TetPoints(Index t) const;
  /// A cache hint, for loops that know which tets come next: starts loading
  /// tet t's vertices and adjacency. t must be a slot index.
  void PrefetchTet(Index t) const {
    __builtin_prefetch(&tets_[t]);
    __builtin_prefetch(&adj_[t]);
  }

  // --- adjacency -------------------------------------------------------
  /// Raw adjacency across face f of t: >= 0 a FaceRef, < 0 a boundary face.
  std::int32_t Adjacent(Index t, int f) const { return adj_[t][f]; }
  bool IsBoundaryFace(Index t, int f) const { return adj_[t][f] < 0; }
  /// The neighbour face across (t, f); only valid if !IsBoundaryFace(t, f).
  FaceRef Neighbor(Index t, int f) const { return adj_[t][f]; }
  /// Boundary face number of (t, f); only valid if IsBoundaryFace(t, f).
  Index BoundaryIndex(Index t, int f) const { return -1 - adj_[t][f]; }
  /// Vertex indices of face (t, f), outward normal.
  Triangle FaceVertices(Index t, int f) const;

  // --- boundary --------------------------------------------------------
  Index NumBoundaryFaces() const { return static_cast<Index>(boundary_.size()); }
  const BoundaryFace& Boundary(Index b) const { return boundary_[b]; }
  /// Interface triangles: tagged input triangles shared by two tets. They are
  /// constraints: algorithms must not remove them.
  const std::vector<TaggedTriangle>& Interfaces() const { return interfaces_; }
  /// One flag per vertex: true if the vertex lies on a boundary face, on an
  /// interface triangle or on a face between two regions. Computed on each call.
  std::vector<char> BoundaryVertexFlags() const;

  // --- local editing (used by swaps and splits) -------------------------
  /// A new tet slot holding (v, region); reuses a dead slot when possible.
  /// Its adjacency is undefined until linked.
  Index NewTet(const Tet& v, int region);
  /// Replaces the vertices of a live tet slot and refreshes vertex_tet_.
  void SetTet(Index t, const Tet& v, int region);
  /// Marks t dead and frees its slot. Does not touch neighbours.
  void RemoveTet(Index t);
  /// Makes (t1, f1) and (t2, f2) neighbours of each other.
  void Link(Index t1, int f1, Index t2, int f2) {
    adj_[t1][f1] = MakeFaceRef(t2, f2);
    adj_[t2][f2] = MakeFaceRef(t1, f1);
  }
  /// Makes (t, f) the boundary face number b.
  void SetBoundaryFace(Index t, int f, Index b) {
    adj_[t][f] = -1 - b;
    boundary_[b].face = MakeFaceRef(t, f);
  }
  /// Adds a boundary face with the given tag on (t, f); returns its number.
  Index AddBoundaryFace(Index t, int f, int tag);
  /// Sets the raw adjacency value of (t, f) (either encoding), one-sided.
  void SetAdjacentRaw(Index t, int f, std::int32_t value);
  /// Sets the tag of boundary face b.
  void SetBoundaryTag(Index b, int tag) { boundary_[b].tag = tag; }
  /// Deletes boundary face b; the last boundary face takes its number.
  /// The tet face that pointed to b must be relinked by the caller.
  void RemoveBoundaryFace(Index b);

  /// Removes dead tet slots and renumbers tets (vertices are unchanged).
  void Compact();
  /// Renumbers the tets: new slot i holds the tet of old slot order[i].
  /// order must list every live slot exactly once (e.g. SpatialTetOrder);
  /// dead slots are dropped. Vertices are unchanged. Throws tetopt::Error
  /// if order is not such a list.
  void ReorderTets(std::span<const Index> order);

  // --- incidence ---------------------------------------------------------
  /// Writes the live tets incident to v to out (cleared first), found by
  /// walking adjacency from VertexTet(v).
  void VertexStar(Index v, std::vector<Index>& out) const;

  /// Writes the live tets around edge (a, b) to out (cleared first),
  /// starting from tet t, which must contain both; they come in rotation
  /// order. Returns true if the ring is closed (an interior edge), false if
  /// it reaches the boundary on both sides (then out starts and ends at the
  /// boundary).
  bool EdgeStar(Index t, Index a, Index b, std::vector<Index>& out) const;

  // --- whole-mesh queries -------------------------------------------------
  /// Sum of tet volumes (positive for a valid mesh).
  double Volume() const;
  /// Signed volume of tet t: det[b-a, c-a, d-a] / 6.
  double TetVolume(Index t) const;
  /// Number of live tets whose exact orientation is not positive.
  Index CountNonPositive() const;
  /// Checks the adjacency and boundary tables for internal consistency.
  /// Returns an empty string when consistent, otherwise the first problem.
  std::string CheckConsistency() const;
  /// Raw data (live tets only, in slot order), e.g. for writers.
  MeshData ToData() const;

 private:
  std::vector<Eigen::Vector3d> points_;
  std::vector<int> vertex_tag_;
  std::vector<Index> vertex_tet_;
  std::vector<Tet> tets_;
  std::vector<int> region_;
  std::vector<std::array<std::int32_t, 4>> adj_;
  std::vector<BoundaryFace> boundary_;
  std::vector<TaggedTriangle> interfaces_;
  std::vector<Index> free_tets_;

  // After tet slot t became new_index[t] (kNoIndex: dropped), points the
  // boundary faces and the vertices' tets at the new slots.
  void RenumberTetReferences(const std::vector<Index>& new_index);
};

/// Compressed vertex-to-tet incidence: the tets of vertex v are
/// tets[offsets[v] .. offsets[v + 1]). Valid until connectivity changes.
struct VertexIncidence {
  std::vector<Index> offsets;
  std::vector<Index> tets;
  std::span<const Index> Of(Index v) const {
    return {tets.data() + offsets[v], tets.data() + offsets[v + 1]};
  }
};

/// Builds the CSR vertex-to-tet incidence of the live tets of mesh.
VertexIncidence BuildIncidence(const TetMesh& mesh);

}  // namespace tetopt
