// Nonsmooth local maximization of phi(x) = min_i f_i(x), for smooth f_i with
// analytic gradients: the optimization-based smoothing method of Freitag and
// Ollivier-Gooch, "A Comparison of Tetrahedral Mesh Improvement Techniques"
// (section 3), after the circuit-design minimax technique they cite. Each
// iteration:
//  1. Active set A: the f_i with f_i <= phi + tolerance.
//  2. Direction d: the min-norm point of the convex hull of the active
//     gradients (MinNormHull). Every active f_i rises along d at a rate of at
//     least r = min_{i in A} g_i . d >= |d|^2 (equal when the QP is exact).
//  3. Kuhn-Tucker: if d is zero within tolerance, 0 lies in the hull; stop.
//  4. Step: the first-order Taylor model f_j + a g_j . d of each inactive f_j
//     meets the active model phi + a r at a_j = (f_j - phi) / (r - g_j . d);
//     the nearest positive a_j is the initial step x + a d. (If no model
//     meets it, which the paper leaves open, the last such step is reused and
//     doubled while the gain grows.)
//  5. Acceptance: accept a if the actual gain is at least 90% of the
//     predicted gain a r, or if the gain at a / 2 would be smaller; otherwise
//     halve a, down to the minimum step. Infeasible trial points count as
//     failed steps.
//  6. Stop also when the step falls below the minimum without any gain, the
//     gain of an accepted step is below tolerance, or the iteration limit is
//     reached.
// All values are computed at every trial point; gradients only of the active
// set (plus, with SlopeSource::kAnalytic, of the inactive set for step 4).
// Options::method = Method::kQuasiNewton runs the SQP mode of
// minimax/quasi_newton.h instead.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "minimax/min_norm_hull.h"
#include "minimax/nearest_intersection.h"
#include "minimax/options.h"
#include "minimax/problem.h"
#include "minimax/quasi_newton.h"
#include "minimax/summary.h"
#include "minimax/termination.h"

namespace tetopt::minimax {

/// Maximizes min_i f_i(x) for a Problem P. Holds a workspace sized for the
/// largest number of functions seen so far: after the first Solve with a
/// given m, Solve allocates nothing (for problems whose members allocate
/// nothing). A Solver is not thread-safe; use one per thread.
template <Problem P>
class Solver {
 public:
  using Vector = VectorOf<P>;

  explicit Solver(const Options& options = {}) : options_(options) {}

  const Options& options() const { return options_; }

