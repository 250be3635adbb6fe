#include "mesh/smooth/default_hex_smoothing.h"

#include <limits>

namespace tetopt {

std::vector<HexSmoothOptions> DefaultHexSmoothing(int threads) {
  HexSmoothOptions lap;
  lap.spec = {SmoothMethod::kLaplacian, quality::HexCriterion::kMaxMinScaledJacobian};
  lap.passes = 5;
  HexSmoothOptions opt;
  opt.spec = {SmoothMethod::kOptimize, quality::HexCriterion::kMaxMinScaledJacobian};
  opt.passes = 3;
  opt.focus_below = 0.25;
  opt.solver.max_iterations = 15;
  HexSmoothOptions smart;
  smart.spec = {SmoothMethod::kSmartLaplacian, quality::HexCriterion::kMaxMinScaledJacobian};
  smart.passes = 3;
  // The worst 0.7 % of the hexes, whatever their quality: the last corners
  // of structured grids (bent: 0.9889 to 0.9912) and of the plate (0.2542
  // to 0.2904), which the 0.25 focus does not reach.
  HexSmoothOptions worst = opt;
  worst.passes = 8;
  worst.focus_below = std::numeric_limits<double>::infinity();
  worst.focus_worst = 0.007;
  HexSmoothOptions last = smart;
  last.passes = 1;
  for (HexSmoothOptions* o : {&lap, &opt, &smart, &worst, &last}) o->threads = threads;
  return {lap, opt, smart, worst, last};
}

}  // namespace tetopt
