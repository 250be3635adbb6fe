#include "mesh/swap/swap_report.h"

#include <nlohmann/json.hpp>

namespace tetopt {

std::string SwapStageJson(const SwapStageSummary& stage, int indent) {
  nlohmann::ordered_json swaps;
  for (int k = 0; k < kNumFlipKinds; ++k) swaps[ToString(static_cast<FlipKind>(k))] = stage.swaps[k];
  nlohmann::ordered_json j;
  j["criterion"] = ToString(stage.criterion);
  j["swaps"] = std::move(swaps);
  j["total_swaps"] = stage.TotalSwaps();
  j["passes"] = stage.passes;
  j["faces_tried"] = stage.faces_tried;
  j["near_coplanar_swaps"] = stage.near_coplanar_swaps;
  nlohmann::ordered_json outcomes;
  for (int k = 0; k < kNumFlipResults; ++k) outcomes[ToString(static_cast<FlipResult>(k))] = stage.outcomes[k];
  j["outcomes"] = std::move(outcomes);
  j["volume_change"] = stage.volume_change;
  j["volume_moved"] = stage.volume_moved;
  j["seconds"] = stage.seconds;
  j["termination"] = ToString(stage.termination);
  return j.dump(indent);
}

}  // namespace tetopt
