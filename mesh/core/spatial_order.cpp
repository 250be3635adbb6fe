#include "mesh/core/spatial_order.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace tetopt {

std::uint64_t MortonKey(const Eigen::Vector3d& p) {
  std::uint64_t key = 0;
  std::uint32_t q[3];
  for (int k = 0; k < 3; ++k)
    q[k] = static_cast<std::uint32_t>(std::clamp(p[k], 0.0, 1.0) * ((1u << 21) - 1));
  for (int bit = 20; bit >= 0; --bit)
    for (int k = 0; k < 3; ++k) key = (key << 1) | ((q[k] >> bit) & 1u);
  return key;
}

std::vector<Index> SpatialTetOrder(const TetMesh& mesh) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d& p : mesh.Points()) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // A flat extent maps to 0 rather than dividing by zero.
  const Eigen::Vector3d scale = (hi - lo).unaryExpr([](double e) { return e > 0.0 ? 1.0 / e : 0.0; });
  std::vector<std::pair<std::uint64_t, Index>> keyed;
  keyed.reserve(mesh.NumTets());
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
    if (!mesh.IsLive(t)) continue;
    const Tet& v = mesh.TetVertices(t);
    const Eigen::Vector3d centroid =
        0.25 * (mesh.Point(v[0]) + mesh.Point(v[1]) + mesh.Point(v[2]) + mesh.Point(v[3]));
    keyed.emplace_back(MortonKey((centroid - lo).cwiseProduct(scale)), t);
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<Index> order(keyed.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
  return order;
}

}  // namespace tetopt
