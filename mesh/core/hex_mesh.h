// The hexahedral mesh: vertices, hexes, boundary quads and a CSR
// vertex-to-hex incidence. Hexes are never created or removed here (the
// only algorithm on hex meshes is smoothing, which moves vertices), so the
// mesh is a set of flat arrays built once and validated by Build.
//
// Corner order is VTK's (also Medit's and Gmsh's, so files are read as
// they are): the bottom face 0-1-2-3 runs counterclockwise seen from above,
// the top face 4-5-6-7 lies directly above it (4 over 0, 5 over 1, ...).
//
//          7-------6
//         /|      /|
//        4-------5 |
//        | 3-----|-2
//        |/      |/
//        0-------1
//
// A hex is valid when every corner Jacobian det[e_0 e_1 e_2] is positive
// (quality/hex_corner.h: e_i runs from the corner to its neighbours
// kHexCornerNeighbors[k]), decided by the exact Orient3d of the corner and
// its three neighbours.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mesh/core/tet_mesh.h"

namespace tetopt {

/// Corners of the six faces, ordered so that each face's right-hand normal
/// points out of the hex: bottom, top, then the sides 0-1, 1-2, 2-3, 3-0.
inline constexpr int kHexFaceCorners[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                              {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

/// What HexMesh::Build checks beyond the connectivity.
struct HexBuildOptions {
  /// Accept hexes with a non-positive corner Jacobian (they are counted in
  /// HexBuildReport::inverted_hexes). `tetopt quality` reports them; every
  /// command that writes a mesh refuses them.
  bool allow_inverted = false;
};

/// What HexMesh::Build found.
struct HexBuildReport {
  Index untagged_boundary_quads = 0;  ///< boundary faces with no input quad (tag 0)
  Index interface_quads = 0;          ///< input quads between two hexes (kept as interfaces)
  Index inverted_hexes = 0;           ///< hexes with a corner Jacobian <= 0 (allow_inverted only)
};

class HexMesh {
 public:
  HexMesh() = default;

  /// Validates raw data (its hexes and quads; tets and triangles must be
  /// absent) and builds the mesh. Throws tetopt::Error with a one-line
  /// message naming the first bad element on: no hexes, non-finite
  /// coordinates, out-of-range or repeated vertex indices, duplicate hexes,
  /// a face shared by three or more hexes (or by two on the same side),
  /// quads that are not hex faces, and (unless options.allow_inverted) a
  /// corner with a non-positive Jacobian: "hex 17 (0-based): corner 3 has
  /// a non-positive Jacobian".
  static HexMesh Build(MeshData data, const HexBuildOptions& options = {},
                       HexBuildReport* report = nullptr);

  // --- vertices --------------------------------------------------------
  Index NumVertices() const { return static_cast<Index>(points_.size()); }
  const Eigen::Vector3d& Point(Index v) const { return points_[v]; }
  void SetPoint(Index v, const Eigen::Vector3d& p) { points_[v] = p; }
  const std::vector<Eigen::Vector3d>& Points() const { return points_; }
  int VertexTag(Index v) const { return vertex_tag_[v]; }

  // --- hexes -----------------------------------------------------------
  Index NumHexes() const { return static_cast<Index>(hexes_.size()); }
  const HexCell& HexVertices(Index h) const { return hexes_[h]; }
  int Region(Index h) const { return region_[h]; }
  /// The eight corner points of hex h.
  std::array<Eigen::Vector3d, 8> HexPoints(Index h) const;
  /// Number of corners of hex h whose exact Jacobian sign is <= 0.
  int NonPositiveCorners(Index h) const;
  /// Number of hexes with at least one corner Jacobian <= 0.
  Index CountInverted() const;

  // --- boundary --------------------------------------------------------
  /// Faces with one hex, outward, with the tag of the input quad (0 if none).
  const std::vector<TaggedQuad>& BoundaryQuads() const { return boundary_; }
  /// Tagged input quads shared by two hexes: constraints, never moved.
  const std::vector<TaggedQuad>& Interfaces() const { return interfaces_; }
  /// One flag per vertex: 1 if it lies on a boundary quad, an interface
  /// quad or a face between two regions (the vertices smoothing keeps).
  std::vector<char> BoundaryVertexFlags() const;

  // --- incidence ---------------------------------------------------------
  /// The CSR vertex-to-hex incidence (VertexIncidence::tets holds hexes).
  const VertexIncidence& Incidence() const { return incidence_; }

  /// Raw data (hexes, regions, boundary quads then interfaces), for writers.
  MeshData ToData() const;

 private:
  std::vector<Eigen::Vector3d> points_;
  std::vector<int> vertex_tag_;
  std::vector<HexCell> hexes_;
  std::vector<int> region_;
  std::vector<TaggedQuad> boundary_;
  std::vector<TaggedQuad> interfaces_;
  std::vector<char> region_face_vertex_;  ///< vertices on faces between two regions
  VertexIncidence incidence_;
};

/// The CSR vertex-to-hex incidence of mesh (a copy of mesh.Incidence()).
VertexIncidence BuildIncidence(const HexMesh& mesh);

}  // namespace tetopt
