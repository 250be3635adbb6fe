// Point location by walking through the mesh (no search over all tets).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "mesh/core/tet_mesh.h"

namespace tetopt {

enum class LocateResult {
  kInside,       ///< the point is inside the tet or on its boundary
  kOutside,      ///< the walk left the mesh through a boundary face
  kWalkTooLong,  ///< the step limit was reached (the caller may retry)
};

struct LocateOptions {
  std::int64_t max_steps = 1 << 20;  ///< give up after this many tets visited
};

/// Walks from tet `start` towards p, choosing among the faces p lies beyond
/// with a rotating offset (a stochastic walk, which terminates in any valid
/// triangulation, Delaunay or not). Decisions use the exact Orient3d.
/// On kInside, *tet holds a tet that contains p (possibly on its boundary);
/// on kOutside, the last tet visited. `state` feeds the face rotation and is
/// updated, so that the walk is deterministic for a given state.
LocateResult LocatePoint(const TetMesh& mesh, const Eigen::Vector3d& p, Index start, Index* tet,
                         std::uint64_t* state, std::int64_t* steps = nullptr,
                         const LocateOptions& options = {});

}  // namespace tetopt