  /// Maximizes min_i f_i starting from x, which is overwritten by the best
  /// point found (unchanged when no step is accepted).
  Summary Solve(const P& problem, Vector& x) {
    if (options_.method == Method::kQuasiNewton) return quasi_newton_.Solve(problem, x, options_);
    Summary summary;
    const int m = problem.NumFunctions();
    if (m < 1) return InfeasibleStart(summary);
    Reserve(m);
    double phi = Evaluate(problem, x, values_.data(), m, summary);
    if (std::isnan(phi)) return InfeasibleStart(summary);
    summary.initial_value = phi;

    double last_unbounded = 0.0;  // Last step accepted without a predicted intersection.
    // The parabolic search starts from the prediction times this: twice the
    // fraction of the last prediction that was accepted, at most 1.
    double trust = 1.0;
    const bool parabolic = options_.step_search == StepSearch::kParabolic;
    for (;;) {
      if (summary.iterations >= options_.max_iterations) {
        summary.termination = Termination::kMaxIterations;
        break;
      }
      const double threshold = phi + ValueTolerance(options_.active_tolerance, phi);
      const int active = Partition(m, threshold);
      const bool analytic = options_.slopes == SlopeSource::kAnalytic;
      const int wanted = analytic ? m : active;
      problem.Gradients(x, order_.data(), wanted, gradients_.data());
      summary.gradient_evaluations += wanted;

      hull_.Solve(gradients_.data(), active, options_.hull_tolerance);
      const Vector& d = hull_.Point();
      const double d_norm = d.norm();
      if (!std::isfinite(d_norm)) {
        summary.termination = Termination::kStepTooSmall;
        break;
      }
      if (d_norm <= options_.kkt_tolerance * std::sqrt(hull_.MaxSquaredNorm())) {
        summary.termination = Termination::kKuhnTucker;
        break;
      }
      double rate = std::numeric_limits<double>::infinity();
      for (int k = 0; k < active; ++k) rate = std::min(rate, gradients_[k].dot(d));
      // A non-positive rate means d is below the QP's resolution: stationary.
      if (!(rate > 0.0)) {
        summary.termination = Termination::kKuhnTucker;
        break;
      }

      double step = analytic ? PredictFromGradients(d, rate, phi, active, m)
                             : PredictFromDifferences(problem, x, d, rate, phi, threshold, active, m, summary);
      // No predicted change of the active set: the linear model gives no
      // length scale, so start from the last step and let the search expand.
      const bool unbounded = !std::isfinite(step);
      if (unbounded) step = last_unbounded > 0.0 ? last_unbounded : options_.unbounded_step;
      const double predicted = step;
      if (parabolic && !unbounded) step *= trust;
      const double min_step = options_.min_step * std::max(1.0, x.norm()) / d_norm;
      double trial_phi = phi;
      if (!LineSearch(problem, x, d, rate, phi, min_step, m, unbounded, &step, &trial_phi,
                      summary)) {
        summary.termination = Termination::kStepTooSmall;
        break;
      }
      x = trial_x_;
      std::swap(values_, trial_);
      const double gain = trial_phi - phi;
      phi = trial_phi;
      if (unbounded) last_unbounded = step;
      if (parabolic && !unbounded) trust = std::min(1.0, 2.0 * step / predicted);
      ++summary.iterations;
      if (gain < ValueTolerance(options_.improvement_tolerance, phi)) {
        summary.termination = Termination::kSmallImprovement;
        break;
      }
    }
    summary.final_value = phi;
    summary.active_set_size = CountActive(m, phi);
    return summary;
  }

 private:
  /// A tolerance on values of phi: absolute below 1, relative above.
  static double ValueTolerance(double tolerance, double phi) {
    return tolerance * std::max(1.0, std::abs(phi));
  }

  /// min_i f_i, or NaN if any value is not finite.
  static double Phi(const double* f, int m) {
    double phi = std::numeric_limits<double>::infinity();
    for (int i = 0; i < m; ++i) {
      if (!std::isfinite(f[i])) return std::numeric_limits<double>::quiet_NaN();
      phi = std::min(phi, f[i]);
    }
    return phi;
  }

  static Summary InfeasibleStart(Summary summary) {
    summary.initial_value = summary.final_value = -std::numeric_limits<double>::infinity();
    summary.termination = Termination::kInfeasibleStart;
    return summary;
  }

  void Reserve(int m) {
    if (static_cast<int>(values_.size()) >= m) return;
    values_.resize(m);
    trial_.resize(m);
    half_.resize(m);
    order_.resize(m + 1);
    gradients_.resize(m);
  }

  /// Writes the active indices (values <= threshold) to the front of order_
  /// and the inactive ones after them, both ascending, so that a problem
  /// that shares work between neighbouring functions sees them together.
  /// Returns the number of active ones.
  /// Without branches: each index is written at the next slot, which
  /// advances only if the index belongs there (order_ has one spare slot).
  int Partition(int m, double threshold) {
    int count = 0;
    for (int i = 0; i < m; ++i) {
      order_[count] = i;
      count += values_[i] <= threshold;
    }
    const int active = count;
    for (int i = 0; i < m; ++i) {
      order_[count] = i;
      count += !(values_[i] <= threshold);
    }
    return active;
  }

