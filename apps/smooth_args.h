// The smoothing flags of `tetopt improve` and their parsing, shared by the
// tet and hex paths: one set of flags, one set of messages.
//
// --smooth takes one smoother or a comma-separated list of stages that run
// in order in one run, e.g. "lap,opt:maxmin-scaled-jacobian". --passes and
// --focus-below take one value for every stage, or one per stage ("3,6").
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "mesh/core/error.h"
#include "mesh/smooth/smooth_options.h"

namespace tetopt::app {

struct SmoothArgs {
  std::string spec;  ///< --smooth, e.g. "opt:maxmin-sine" or "lap,opt:maxmin-sine"; empty: no smoothing
  std::string passes = std::to_string(SmoothOptions{}.passes);  ///< --passes: one count, or one per stage
  std::string focus_below;  ///< --focus-below: empty (every vertex), one value, or one per stage ("inf": every vertex)
  std::string order = ToString(SmoothOptions{}.order);
  std::string opt_start = ToString(SmoothOptions{}.opt_start);
  std::string opt_step_search = minimax::ToString(SmoothOptions{}.solver.step_search);
  double opt_kkt_tolerance = SmoothOptions{}.solver.kkt_tolerance;
  double global_power = SmoothOptions{}.global.barrier_power;
  double min_pass_improvement = SmoothOptions{}.min_pass_improvement;
  double sharpness = SmoothCeresOptions{}.sharpness;
};

/// "a,b,c" -> {"a", "b", "c"}; "" -> {}.
inline std::vector<std::string> SplitCommas(const std::string& list) {
  std::vector<std::string> items;
  if (list.empty()) return items;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = list.find(',', start);
    items.push_back(list.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

/// The value of `flag` for each of `stages` stages: one value for all, or
/// one per stage. Throws Error otherwise.
inline std::vector<std::string> PerStage(const std::string& list, const char* flag, std::size_t stages) {
  std::vector<std::string> items = SplitCommas(list);
  if (items.size() == 1) items.assign(stages, items.front());
  if (items.size() != stages)
    throw Error(std::string(flag) + " " + list + " gives " + std::to_string(SplitCommas(list).size()) +
                " values for " + std::to_string(stages) + " smoothing stages (give one, or one per stage)");
  return items;
}

inline int ParsePasses(const std::string& s) {
  int n = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), n);
  if (error != std::errc() || end != s.data() + s.size() || s.empty())
    throw Error("--passes: '" + s + "' is not a whole number of passes");
  if (n < 0) throw Error("--passes must be >= 0");
  return n;
}

inline double ParseFocus(const std::string& s, const char* flag) {
  if (s == "inf") return std::numeric_limits<double>::infinity();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || std::isnan(v))
    throw Error(std::string(flag) + ": '" + s + "' is not a number (criterion units) or inf");
  return v;
}

/// The smoothing stages of the flags, in order, each SmoothOptions or
/// HexSmoothOptions on `threads` threads (>= 1: the coloured schedule).
/// `smoothers` lists the valid --smooth values for the message. Throws
/// Error naming the bad flag. Empty when --smooth is empty.
template <typename Options>
std::vector<Options> ParseSmoothStages(const SmoothArgs& a, int threads, const std::string& smoothers) {
  const std::vector<std::string> specs = SplitCommas(a.spec);
  const std::vector<std::string> passes = PerStage(a.passes, "--passes", std::max<std::size_t>(specs.size(), 1));
  const std::vector<std::string> focus =
      a.focus_below.empty() ? std::vector<std::string>(specs.size(), "inf")
                            : PerStage(a.focus_below, "--focus-below", specs.size());
  std::vector<Options> stages;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    Options o;
    if (!FromString(specs[k], &o.spec))
      throw Error("unknown smoother '" + specs[k] + "' in --smooth (" + smoothers + ")");
    if (!FromString(a.order, &o.order))
      throw Error("unknown order '" + a.order + "' in --order (mesh, worst-first)");
    if (!FromString(a.opt_start, &o.opt_start))
      throw Error("unknown start '" + a.opt_start + "' in --opt-start (current, laplacian)");
    if (!minimax::FromString(a.opt_step_search, &o.solver.step_search))
      throw Error("unknown step search '" + a.opt_step_search + "' in --opt-step-search (halving, parabolic)");
    if (!(a.opt_kkt_tolerance >= 0.0 && a.opt_kkt_tolerance < 1.0))
      throw Error("--opt-kkt-tolerance must be in [0, 1)");
    o.solver.kkt_tolerance = a.opt_kkt_tolerance;
    if (!(a.global_power >= 1.0 && a.global_power <= 64.0))
      throw Error("--global-power must be in [1, 64]");
    o.global.barrier_power = a.global_power;
    o.passes = ParsePasses(passes[k]);
    o.focus_below = ParseFocus(focus[k], "--focus-below");
    o.min_pass_improvement = a.min_pass_improvement;
    o.ceres.sharpness = a.sharpness;
    o.threads = threads;
    stages.push_back(o);
  }
  if (specs.empty()) ParsePasses(passes.front());  // still a bad --passes
  return stages;
}

}  // namespace tetopt::app
