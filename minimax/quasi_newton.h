// The quasi-Newton (SQP) mode of the minimax solver, Method::kQuasiNewton.
// Written for F(x) = max_i h_i(x) with h_i = -f_i, so that maximizing
// phi = min_i f_i is minimizing F. Each iteration, after Han, Powell and
// Conn-Li:
//  1. Direction: (d, t) minimizing 1/2 d^T B d + t subject to
//     h_i - F + g_i . d <= t for all i (MinimaxQp in the metric of B, where
//     g_i = grad h_i). Its multipliers l_i >= 0, sum 1, weight the pieces.
//  2. Kuhn-Tucker: stop when the QP predicts a decrease -t below tolerance,
//     or when |sum l_i g_i| is small and the complementarity
//     sum l_i (F - h_i) vanishes.
//  3. Line search on F itself: accept alpha d when F falls by at least
//     armijo alpha |t|. If the full step fails, a second-order correction
//     (the QP again, its constants replaced by h_i(x + d) - g_i . d, which
//     bends the step along the curved kink) is tried once before halving:
//     without it the Maratos effect rejects full steps near the solution.
//  4. B: damped BFGS (Powell) on s = x+ - x and the change of the gradient
//     of the Lagrangian, y = sum l_i (g_i(x+) - g_i(x)).
//  5. A refused full step (an infeasible point, or a non-finite value) means
//     the QP model, which knows nothing of what refused it, overshot. That
//     iteration is the paper's first-order one instead (FirstOrderStep):
//     halving along the QP direction would end on the fence wherever the
//     direction crosses it, not where the fence meets the ridge of pieces.
// Every iteration computes all m gradients, once, at the new point.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "minimax/bfgs.h"
#include "minimax/minimax_qp.h"
#include "minimax/options.h"
#include "minimax/problem.h"
#include "minimax/summary.h"
#include "minimax/termination.h"

namespace tetopt::minimax {

/// The quasi-Newton mode. Holds a workspace sized for the largest m seen;
/// after the first Solve with a given m it allocates nothing. Use it through
/// Solver<P> with Options::method = Method::kQuasiNewton.
template <Problem P>
class QuasiNewton {
 public:
  using Vector = VectorOf<P>;
  static constexpr int N = P::kDim;

  /// Maximizes min_i f_i from x (overwritten by the best point found).
  Summary Solve(const P& problem, Vector& x, const Options& options) {
    Summary summary;
    const int m = problem.NumFunctions();
    if (m < 1) return InfeasibleStart(summary);
    Reserve(m);
    double big_f = Evaluate(problem, x, h_.data(), m, summary);
    if (std::isnan(big_f)) return InfeasibleStart(summary);
    summary.initial_value = -big_f;
    bfgs_.Reset();
    shift_ = 0.0;
    ComputeGradients(problem, x, m, gradients_.data(), summary);

    for (;;) {
      if (summary.iterations >= options.max_iterations) {
        summary.termination = Termination::kMaxIterations;
        break;
      }
      const double unit = std::max(1.0, std::abs(big_f));
      bfgs_.Factor(shift_);
      for (int i = 0; i < m; ++i) {
        bfgs_.ToMetric(gradients_[i], &u_[i]);
        c_[i] = h_[i] - big_f;
      }
      const QpStatus status = qp_.Solve(u_.data(), c_.data(), m);
      const double level = qp_.Level();  // Predicted change of F, <= 0.
      bfgs_.FromMetric(qp_.Step(), &d_);
      SaveMultipliers();
      if (!(-level > options.predicted_tolerance * unit) || Stationary(options, big_f)) {
        summary.termination = Termination::kKuhnTucker;
        break;
      }
      if (status == QpStatus::kDegenerate && !(level < 0.0)) {
        summary.termination = Termination::kStepTooSmall;
        break;
      }
      const double d_norm = d_.norm();
      if (!std::isfinite(d_norm) || !(d_norm > 0.0)) {
        summary.termination = Termination::kStepTooSmall;
        break;
      }
      const double min_alpha = options.min_step * std::max(1.0, x.norm()) / d_norm;
      double trial_f = 0.0;
      double alpha = 1.0;
      if (!LineSearch(problem, x, level, min_alpha, m, options, &trial_f, &alpha, summary)) {
        summary.termination = Termination::kStepTooSmall;
        break;
      }
      if (!fell_back_) AdaptShift(alpha, (big_f - trial_f) / -level, d_norm);
      // trial_x_ and trial_h_ hold the accepted point.
      ComputeGradients(problem, trial_x_, m, new_gradients_.data(), summary);
      Vector y = Vector::Zero();
      for (int k = 0; k < support_size_; ++k) {
        const int i = support_[k];
        y += support_weight_[k] * (new_gradients_[i] - gradients_[i]);
      }
      bfgs_.Update(trial_x_ - x, y, options.damping);
      x = trial_x_;
      std::swap(h_, trial_h_);
      std::swap(gradients_, new_gradients_);
      const double gain = big_f - trial_f;
      big_f = trial_f;
      ++summary.iterations;
      if (gain < options.improvement_tolerance * std::max(1.0, std::abs(big_f))) {
        summary.termination = Termination::kSmallImprovement;
        break;
      }
    }
    summary.final_value = -big_f;
    const double threshold =
        big_f - options.active_tolerance * std::max(1.0, std::abs(big_f));
    summary.active_set_size = static_cast<int>(
        std::count_if(h_.begin(), h_.begin() + m, [threshold](double h) { return h >= threshold; }));
    return summary;
  }