  int CountActive(int m, double phi) const {
    const double threshold = phi + ValueTolerance(options_.active_tolerance, phi);
    return static_cast<int>(std::count_if(values_.begin(), values_.begin() + m,
                                          [threshold](double f) { return f <= threshold; }));
  }

  /// Nearest positive intersection of the inactive models with the active
  /// one, a_j = (f_j - phi) / (rate - s_j) over s_j < rate; infinity if none.
  double Intersection(int j, double slope, double rate, double phi, double nearest) const {
    if (!(slope < rate)) return nearest;
    return std::min(nearest, (values_[j] - phi) / (rate - slope));
  }

  double PredictFromGradients(const Vector& d, double rate, double phi, int active, int m) const {
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = active; k < m; ++k) {
      nearest = Intersection(order_[k], gradients_[k].dot(d), rate, phi, nearest);
    }
    return nearest;
  }

  /// Slopes from one extra evaluation at x + h d, with |h d| about
  /// sqrt(eps) max(1, |x|), the usual balance of truncation and rounding.
  double PredictFromDifferences(const P& problem, const Vector& x, const Vector& d, double rate,
                                double phi, double threshold, int active, int m, Summary& summary) {
    double nearest = std::numeric_limits<double>::infinity();
    if (active == m) return nearest;
    const double h =
        std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, x.norm()) / d.norm();
    trial_x_ = x + h * d;
    double probe_phi;
    if (!ValuesAt(problem, trial_x_, half_.data(), m, &probe_phi, summary)) return nearest;
    // With the slope s_j = (half_j - f_j) / h, a_j = (f_j - phi) / (rate -
    // s_j) = h (f_j - phi) / (h rate - (half_j - f_j)) over the positive
    // denominators. The parabolic search takes it in index order, without
    // branches (NearestIntersectionRatio; the inactive functions are those
    // above the active threshold). The paper's mode keeps its original
    // arithmetic, bit for bit: tuned settings and published figures (the
    // aggressive schedule's) rest on it.
    if (options_.step_search == StepSearch::kHalving) {
      for (int k = active; k < m; ++k) {
        const int j = order_[k];
        if (!std::isfinite(half_[j])) continue;
        nearest = Intersection(j, (half_[j] - values_[j]) / h, rate, phi, nearest);
      }
      return nearest;
    }
    const double nearest_ratio =
        NearestIntersectionRatio(values_.data(), half_.data(), m, threshold, h * rate, phi);
    return nearest_ratio < std::numeric_limits<double>::infinity() ? h * nearest_ratio : nearest;
  }

  /// Values at `point` into `f` and their minimum into *phi (NaN if a value
  /// is not finite); false if the point is rejected (f is then unspecified).
  bool ValuesAt(const P& problem, const Vector& point, double* f, int m, double* phi,
                Summary& summary) {
    if constexpr (HasFusedEvaluation<P>) {
      if (!problem.EvaluateIfFeasible(point, f, phi)) return false;
    } else {
      if constexpr (HasFeasibility<P>) {
        if (!problem.IsFeasible(point)) return false;
      }
      problem.Values(point, f);
      *phi = Phi(f, m);
    }
    ++summary.function_evaluations;
    return true;
  }

  /// phi at `point`, with the values in `f`, or NaN if the point is
  /// rejected or a value is not finite.
  double Evaluate(const P& problem, const Vector& point, double* f, int m, Summary& summary) {
    double phi;
    return ValuesAt(problem, point, f, m, &phi, summary) ? phi : std::numeric_limits<double>::quiet_NaN();
  }

  /// The paper's step acceptance (or the parabolic variant, Options::
  /// step_search), starting from *step. On success leaves the
  /// accepted point in trial_x_, its values in trial_, its phi in *trial_phi
  /// and the step multiplier in *step. Fails when the step would drop below
  /// min_step with no gain. With `expand` (no predicted change of the active
  /// set), a first trial that passes the test is doubled for as long as each
  /// doubling gains more: the mirror image of the halving rule.
  bool LineSearch(const P& problem, const Vector& x, const Vector& d, double rate, double phi,
                  double min_step, int m, bool expand, double* step, double* trial_phi,
                  Summary& summary) {
    double a = *step;
    trial_x_ = x + a * d;
    double phi_a = Evaluate(problem, trial_x_, trial_.data(), m, summary);
    for (;;) {
      const double gain_a = Gain(phi_a, phi);
      if (gain_a > 0.0 && gain_a >= options_.acceptance_ratio * a * rate) {
        if (expand) Expand(problem, x, d, phi, m, &a, &phi_a, summary);
        break;
      }
      // The paper halves. The parabolic search fits the active pieces along
      // d as phi + rate s - k s^2 through the trial's gain, which peaks at
      // a / (2 (1 - r)) for the gain ratio r: from r = 1/2 on that is at or
      // beyond a, so a stands; below, the next probe is that peak, kept in
      // [a / 10, a / 2] so that the search shrinks at least as fast as
      // halving (a rejected point, which tells nothing of the curvature, is
      // halved).
      const double ratio = gain_a / (a * rate);
      const bool parabolic = options_.step_search == StepSearch::kParabolic;
      if (parabolic && gain_a > 0.0 && ratio >= 0.5) break;
      const double half = parabolic && std::isfinite(gain_a)
                              ? std::clamp(a / (2.0 * (1.0 - ratio)), 0.1 * a, 0.5 * a)
                              : 0.5 * a;
      if (half < min_step) {
        if (gain_a > 0.0) break;
        return false;
      }
      half_x_ = x + half * d;
      const double phi_h = Evaluate(problem, half_x_, half_.data(), m, summary);
      if (gain_a > 0.0 && Gain(phi_h, phi) <= gain_a) break;
      a = half;
      phi_a = phi_h;
      std::swap(trial_x_, half_x_);
      std::swap(trial_, half_);
    }
    *step = a;
    *trial_phi = phi_a;
    return true;
  }

  /// Doubles an accepted step *a while that gains more (at most
  /// kMaxDoublings times, so an unbounded problem still returns).
  void Expand(const P& problem, const Vector& x, const Vector& d, double phi, int m, double* a,
              double* phi_a, Summary& summary) {
    constexpr int kMaxDoublings = 60;
    for (int k = 0; k < kMaxDoublings; ++k) {
      half_x_ = x + (2.0 * *a) * d;
      const double phi_2 = Evaluate(problem, half_x_, half_.data(), m, summary);
      if (!(Gain(phi_2, phi) > Gain(*phi_a, phi))) return;
      *a *= 2.0;
      *phi_a = phi_2;
      std::swap(trial_x_, half_x_);
      std::swap(trial_, half_);
    }
  }

  /// phi_trial - phi, or -infinity for an unusable trial point (NaN).
  static double Gain(double phi_trial, double phi) {
    return std::isnan(phi_trial) ? -std::numeric_limits<double>::infinity() : phi_trial - phi;
  }

  Options options_;
  std::vector<double> values_;     ///< f at the current x.
  std::vector<double> trial_;      ///< f at trial_x_.
  std::vector<double> half_;       ///< f at half_x_ (the next halving), or the difference probe.
  std::vector<int> order_;         ///< Active indices first, then inactive ones.
  std::vector<Vector> gradients_;  ///< gradients_[k] = grad f_{order_[k]}.
  Vector trial_x_ = Vector::Zero();
  Vector half_x_ = Vector::Zero();
  MinNormHull<P::kDim> hull_;
  QuasiNewton<P> quasi_newton_;  ///< The Method::kQuasiNewton workspace.
};

/// One-shot convenience: Solver<P>(options).Solve(problem, x).
template <Problem P>
Summary Maximize(const P& problem, VectorOf<P>& x, const Options& options = {}) {
  Solver<P> solver(options);
  return solver.Solve(problem, x);
}

}  // namespace tetopt::minimax
