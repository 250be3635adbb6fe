#include "mesh/swap/constrained_faces.h"

#include <algorithm>

namespace tetopt {
namespace {

std::array<Index, 3> SortedKey(const Triangle& v) {
  std::array<Index, 3> k = v;
  if (k[0] > k[1]) std::swap(k[0], k[1]);
  if (k[1] > k[2]) std::swap(k[1], k[2]);
  if (k[0] > k[1]) std::swap(k[0], k[1]);
  return k;
}

}  // namespace

ConstrainedFaces::ConstrainedFaces(const TetMesh& mesh) {
  interfaces_.reserve(mesh.Interfaces().size());
  for (const TaggedTriangle& t : mesh.Interfaces()) interfaces_.push_back(SortedKey(t.v));
  std::sort(interfaces_.begin(), interfaces_.end());
  int first_region = 0;
  bool seen = false;
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
    if (!mesh.IsLive(t)) continue;
    if (seen && mesh.Region(t) != first_region) one_region_ = false;
    first_region = mesh.Region(t);
    seen = true;
  }
}

bool ConstrainedFaces::IsConstrainedSlow(const TetMesh& mesh, Index t, int f) const {
  if (!one_region_ && mesh.Region(t) != mesh.Region(FaceTet(mesh.Neighbor(t, f)))) return true;
  if (interfaces_.empty()) return false;
  return std::binary_search(interfaces_.begin(), interfaces_.end(), SortedKey(mesh.FaceVertices(t, f)));
}

}  // namespace tetopt
