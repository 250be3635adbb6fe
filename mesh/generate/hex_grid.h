// A perturbed structured hex grid in the unit cube, or bent into a sector
// of an annulus: the test meshes of hex smoothing (`tetopt generate
// hexgrid`).
#pragma once

#include <cstdint>

#include "mesh/core/hex_mesh.h"

namespace tetopt {

struct HexGridOptions {
  /// Hexes per side: the grid has n^3 hexes and (n + 1)^3 vertices, spacing h = 1 / n.
  int n = 10;
  /// Interior vertices move by d * h, each coordinate of d uniform in
  /// [-perturb, perturb] (a cube of half-width perturb * h). Boundary
  /// vertices stay on the grid. 0 gives the regular grid.
  double perturb = 0.0;
  /// 0: the unit cube. In (0, 1]: the grid is first bent around the z axis,
  /// (x, y, z) -> (r cos t, r sin t, z) with r = 0.5 + x and t = bend * (pi / 2) * y:
  /// a sector of the annulus 0.5 <= r <= 1.5 spanning `bend` quarter turns.
  /// There the Laplacian fixed point is no longer the bent regular grid.
  double bend = 0.0;
  /// Random seed (same seed, same mesh).
  std::uint64_t seed = 1;
  /// Draws per vertex: a displacement that would give a corner of a hex
  /// around the vertex a Jacobian <= 0 (exact predicate, with the vertices
  /// displaced so far) is drawn again; after this many the vertex stays put.
  int max_draws = 100;
};

struct HexGridSummary {
  std::int64_t interior_vertices = 0;
  std::int64_t redraws = 0;   ///< displacements drawn again because they inverted a corner
  std::int64_t unmoved = 0;   ///< interior vertices left on the grid after max_draws draws
};

/// Generates the grid. Vertices are visited in index order (x fastest, then
/// y, then z), so the mesh is valid by construction: every hex has positive
/// corner Jacobians. Boundary quads carry no tags. Throws tetopt::Error for
/// n < 1, n > 1000, perturb outside [0, 0.5), or bend outside [0, 1].
HexMesh GenerateHexGrid(const HexGridOptions& options, HexGridSummary* summary = nullptr);

}  // namespace tetopt
