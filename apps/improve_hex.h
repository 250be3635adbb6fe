// `tetopt improve` on a hex mesh: smoothing only (there is no hex
// swapping), with the same options, progress lines and JSON report layout
// as the tet pipeline.
#pragma once

#include <string>

#include "apps/smooth_args.h"
#include "mesh/core/hex_mesh.h"
#include "mesh/core/run_limits.h"

namespace tetopt::app {

struct HexImproveArgs {
  std::string input, output;
  std::string json;    ///< report path, "-" for stdout, empty for none
  SmoothArgs smoothing;        ///< smoothing.spec e.g. "opt:maxmin-scaled-jacobian"; empty: none
  int threads = 1;             ///< smoothing threads (>= 1: the coloured schedule, as for tets)
  StopCheck* stop = nullptr;   ///< --time-limit, --max-memory and Ctrl-C; may be null
  bool save_on_interrupt = false;  ///< --on-interrupt save
};

/// Smooths `mesh` (read from a.input) and writes it to a.output. Throws
/// tetopt::Error for a tet criterion or a bad option. A stop by a limit
/// still writes the mesh; a Ctrl-C writes it only with save_on_interrupt,
/// and then throws ExitStatus{130}.
void RunImproveHex(HexMesh mesh, const HexImproveArgs& a);

}  // namespace tetopt::app
