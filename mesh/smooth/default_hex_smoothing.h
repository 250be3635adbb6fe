// The default hex pipeline: what `tetopt improve` does to a hex mesh when
// no --smooth is given. Laplacian smoothing fixes the distribution cheaply
// but lowers the worst corners; the minimax smoother raises the worst but,
// run on every vertex, spreads mediocre corners (docs/HEX.md has the
// measurements). So: three Laplacian passes; six passes of the minimax
// smoother (maxmin scaled Jacobian) on the vertices of the hexes still
// below a scaled Jacobian of 0.3 only; then three smart Laplacian passes,
// which take back Laplacian's gains wherever that lowers no local minimum.
#pragma once

#include <vector>

#include "mesh/smooth/smooth_options.h"

namespace tetopt {

/// The default hex smoothing stages, on `threads` threads (>= 1: the
/// coloured schedule; 0: serial).
std::vector<HexSmoothOptions> DefaultHexSmoothing(int threads);

}  // namespace tetopt
