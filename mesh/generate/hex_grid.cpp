#include "mesh/generate/hex_grid.h"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "mesh/core/error.h"
#include "mesh/core/predicates.h"
#include "quality/hex_corner.h"

namespace tetopt {
namespace {

double Uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

struct Grid {
  int n;
  Index Vertex(int i, int j, int k) const { return i + (n + 1) * (j + (n + 1) * k); }
  Index Hex(int i, int j, int k) const { return i + n * (j + n * k); }
  HexCell Corners(int i, int j, int k) const {
    return {Vertex(i, j, k),         Vertex(i + 1, j, k),         Vertex(i + 1, j + 1, k),
            Vertex(i, j + 1, k),     Vertex(i, j, k + 1),         Vertex(i + 1, j, k + 1),
            Vertex(i + 1, j + 1, k + 1), Vertex(i, j + 1, k + 1)};
  }
};

bool AllCornersPositive(const std::vector<Eigen::Vector3d>& p, const HexCell& h) {
  for (int c = 0; c < 8; ++c) {
    const auto& nb = quality::kHexCornerNeighbors[c];
    if (Orient3d(p[h[c]], p[h[nb[0]]], p[h[nb[1]]], p[h[nb[2]]]) <= 0) return false;
  }
  return true;
}

}  // namespace

HexMesh GenerateHexGrid(const HexGridOptions& o, HexGridSummary* summary) {
  if (o.n < 1 || o.n > 1000) throw Error("hexgrid: --n must be in [1, 1000], got " + std::to_string(o.n));
  if (!(o.perturb >= 0.0 && o.perturb < 0.5))
    throw Error("hexgrid: --perturb must be in [0, 0.5), got " + std::to_string(o.perturb));
  if (!(o.bend >= 0.0 && o.bend <= 1.0))
    throw Error("hexgrid: --bend must be in [0, 1], got " + std::to_string(o.bend));
  HexGridSummary local;
  HexGridSummary& s = summary ? *summary : local;
  s = HexGridSummary{};
  const Grid g{o.n};
  const int n = o.n;
  const double h = 1.0 / n;
  MeshData d;
  d.points.resize(static_cast<std::size_t>(n + 1) * (n + 1) * (n + 1));
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        Eigen::Vector3d p(i * h, j * h, k * h);
        if (o.bend > 0.0) {
          const double r = 0.5 + p.x(), t = o.bend * (std::numbers::pi / 2) * p.y();
          p = Eigen::Vector3d(r * std::cos(t), r * std::sin(t), p.z());
        }
        d.points[g.Vertex(i, j, k)] = p;
      }
  d.hexes.resize(static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) d.hexes[g.Hex(i, j, k)] = g.Corners(i, j, k);

  std::mt19937_64 rng(o.seed);
  for (int k = 1; k < n; ++k) {
    for (int j = 1; j < n; ++j) {
      for (int i = 1; i < n; ++i) {
        ++s.interior_vertices;
        if (o.perturb == 0.0) continue;
        const Index v = g.Vertex(i, j, k);
        const Eigen::Vector3d grid = d.points[v];
        bool placed = false;
        for (int draw = 0; draw < o.max_draws && !placed; ++draw) {
          Eigen::Vector3d delta;
          for (int c = 0; c < 3; ++c) delta[c] = (2.0 * Uniform01(rng) - 1.0) * o.perturb * h;
          d.points[v] = grid + delta;
          placed = true;
          for (int dk = -1; dk <= 0 && placed; ++dk)
            for (int dj = -1; dj <= 0 && placed; ++dj)
              for (int di = -1; di <= 0 && placed; ++di)
                placed = AllCornersPositive(d.points, d.hexes[g.Hex(i + di, j + dj, k + dk)]);
          if (!placed) ++s.redraws;
        }
        if (!placed) {
          d.points[v] = grid;
          ++s.unmoved;
        }
      }
    }
  }
  return HexMesh::Build(std::move(d));
}

}  // namespace tetopt
