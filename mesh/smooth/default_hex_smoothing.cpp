#include "mesh/smooth/default_hex_smoothing.h"

namespace tetopt {

std::vector<HexSmoothOptions> DefaultHexSmoothing(int threads) {
  HexSmoothOptions lap;
  lap.spec = {SmoothMethod::kLaplacian, quality::HexCriterion::kMaxMinScaledJacobian};
  lap.passes = 3;
  HexSmoothOptions opt;
  opt.spec = {SmoothMethod::kOptimize, quality::HexCriterion::kMaxMinScaledJacobian};
  opt.passes = 3;
  opt.focus_below = 0.25;
  opt.solver.max_iterations = 15;
  HexSmoothOptions smart;
  smart.spec = {SmoothMethod::kSmartLaplacian, quality::HexCriterion::kMaxMinScaledJacobian};
  smart.passes = 3;
  for (HexSmoothOptions* o : {&lap, &opt, &smart}) o->threads = threads;
  return {lap, opt, smart};
}

}  // namespace tetopt
