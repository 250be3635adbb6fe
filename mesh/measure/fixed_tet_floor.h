// The quality floor that fixed boundary vertices set: tets whose four
// vertices all lie on the boundary cannot change under smoothing, so their
// worst dihedral angles bound what any smoother can reach.
#pragma once

#include <span>

#include "mesh/core/tet_mesh.h"

namespace tetopt {

struct FixedTetFloor {
  /// Live tets whose four vertices are all boundary vertices.
  Index tets = 0;
  /// Smallest dihedral angle among them, degrees (180 when there are none).
  double min_dihedral = 180.0;
  /// Largest dihedral angle among them, degrees (0 when there are none).
  double max_dihedral = 0.0;
};

/// The floor for the given boundary flags (TetMesh::BoundaryVertexFlags).
FixedTetFloor ComputeFixedTetFloor(const TetMesh& mesh, std::span<const char> boundary);

}  // namespace tetopt
