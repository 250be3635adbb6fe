// The faces that local reconnection must keep: interface triangles (tagged
// input triangles between two tets) and faces between tets of different
// regions. Built once per algorithm run; queries allocate nothing.
#pragma once

#include <array>
#include <vector>

#include "mesh/core/tet_mesh.h"

namespace tetopt {

class ConstrainedFaces {
 public:
  /// Collects the interface triangles of mesh (sorted for binary search)
  /// and notes whether all tets share one region. Swaps keep that true:
  /// new tets take the region of the tets they replace.
  explicit ConstrainedFaces(const TetMesh& mesh);

  /// True if the interior face (t, f) must not be removed: it separates two
  /// regions or it is an interface triangle. Boundary faces are never
  /// removable either, but they are the caller's business (2-2 swaps change
  /// their triangulation without moving them).
  bool IsConstrained(const TetMesh& mesh, Index t, int f) const {
    return !None() && IsConstrainedSlow(mesh, t, f);
  }

  /// True if no face is constrained: one region and no interface triangles.
  bool None() const { return one_region_ && interfaces_.empty(); }

  /// Number of interface triangles known.
  Index NumInterfaces() const { return static_cast<Index>(interfaces_.size()); }

 private:
  // Inline above: most meshes have one region and no interfaces, and swapping
  // asks once per face tried.
  bool IsConstrainedSlow(const TetMesh& mesh, Index t, int f) const;

  using Key = std::array<Index, 3>;
  std::vector<Key> interfaces_;
  bool one_region_ = true;  // then no face separates regions
};

}  // namespace tetopt
