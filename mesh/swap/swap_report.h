// One swap stage as JSON, the layout shared by `tetopt improve` and
// `tetopt study` reports.
#pragma once

#include <string>

#include "mesh/swap/swap.h"

namespace tetopt {

/// The stage as one JSON object with the keys criterion, swaps (per kind:
/// 2-3, 3-2, 2-2, 4-4), total_swaps, passes, faces_tried, seconds and
/// termination. Scripts depend on these keys.
std::string SwapStageJson(const SwapStageSummary& stage, int indent = 2);

}  // namespace tetopt
