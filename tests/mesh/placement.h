// Placements of test meshes: rotated, translated and scaled copies, written
// with a given number of significant digits as a file would hold them.
// Real domains are never axis-aligned; every geometric test runs on these.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <vector>

#include <Eigen/Geometry>

#include "mesh/core/tet_mesh.h"

namespace tetopt::test {

/// x rounded to `digits` significant digits, as a file would hold it.
inline double Written(double x, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*e", digits - 1, x);
  return std::strtod(text, nullptr);
}

/// The points moved by x -> scale * R x + shift, each coordinate written
/// with `digits` significant digits.
inline std::vector<Eigen::Vector3d> Placed(std::vector<Eigen::Vector3d> points, const Eigen::Matrix3d& rotation,
                                           const Eigen::Vector3d& shift, double scale, int digits) {
  for (Eigen::Vector3d& x : points) {
    const Eigen::Vector3d y = scale * (rotation * x) + shift;
    x = {Written(y.x(), digits), Written(y.y(), digits), Written(y.z(), digits)};
  }
  return points;
}

/// The mesh with its points placed as above (same tets, tags and regions).
inline TetMesh Placed(const TetMesh& mesh, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& shift,
                      double scale, int digits) {
  MeshData d = mesh.ToData();
  d.points = Placed(std::move(d.points), rotation, shift, scale, digits);
  return TetMesh::Build(std::move(d));
}

/// Rz(0.3) then Rx(0.7): moves every axis-aligned plane off the axes.
inline Eigen::Matrix3d TiltedRotation() {
  return (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

}  // namespace tetopt::test
