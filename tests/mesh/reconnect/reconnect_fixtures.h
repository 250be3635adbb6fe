// Small meshes and measures for the reconnection tests (placements: placement.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "mesh/core/tet_mesh.h"
#include "placement.h"
#include "mesh/reconnect/reconnection.h"

namespace tetopt::test {

/// Builds a mesh, orienting each tet positively first (so fixtures need not care).
inline TetMesh BuildOriented(std::vector<Eigen::Vector3d> points, std::vector<Tet> tets) {
  for (Tet& t : tets) {
    const Eigen::Vector3d& a = points[t[0]];
    if ((points[t[1]] - a).cross(points[t[2]] - a).dot(points[t[3]] - a) < 0) std::swap(t[2], t[3]);
  }
  MeshData d;
  d.points = std::move(points);
  d.tets = std::move(tets);
  return TetMesh::Build(std::move(d));
}

/// The minimum quality over the live tets of mesh.
inline double MinQuality(const TetMesh& mesh, const quality::TetQuality& q) {
  double m = std::numeric_limits<double>::infinity();
  for (Index t = 0; t < mesh.NumTetSlots(); ++t)
    if (mesh.IsLive(t)) m = std::min(m, TetQualityOf(mesh, q, t));
  return m;
}

// A user measure: 6 sqrt(2) V / L_rms^3 (1 for the regular tet). Reconnection
// needs no gradient; it is zero here.
struct VolumeOverRmsEdge {
  static constexpr int kNumValues = 1;
  void Values(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
              const Eigen::Vector3d& c, double* f) const {
    const double vol6 = (a - x).cross(b - x).dot(c - x);
    const double rms2 = ((a - x).squaredNorm() + (b - x).squaredNorm() + (c - x).squaredNorm() +
                         (b - a).squaredNorm() + (c - a).squaredNorm() + (c - b).squaredNorm()) / 6.0;
    f[0] = std::sqrt(2.0) * vol6 / (rms2 * std::sqrt(rms2));
  }
  void ValuesAndGradients(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c, double* f, Eigen::Vector3d* g) const {
    Values(x, a, b, c, f);
    g[0].setZero();
  }
};

}  // namespace tetopt::test