 private:
  static Summary InfeasibleStart(Summary summary) {
    summary.initial_value = summary.final_value = -std::numeric_limits<double>::infinity();
    summary.termination = Termination::kInfeasibleStart;
    return summary;
  }

  /// Turns the f_i into h_i = -f_i in place; returns max_i h_i, or NaN if a
  /// value is not finite.
  static double Negate(double* h, int m) {
    double big_f = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < m; ++i) {
      h[i] = -h[i];
      if (!std::isfinite(h[i])) return std::numeric_limits<double>::quiet_NaN();
      big_f = std::max(big_f, h[i]);
    }
    return big_f;
  }

  void Reserve(int m) {
    if (static_cast<int>(h_.size()) >= m) return;
    h_.resize(m);
    trial_h_.resize(m);
    probe_h_.resize(m);
    c_.resize(m);
    all_.resize(m);
    for (int i = 0; i < m; ++i) all_[i] = i;
    gradients_.resize(m);
    new_gradients_.resize(m);
    u_.resize(m);
  }

  /// All m gradients of h = -f at `point` into g.
  void ComputeGradients(const P& problem, const Vector& point, int m, Vector* g,
                        Summary& summary) {
    problem.Gradients(point, all_.data(), m, g);
    summary.gradient_evaluations += m;
    for (int i = 0; i < m; ++i) g[i] = -g[i];
  }

  /// Levenberg-style shift of B for the next QP. Where the Lagrangian has
  /// little or negative curvature, damped BFGS leaves B small along the step
  /// and the QP step far too long, so every line search backtracks. A step
  /// cut to alpha d raises the curvature along d by 1/alpha (as if B had
  /// been that much stiffer). A full step releases the shift by how well
  /// the model predicted it: tenfold when it gained 3/4 of the prediction,
  /// twofold from 1/4, not at all below (releasing it at once makes the
  /// steps along a flat valley swing between too long and too short).
  void AdaptShift(double alpha, double ratio, double d_norm) {
    if (alpha >= 1.0) {
      if (ratio >= 0.75) {
        shift_ *= 0.1;
      } else if (ratio >= 0.25) {
        shift_ *= 0.5;
      }
      // The linear model predicts -t = -g.d, the quadratic one -(t + d.B.d/2):
      // a step that gains nearly all of -t met far less curvature than B
      // holds, which damped BFGS unlearns only one direction at a time (on
      // affine pieces it never sees curvature at all). Soften B as a whole.
      if (ratio >= 0.9 && shift_ == 0.0) bfgs_.Scale(0.25);
      if (shift_ < 1e-12 * bfgs_.B().diagonal().mean()) shift_ = 0.0;
      return;
    }
    bs_.noalias() = bfgs_.B() * d_;
    const double curvature = d_.dot(bs_) / (d_norm * d_norm) + shift_;
    shift_ += (1.0 / alpha - 1.0) * curvature;
  }

