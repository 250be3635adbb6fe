// The smoothing flags of `tetopt improve` and their parsing, shared by the
// tet and hex paths: one set of flags, one set of messages.
#pragma once

#include <string>

#include "mesh/core/error.h"
#include "mesh/smooth/smooth_options.h"

namespace tetopt::app {

struct SmoothArgs {
  std::string spec;  ///< --smooth, e.g. "opt:maxmin-sine"; empty: no smoothing
  int passes = SmoothOptions{}.passes;
  std::string order = ToString(SmoothOptions{}.order);
  std::string opt_start = ToString(SmoothOptions{}.opt_start);
  double min_pass_improvement = SmoothOptions{}.min_pass_improvement;
  double sharpness = SmoothCeresOptions{}.sharpness;
};

/// SmoothOptions or HexSmoothOptions from the flags, smoothing on `threads`
/// threads (>= 1: the coloured schedule). `smoothers` lists the valid
/// --smooth values for the message. Throws Error naming the bad flag.
template <typename Options>
Options ParseSmoothArgs(const SmoothArgs& a, int threads, const std::string& smoothers) {
  Options o;
  if (!FromString(a.spec, &o.spec)) throw Error("unknown smoother '" + a.spec + "' in --smooth (" + smoothers + ")");
  if (!FromString(a.order, &o.order))
    throw Error("unknown order '" + a.order + "' in --order (mesh, worst-first)");
  if (!FromString(a.opt_start, &o.opt_start))
    throw Error("unknown start '" + a.opt_start + "' in --opt-start (current, laplacian)");
  if (a.passes < 0) throw Error("--passes must be >= 0");
  o.passes = a.passes;
  o.min_pass_improvement = a.min_pass_improvement;
  o.ceres.sharpness = a.sharpness;
  o.threads = threads;
  return o;
}

}  // namespace tetopt::app
