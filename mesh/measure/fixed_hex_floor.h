// The quality floor that fixed boundary vertices set on a hex mesh: hexes
// whose eight vertices all lie on the boundary cannot change under
// smoothing (the hex counterpart of mesh/measure/fixed_tet_floor.h).
#pragma once

#include <span>

#include "mesh/core/hex_mesh.h"

namespace tetopt {

struct FixedHexFloor {
  /// Hexes whose eight vertices are all boundary vertices.
  Index hexes = 0;
  /// Smallest corner scaled Jacobian among them (1 when there are none).
  double min_scaled_jacobian = 1.0;
  /// Largest corner scaled Jacobian among them (-1 when there are none).
  double max_scaled_jacobian = -1.0;
};

/// The floor for the given boundary flags (HexMesh::BoundaryVertexFlags).
FixedHexFloor ComputeFixedHexFloor(const HexMesh& mesh, std::span<const char> boundary);

}  // namespace tetopt
