// A user-written quality measure plugged into a vertex patch and optimized
// with the minimax solver.
//
// The measure is the volume over the cubed RMS edge length, normalized to 1
// for the regular tet. Any type with kNumValues, Values and
// ValuesAndGradients (the TetMeasure concept, quality/concepts.h) works.
//
//   build/examples/custom_quality
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mesh/core/predicates.h"
#include "minimax/solver.h"
#include "quality/vertex_patch.h"
#include "volume_over_rms_edge.h"

namespace {

using Eigen::Vector3d;

/// The 20 tets around the center of an icosahedron, as faces opposite it.
std::vector<tetopt::quality::OppositeFace> IcosahedronStar() {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::array<Vector3d, 12> v = {
      Vector3d(-1, p, 0), Vector3d(1, p, 0),  Vector3d(-1, -p, 0), Vector3d(1, -p, 0),
      Vector3d(0, -1, p), Vector3d(0, 1, p),  Vector3d(0, -1, -p), Vector3d(0, 1, -p),
      Vector3d(p, 0, -1), Vector3d(p, 0, 1),  Vector3d(-p, 0, -1), Vector3d(-p, 0, 1)};
  const int faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                            {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                            {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                            {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  std::vector<tetopt::quality::OppositeFace> star;
  for (const auto& f : faces) {
    tetopt::quality::OppositeFace face = {v[f[0]], v[f[1]], v[f[2]]};
    if (tetopt::Orient3d(Vector3d::Zero(), face[0], face[1], face[2]) < 0) {
      std::swap(face[1], face[2]);
    }
    star.push_back(face);
  }
  return star;
}

}  // namespace

int main() {
  const std::vector<tetopt::quality::OppositeFace> faces = IcosahedronStar();
  const auto orient = [](const Vector3d& a, const Vector3d& b, const Vector3d& c,
                         const Vector3d& d) { return tetopt::Orient3d(a, b, c, d); };
  const tetopt::quality::VertexPatch patch(faces, example::VolumeOverRmsEdge{}, orient);

  Vector3d x(0.5, -0.3, 0.2);  // the free vertex, off center
  const double before = patch.MinValue(x);
  const tetopt::minimax::Summary summary = tetopt::minimax::Maximize(patch, x);

  std::printf("min quality %.6f -> %.6f after %d iterations (%s)\n", before,
              patch.MinValue(x), summary.iterations,
              tetopt::minimax::ToString(summary.termination));
  std::printf("free vertex moved to (%.2e, %.2e, %.2e)\n", x.x(), x.y(), x.z());
  return summary.final_value > before ? 0 : 1;
}
