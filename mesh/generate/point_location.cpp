#include "mesh/generate/point_location.h"

#include "mesh/core/predicates.h"

namespace tetopt {

LocateResult LocatePoint(const TetMesh& mesh, const Eigen::Vector3d& p, Index start, Index* tet,
                         std::uint64_t* state, std::int64_t* steps, const LocateOptions& options) {
  Index t = start;
  Index previous = kNoIndex;
  for (std::int64_t step = 0; step < options.max_steps; ++step) {
    if (steps) ++*steps;
    *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
    const int offset = static_cast<int>(*state >> 62);
    const Tet& v = mesh.TetVertices(t);
    int exit_face = -1;
    for (int i = 0; i < 4; ++i) {
      const int f = (i + offset) & 3;
      const Index across = mesh.IsBoundaryFace(t, f) ? kNoIndex : FaceTet(mesh.Neighbor(t, f));
      // p is on this side of the face just crossed: the exact sign says so.
      if (across != kNoIndex && across == previous) continue;
      const int* c = kFaceCorners[f];
      if (Orient3d(mesh.Point(v[c[0]]), mesh.Point(v[c[1]]), mesh.Point(v[c[2]]), p) > 0) {
        exit_face = f;
        break;
      }
    }
    if (exit_face < 0) {
      *tet = t;
      return LocateResult::kInside;
    }
    if (mesh.IsBoundaryFace(t, exit_face)) {
      *tet = t;
      return LocateResult::kOutside;
    }
    previous = t;
    t = FaceTet(mesh.Neighbor(t, exit_face));
  }
  *tet = t;
  return LocateResult::kWalkTooLong;
}

}  // namespace tetopt
