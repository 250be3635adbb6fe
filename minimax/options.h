// Tolerances and limits of the nonsmooth minimax solver (minimax/solver.h).
//
// Tolerances on values are relative to max(1, |phi|): absolute for values
// below one, relative above, so that both quality measures in [0, 1] and
// test functions of size 1e3 behave. Tolerances on gradients are relative to
// the largest active gradient, so they do not depend on the units of x.
#pragma once

#include <string_view>

namespace tetopt::minimax {

/// Where the slopes g_j . d of the inactive functions along the search
/// direction d come from, for the step prediction.
enum class SlopeSource {
  /// Analytic gradients of every inactive function (the paper's first-order
  /// Taylor models). Costs m - |A| extra gradients per iteration.
  kAnalytic,
  /// Forward differences of the values along d. Costs one extra Values call
  /// per iteration and no inactive gradients; slopes are accurate to about
  /// 1e-8 relative, which only affects the initial trial step.
  kForwardDifference,
};

/// Stable lower-case name, e.g. "analytic".
inline const char* ToString(SlopeSource s) {
  switch (s) {
    case SlopeSource::kAnalytic: return "analytic";
    case SlopeSource::kForwardDifference: return "forward_difference";
  }
  return "unknown";
}

/// Parses a name written by ToString. Returns false (and leaves *s alone)
/// for any other string.
inline bool FromString(std::string_view name, SlopeSource* s) {
  for (SlopeSource candidate : {SlopeSource::kAnalytic, SlopeSource::kForwardDifference}) {
    if (name == ToString(candidate)) {
      *s = candidate;
      return true;
    }
  }
  return false;
}

/// How the first-order mode shortens a trial step that gains less than
/// Options::acceptance_ratio of its linear prediction.
enum class StepSearch {
  /// The paper's rule: halve while the half step gains more.
  kHalving,
  /// Fit a parabola to the gain along the direction and try its peak once;
  /// keep the step when the peak lies beyond it (gain at least half the
  /// prediction). Each search starts from the predicted step times twice
  /// the fraction of the last prediction that was accepted (at most all of
  /// it), since a patch's linear models overshoot by a similar factor from
  /// one iteration to the next. Fewer trial points per iteration.
  kParabolic,
};

/// Stable lower-case name, e.g. "parabolic".
inline const char* ToString(StepSearch s) {
  switch (s) {
    case StepSearch::kHalving: return "halving";
    case StepSearch::kParabolic: return "parabolic";
  }
  return "unknown";
}

/// Parses a name written by ToString. Returns false (and leaves *s alone)
/// for any other string.
inline bool FromString(std::string_view name, StepSearch* s) {
  for (StepSearch candidate : {StepSearch::kHalving, StepSearch::kParabolic}) {
    if (name == ToString(candidate)) {
      *s = candidate;
      return true;
    }
  }
  return false;
}

/// The algorithm Solver<P> runs.
enum class Method {
  /// The paper's first-order method: the direction is the min-norm point of
  /// the hull of the active gradients, the step comes from linear models.
  kFirstOrder,
  /// Sequential quadratic programming with a damped BFGS approximation of the
  /// Hessian of the Lagrangian (minimax/quasi_newton.h): superlinear on
  /// curved kinks, at the price of all m gradients per iteration.
  kQuasiNewton,
};

/// Stable lower-case name, e.g. "quasi_newton".
inline const char* ToString(Method m) {
  switch (m) {
    case Method::kFirstOrder: return "first_order";
    case Method::kQuasiNewton: return "quasi_newton";
  }
  return "unknown";
}

/// Parses a name written by ToString. Returns false (and leaves *m alone)
/// for any other string.
inline bool FromString(std::string_view name, Method* m) {
  for (Method candidate : {Method::kFirstOrder, Method::kQuasiNewton}) {
    if (name == ToString(candidate)) {
      *m = candidate;
      return true;
    }
  }
  return false;
}

/// Options of Solver<P>. Every field has a working default.
struct Options {
  /// The algorithm; the first-order method is the paper's and the default.
  Method method = Method::kFirstOrder;
  /// f_i is active when f_i <= phi + active_tolerance * max(1, |phi|).
  double active_tolerance = 1e-8;
  /// Maximum number of accepted steps; reaching it gives kMaxIterations.
  int max_iterations = 500;
  /// Smallest trial step length |dx|, relative to max(1, |x|), in units of x.
  /// Halving below it without any improvement gives kStepTooSmall.
  double min_step = 1e-12;
  /// An accepted step that raises phi by less than
  /// improvement_tolerance * max(1, |phi|) ends the solve (kSmallImprovement).
  double improvement_tolerance = 1e-14;
  /// Kuhn-Tucker test: |d| <= kkt_tolerance * max_{i in A} |g_i|, where d is
  /// the min-norm point of the hull of the active gradients g_i.
  double kkt_tolerance = 1e-9;
  /// A trial step is accepted when the actual improvement is at least this
  /// fraction of the linear prediction (the paper uses 0.9).
  double acceptance_ratio = 0.9;
  /// Step multiplier a (x += a d, a in units of x^2 / f) of the first trial
  /// when no inactive linear model meets the active one along d. Later such
  /// trials start from the last step accepted in that case; either way an
  /// accepted trial is doubled while the gain grows, so this only sets the
  /// cost of the first search, not its result.
  double unbounded_step = 1.0;
  /// Stopping tolerance of the min-norm QP, relative to |d|^2.
  double hull_tolerance = 1e-12;
  /// Source of the inactive slopes for the step prediction (first order only).
  SlopeSource slopes = SlopeSource::kAnalytic;
  /// How a trial step that fails the acceptance test is shortened (first
  /// order only); the paper halves.
  StepSearch step_search = StepSearch::kHalving;

  // Quasi-Newton mode only (Method::kQuasiNewton). max_iterations,
  // improvement_tolerance, kkt_tolerance and min_step apply to it as well.

  /// Armijo fraction: a step alpha d is accepted when F falls by at least
  /// this times alpha times the decrease the linear model predicts.
  double armijo = 1e-4;
  /// Stop (kKuhnTucker) when the QP predicts a decrease of the max function
  /// below this times max(1, |phi|), and also when
  /// |sum l_i g_i| <= kkt_tolerance max |g_i| with the complementarity
  /// sum l_i (f_i - phi) below this times max(1, |phi|).
  double predicted_tolerance = 1e-14;
  /// Try a second-order correction (the QP again with the values of the
  /// rejected full step) before backtracking: Maratos effect.
  bool second_order_correction = true;
  /// Powell's damping threshold: y is blended with B s until
  /// s.y >= damping s.B s, which keeps B positive definite.
  double damping = 0.2;
};

}  // namespace tetopt::minimax
