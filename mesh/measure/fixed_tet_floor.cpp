#include "mesh/measure/fixed_tet_floor.h"

#include <algorithm>
#include <numbers>

#include "quality/tet_dihedral.h"

namespace tetopt {

FixedTetFloor ComputeFixedTetFloor(const TetMesh& mesh, std::span<const char> boundary) {
  constexpr double kDegrees = 180.0 / std::numbers::pi;
  FixedTetFloor floor;
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
    if (!mesh.IsLive(t)) continue;
    const Tet& tet = mesh.TetVertices(t);
    if (!std::all_of(tet.begin(), tet.end(), [&](Index v) { return boundary[v] != 0; })) continue;
    const auto p = mesh.TetPoints(t);
    double angles[6];
    quality::DihedralAngles(p[0], p[1], p[2], p[3], angles);
    ++floor.tets;
    for (const double a : angles) {
      floor.min_dihedral = std::min(floor.min_dihedral, a * kDegrees);
      floor.max_dihedral = std::max(floor.max_dihedral, a * kDegrees);
    }
  }
  return floor;
}

}  // namespace tetopt
