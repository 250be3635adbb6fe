// Gathers the geometry of one vertex's star from the CSR incidence into
// reusable buffers: the opposite faces that a quality::VertexPatch views (tet
// meshes), the hexes that a quality::HexVertexPatch views (hex meshes), and
// the distinct edge neighbours that Laplacian smoothing averages (both).
#pragma once

#include <algorithm>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "mesh/core/hex_mesh.h"
#include "mesh/core/tet_mesh.h"
#include "quality/hex_patch.h"
#include "quality/vertex_patch.h"

namespace tetopt {

/// Reusable gathering buffers for one thread. After the buffers have grown
/// to the largest star seen, gathering allocates nothing.
class VertexPatchGather {
 public:
  /// The faces opposite v of every tet incident to v, ordered so that
  /// (x, face[0], face[1], face[2]) is positive for x = Point(v) in a valid
  /// mesh, and their frames (Frames()). The span views an internal buffer,
  /// valid until the next call.
  std::span<const quality::OppositeFace> Faces(const TetMesh& mesh,
                                               const VertexIncidence& incidence, Index v) {
    const std::span<const Index> tets = incidence.Of(v);
    faces_.resize(tets.size());
    frames_.resize(tets.size());
    for (std::size_t k = 0; k < tets.size(); ++k) {
      const Tet& tet = mesh.TetVertices(tets[k]);
      const int corner = CornerOf(tet, v);
      quality::OppositeFace& face = faces_[k];
      for (int j = 0; j < 3; ++j) face[j] = mesh.Point(tet[kFaceCorners[corner][j]]);
      frames_[k] = quality::MakeFaceFrame(face[0], face[1], face[2]);
    }
    return faces_;
  }

  /// frames[k] = quality::MakeFaceFrame of the k-th face of the last Faces
  /// call, for a quality::VertexPatch built with frames.
  std::span<const quality::FaceFrame> Frames() const { return frames_; }

  /// The hexes incident to v with the corner that holds v. The span views an
  /// internal buffer, valid until the next call.
  std::span<const quality::HexAroundVertex> Hexes(const HexMesh& mesh, const VertexIncidence& incidence,
                                                  Index v) {
    const std::span<const Index> hexes = incidence.Of(v);
    hexes_.resize(hexes.size());
    for (std::size_t k = 0; k < hexes.size(); ++k) {
      const HexCell& hex = mesh.HexVertices(hexes[k]);
      for (int j = 0; j < 8; ++j) {
        hexes_[k].corners[j] = mesh.Point(hex[j]);
        if (hex[j] == v) hexes_[k].free_corner = j;
      }
    }
    return hexes_;
  }

  /// The distinct vertices that share a tet with v (v excluded), in
  /// increasing index order. Valid until the next call.
  std::span<const Index> Neighbours(const TetMesh& mesh, const VertexIncidence& incidence,
                                    Index v) {
    neighbours_.clear();
    for (const Index t : incidence.Of(v)) {
      for (const Index w : mesh.TetVertices(t)) {
        if (w != v) neighbours_.push_back(w);
      }
    }
    return SortedUnique();
  }

  /// The distinct vertices joined to v by a hex edge, in increasing index
  /// order. Valid until the next call.
  std::span<const Index> Neighbours(const HexMesh& mesh, const VertexIncidence& incidence, Index v) {
    neighbours_.clear();
    for (const Index h : incidence.Of(v)) {
      const HexCell& hex = mesh.HexVertices(h);
      const int corner = static_cast<int>(std::find(hex.begin(), hex.end(), v) - hex.begin());
      for (const int n : quality::kHexCornerNeighbors[corner]) neighbours_.push_back(hex[n]);
    }
    return SortedUnique();
  }

 private:
  std::span<const Index> SortedUnique() {
    std::sort(neighbours_.begin(), neighbours_.end());
    neighbours_.erase(std::unique(neighbours_.begin(), neighbours_.end()), neighbours_.end());
    return neighbours_;
  }

  /// The corner of tet that holds v (the tet comes from v's incidence).
  static int CornerOf(const Tet& tet, Index v) {
    return tet[0] == v ? 0 : tet[1] == v ? 1 : tet[2] == v ? 2 : 3;
  }

  std::vector<quality::OppositeFace> faces_;
  std::vector<quality::FaceFrame> frames_;
  std::vector<quality::HexAroundVertex> hexes_;
  std::vector<Index> neighbours_;
};

}  // namespace tetopt
