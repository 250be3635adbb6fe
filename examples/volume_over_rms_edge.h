// A user-written tet quality measure, shared by the examples: the volume
// over the cubed RMS edge length, normalized to 1 for the regular tet. Any
// type with kNumValues, Values and ValuesAndGradients (the TetMeasure
// concept, quality/concepts.h) plugs into smoothing and reconnection alike.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace example {

/// q = 6 sqrt(2) V / L_rms^3 = sqrt(2) (6 V) / (L_rms^2)^(3/2).
struct VolumeOverRmsEdge {
  static constexpr int kNumValues = 1;

  void Values(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
              const Eigen::Vector3d& c, double* f) const {
    Eigen::Vector3d unused;
    ValuesAndGradients(x, a, b, c, f, &unused);
  }

  void ValuesAndGradients(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c, double* f, Eigen::Vector3d* g) const {
    const Eigen::Vector3d u = a - x, v = b - x, w = c - x;
    const Eigen::Vector3d n0 = (b - a).cross(c - a);  // d(6V)/dx = -n0
    const double vol6 = u.dot(n0);
    const double rms2 = (u.squaredNorm() + v.squaredNorm() + w.squaredNorm() + (b - a).squaredNorm() +
                         (c - a).squaredNorm() + (c - b).squaredNorm()) /
                        6.0;
    const Eigen::Vector3d rms2_grad = -(u + v + w) / 3.0;
    const double inv = 1.0 / (rms2 * std::sqrt(rms2));
    f[0] = std::sqrt(2.0) * vol6 * inv;
    g[0] = std::sqrt(2.0) * inv * (-n0 - (1.5 * vol6 / rms2) * rms2_grad);
  }
};

}  // namespace example