  /// Keeps the QP's working set and multipliers, which a second-order
  /// correction overwrites, for the Lagrangian and the BFGS update.
  void SaveMultipliers() {
    support_size_ = qp_.WorkingSize();
    for (int k = 0; k < support_size_; ++k) {
      support_[k] = qp_.WorkingIndex(k);
      support_weight_[k] = qp_.Multiplier(k);
    }
  }

  /// |sum l_i g_i| <= kkt_tolerance max |g_i| over the support, with the
  /// complementarity sum l_i (F - h_i) below tolerance.
  bool Stationary(const Options& options, double big_f) const {
    Vector lagrangian = Vector::Zero();
    double largest = 0.0;
    double complementarity = 0.0;
    for (int k = 0; k < support_size_; ++k) {
      const int i = support_[k];
      lagrangian += support_weight_[k] * gradients_[i];
      largest = std::max(largest, gradients_[i].norm());
      complementarity += support_weight_[k] * (big_f - h_[i]);
    }
    return lagrangian.norm() <= options.kkt_tolerance * largest &&
           complementarity <= options.predicted_tolerance * std::max(1.0, std::abs(big_f));
  }

  /// h = -f at `point` into h; returns max h, or NaN when the point is
  /// infeasible or a value is not finite.
  double Evaluate(const P& problem, const Vector& point, double* h, int m, Summary& summary) {
    if constexpr (HasFusedEvaluation<P>) {
      double phi;
      if (!problem.EvaluateIfFeasible(point, h, &phi)) return std::numeric_limits<double>::quiet_NaN();
      ++summary.function_evaluations;
      for (int i = 0; i < m; ++i) h[i] = -h[i];
      return -phi;  // NaN stays NaN
    } else if constexpr (HasFeasibility<P>) {
      if (!problem.IsFeasible(point)) return std::numeric_limits<double>::quiet_NaN();
    }
    problem.Values(point, h);
    ++summary.function_evaluations;
    return Negate(h, m);
  }

  /// Armijo search on F along d_ from x, with one second-order correction
  /// when the full step fails. On success the point is in trial_x_, its h in
  /// trial_h_ and F there in *trial_f.
  bool LineSearch(const P& problem, const Vector& x, double level, double min_alpha, int m,
                  const Options& options, double* trial_f, double* accepted_alpha,
                  Summary& summary) {
    *accepted_alpha = 1.0;
    fell_back_ = false;
    const double big_f = *std::max_element(h_.begin(), h_.begin() + m);
    trial_x_ = x + d_;
    double f_trial = Evaluate(problem, trial_x_, trial_h_.data(), m, summary);
    if (std::isnan(f_trial)) {
      fell_back_ = true;
      return FirstOrderStep(problem, x, big_f, m, options, trial_f, summary);
    }
    if (f_trial <= big_f + options.armijo * level) {
      *trial_f = f_trial;
      return true;
    }
    if (options.second_order_correction && std::isfinite(f_trial)) {
      // Constants h_i(x + d) - g_i . d: the QP linearized at x but with the
      // curvature of each piece along d put back (g_i . d = u_i . e).
      const Vector& e = qp_.Step();
      for (int i = 0; i < m; ++i) c_[i] = trial_h_[i] - big_f - u_[i].dot(e);
      qp_.Solve(u_.data(), c_.data(), m);
      bfgs_.FromMetric(qp_.Step(), &correction_);
      probe_x_ = x + correction_;
      const double f_probe = Evaluate(problem, probe_x_, probe_h_.data(), m, summary);
      if (f_probe <= big_f + options.armijo * level) {
        std::swap(trial_x_, probe_x_);
        std::swap(trial_h_, probe_h_);
        *trial_f = f_probe;
        return true;
      }
    }
    for (double alpha = 0.5; alpha >= min_alpha; alpha *= 0.5) {
      trial_x_ = x + alpha * d_;
      f_trial = Evaluate(problem, trial_x_, trial_h_.data(), m, summary);
      if (f_trial <= big_f + options.armijo * alpha * level) {
        *trial_f = f_trial;
        *accepted_alpha = alpha;
        return true;
      }
    }
    return false;
  }

