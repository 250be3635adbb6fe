#include "mesh/measure/fixed_hex_floor.h"

#include <algorithm>

#include "quality/hex_corner.h"

namespace tetopt {

FixedHexFloor ComputeFixedHexFloor(const HexMesh& mesh, std::span<const char> boundary) {
  FixedHexFloor floor;
  for (Index h = 0; h < mesh.NumHexes(); ++h) {
    const HexCell& hex = mesh.HexVertices(h);
    if (!std::all_of(hex.begin(), hex.end(), [&](Index v) { return boundary[v] != 0; })) continue;
    double values[8];
    quality::HexCornerScaledJacobians(mesh.HexPoints(h), values);
    ++floor.hexes;
    for (const double x : values) {
      floor.min_scaled_jacobian = std::min(floor.min_scaled_jacobian, x);
      floor.max_scaled_jacobian = std::max(floor.max_scaled_jacobian, x);
    }
  }
  return floor;
}

}  // namespace tetopt
