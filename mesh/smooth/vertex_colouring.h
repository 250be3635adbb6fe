// Greedy vertex colouring for parallel smoothing: no two vertices of one
// colour share a tet, so a smoother can move all vertices of a colour at the
// same time (each move reads only the vertices of its own star and writes
// only its own vertex). Colours are then processed one after another.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mesh/core/hex_mesh.h"
#include "mesh/core/tet_mesh.h"

namespace tetopt {

/// Vertices grouped by colour: colour c holds
/// order[offsets[c] .. offsets[c + 1]), in the order they were given.
struct VertexColouring {
  std::vector<Index> order;
  std::vector<Index> offsets;  ///< NumColours() + 1 entries, offsets[0] = 0

  int NumColours() const { return offsets.empty() ? 0 : static_cast<int>(offsets.size()) - 1; }
  std::span<const Index> Colour(int c) const {
    return {order.data() + offsets[c], order.data() + offsets[c + 1]};
  }
};

/// Colours `vertices` greedily in the given order: each takes the smallest
/// colour that no already coloured vertex of its star has. Vertices not in
/// the list are ignored (they do not move, so they never conflict). The
/// result depends only on the list and the connectivity. Memory: one
/// Index per mesh vertex while colouring, plus the result.
VertexColouring ColourVertices(const TetMesh& mesh, const VertexIncidence& incidence,
                               std::span<const Index> vertices);
/// The same for a hex mesh: no two vertices of a colour share a hex.
VertexColouring ColourVertices(const HexMesh& mesh, const VertexIncidence& incidence,
                               std::span<const Index> vertices);

/// Number of live tet edges whose two ends have the same colour (0 for a
/// valid colouring); for tests.
std::int64_t CountColourConflicts(const TetMesh& mesh, const VertexColouring& colouring);

}  // namespace tetopt
