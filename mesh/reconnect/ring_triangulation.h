// The triangulation of a polygon that maximizes the minimum score of its
// triangles, by dynamic programming over its sub-polygons (Klincsek's
// algorithm, as Shewchuk uses it for edge removal). O(n^3) score calls,
// each triangle scored exactly once; fixed-size tables, no allocation.
#pragma once

#include <algorithm>
#include <array>
#include <limits>

#include "mesh/reconnect/reconnection.h"

namespace tetopt {

/// A triangle of the polygon, as vertex positions i < j < k in polygon order.
struct RingTriangle {
  int i = 0, j = 0, k = 0;
};

/// The best triangulation of a polygon with n vertices (3 <= n <= kMaxRing).
struct RingTriangulation {
  int num_triangles = 0;  ///< n - 2
  std::array<RingTriangle, kMaxRing - 2> triangles{};
  double min_score = 0.0;  ///< the minimum score of its triangles
};

/// score(i, j, k), for i < j < k, is the score of triangle (i, j, k);
/// -infinity forbids it. Ties go to the first k found, so the result does
/// not depend on anything but the scores.
template <typename Score>
RingTriangulation BestRingTriangulation(int n, Score&& score) {
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  std::array<std::array<double, kMaxRing>, kMaxRing> best;
  std::array<std::array<signed char, kMaxRing>, kMaxRing> split;
  for (int i = 0; i + 1 < n; ++i) best[i][i + 1] = std::numeric_limits<double>::infinity();
  for (int len = 2; len < n; ++len) {
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      double value = kNone;
      int arg = i + 1;
      for (int k = i + 1; k < j; ++k) {
        const double sub = std::min(best[i][k], best[k][j]);
        if (sub <= value) continue;  // the triangle cannot help: skip its score
        const double v = std::min(sub, static_cast<double>(score(i, k, j)));
        if (v > value) {
          value = v;
          arg = k;
        }
      }
      best[i][j] = value;
      split[i][j] = static_cast<signed char>(arg);
    }
  }
  RingTriangulation out;
  out.min_score = best[0][n - 1];
  // Unfold the splits with an explicit stack of sub-polygons.
  std::array<std::array<int, 2>, kMaxRing> stack;
  int top = 0;
  stack[top++] = {0, n - 1};
  while (top > 0) {
    const auto [i, j] = stack[--top];
    if (j - i < 2) continue;
    const int k = split[i][j];
    out.triangles[out.num_triangles++] = {i, k, j};
    stack[top++] = {i, k};
    stack[top++] = {k, j};
  }
  return out;
}

}  // namespace tetopt
