// The default hex pipeline: what `tetopt improve` does to a hex mesh when
// no --smooth is given. Laplacian smoothing fixes the distribution cheaply
// but lowers the worst corners; the minimax smoother raises the worst but,
// run on every vertex, spreads mediocre corners (docs/HEX.md has the
// measurements). So, five stages: five Laplacian passes; three passes of
// the minimax smoother (maxmin scaled Jacobian, at most 15 iterations per
// vertex) on the vertices of the hexes below 0.25; three smart Laplacian
// passes, which take Laplacian moves wherever they lower no local minimum;
// eight minimax passes on the worst 0.7 % of the hexes, whatever their
// quality; one smart Laplacian pass again.
#pragma once

#include <vector>

#include "mesh/smooth/smooth_options.h"

namespace tetopt {

/// The default hex smoothing stages, on `threads` threads (>= 1: the
/// coloured schedule; 0: serial).
std::vector<HexSmoothOptions> DefaultHexSmoothing(int threads);

}  // namespace tetopt