  /// The paper's first-order iteration, after a refused full QP step. The
  /// direction is minus the min-norm point of the hull of the active
  /// gradients (the QP with B = I and the active pieces only), which lowers
  /// every active piece at a rate of at least its squared norm. The first
  /// trial step ends where the first inactive piece's linear model meets the
  /// active one, or, if none does, has the QP step's length; it is halved
  /// until F falls by armijo times the linear prediction. On success the
  /// point is in trial_x_, its h in trial_h_ and F there in *trial_f.
  bool FirstOrderStep(const P& problem, const Vector& x, double big_f, int m, const Options& options,
                      double* trial_f, Summary& summary) {
    const double threshold = big_f - options.active_tolerance * std::max(1.0, std::abs(big_f));
    int count = 0;
    for (int i = 0; i < m; ++i) {
      if (!(h_[i] >= threshold)) continue;
      u_[count] = gradients_[i];  // the QP's metric data is not needed again this iteration
      c_[count] = 0.0;
      ++count;
    }
    qp_.Solve(u_.data(), c_.data(), count);
    const Vector direction = qp_.Step();
    double rate = std::numeric_limits<double>::infinity();
    for (int k = 0; k < count; ++k) rate = std::min(rate, -u_[k].dot(direction));
    const double norm = direction.norm();
    if (!(rate > 0.0) || !std::isfinite(norm)) return false;
    double a = std::numeric_limits<double>::infinity();
    for (int i = 0; i < m; ++i) {
      if (h_[i] >= threshold) continue;
      const double slope = gradients_[i].dot(direction);
      if (slope > -rate) a = std::min(a, (big_f - h_[i]) / (slope + rate));
    }
    if (!std::isfinite(a)) a = d_.norm() / norm;
    const double min_a = options.min_step * std::max(1.0, x.norm()) / norm;
    for (; a >= min_a; a *= 0.5) {
      trial_x_ = x + a * direction;
      const double f = Evaluate(problem, trial_x_, trial_h_.data(), m, summary);
      if (f <= big_f - options.armijo * a * rate) {
        *trial_f = f;
        return true;
      }
    }
    return false;
  }

  std::vector<double> h_;        ///< h = -f at x.
  std::vector<double> trial_h_;  ///< h at trial_x_.
  std::vector<double> probe_h_;  ///< h at probe_x_ (the corrected step).
  std::vector<double> c_;        ///< QP constants h_i - F.
  std::vector<int> all_;         ///< 0 ... m-1, for Gradients.
  std::vector<Vector> gradients_;      ///< grad h_i at x.
  std::vector<Vector> new_gradients_;  ///< grad h_i at the accepted point.
  std::vector<Vector> u_;              ///< L^-1 grad h_i.
  std::array<int, N + 1> support_{};
  std::array<double, N + 1> support_weight_{};
  int support_size_ = 0;
  Vector d_ = Vector::Zero();
  Vector bs_ = Vector::Zero();
  double shift_ = 0.0;  ///< Added to the diagonal of B in the QP (AdaptShift).
  bool fell_back_ = false;  ///< The last LineSearch took a FirstOrderStep.
  Vector correction_ = Vector::Zero();
  Vector trial_x_ = Vector::Zero();
  Vector probe_x_ = Vector::Zero();
  DampedBfgs<N> bfgs_;
  MinimaxQp<N> qp_;
};

}  // namespace tetopt::minimax
