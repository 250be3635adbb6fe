#include "mesh/swap/swap_context.h"

#include <algorithm>
#include <cmath>

namespace tetopt {

SwapContext::SwapContext(const TetMesh& mesh, const CoplanarRules& rules, double reference_volume,
                         double volume_change)
    : rules_(rules),
      constraints_(mesh),
      facets_(mesh, rules.tolerance),
      fixed_(mesh.BoundaryVertexFlags()),
      reference_volume_(reference_volume > 0.0 ? reference_volume : mesh.Volume()),
      volume_change_(volume_change),
      budget_(std::max(rules.volume_budget * reference_volume_,
                       rules.budget_within_rounding ? facets_.NoiseVolume() : 0.0)) {}

bool SwapContext::WithinBudget(double change) const { return std::abs(volume_change_ + change) <= budget_; }

void SwapContext::Spend(double change) {
  volume_change_ += change;
  volume_moved_ += std::abs(change);
}

}  // namespace tetopt
