// The direction QP of the quasi-Newton minimax mode, in the metric where the
// Hessian approximation is the identity:
//   minimize  1/2 |e|^2 + t  over (e, t) in R^N x R
//   subject to  c_i + u_i . e <= t,  i < count.
// With B = L L^T, u_i = L^-1 g_i and d = L^-T e this is
// min 1/2 d^T B d + t s.t. c_i + g_i . d <= t, the minimax SQP subproblem.
//
// Method: a primal active-set method (Nocedal and Wright, Algorithm 16.3) on
// (e, t). It starts feasible at e = 0, t = max c_i with the largest c_i in the
// working set W, so W is never empty and the reduced Hessian is always
// positive definite. Each equality-constrained subproblem on W is solved by
// eliminating t (subtracting the first constraint of W), which leaves a small
// least-squares-like system in the differences u_w - u_w0, factored by
// column-pivoting QR. A constraint enters W only when it blocks a step in the
// null space of W, so the normals (u_i, -1) in W stay linearly independent
// and W never holds more than N + 1 constraints: duplicated and dependent
// gradients are never both in W. All storage is fixed-size: Solve never
// allocates.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/QR>

namespace tetopt::minimax {

/// How MinimaxQp::Solve ended.
enum class QpStatus {
  kOptimal,        ///< KKT point: feasible, multipliers non-negative within tolerance.
  kDegenerate,     ///< Numerically dependent working set; the last feasible point is kept.
  kMaxIterations,  ///< Iteration cap hit; the last feasible point is kept.
};

/// Stable lower-case name, e.g. "optimal".
inline const char* ToString(QpStatus s) {
  switch (s) {
    case QpStatus::kOptimal: return "optimal";
    case QpStatus::kDegenerate: return "degenerate";
    case QpStatus::kMaxIterations: return "max_iterations";
  }
  return "unknown";
}

/// Parses a name written by ToString. Returns false (and leaves *s alone)
/// for any other string.
inline bool FromString(std::string_view name, QpStatus* s) {
  for (QpStatus candidate : {QpStatus::kOptimal, QpStatus::kDegenerate, QpStatus::kMaxIterations}) {
    if (name == ToString(candidate)) {
      *s = candidate;
      return true;
    }
  }
  return false;
}

/// Solver of the minimax direction QP in R^N. Reusable; allocates nothing.
template <int N>
class MinimaxQp {
 public:
  static_assert(N >= 1, "MinimaxQp needs a fixed dimension N >= 1");
  /// At most N + 1 constraints with independent normals (u_i, -1).
  static constexpr int kMaxWorking = N + 1;
  using Vector = Eigen::Matrix<double, N, 1>;

  /// Solves the QP for u[0..count), c[0..count), count >= 1.
  QpStatus Solve(const Vector* u, const double* c, int count) {
    int first = 0;
    for (int i = 1; i < count; ++i) {
      if (c[i] > c[first]) first = i;
    }
    size_ = 1;
    working_[0] = first;
    multipliers_[0] = 1.0;
    e_.setZero();
    t_ = c[first];
    double scale = 0.0;  // Largest |u_i|, for the tolerances.
    for (int i = 0; i < count; ++i) scale = std::max(scale, u[i].norm());
    const double eps = std::numeric_limits<double>::epsilon();
    const int cap = 3 * count + 10 * kMaxWorking + 20;
    for (iterations_ = 0; iterations_ < cap; ++iterations_) {
      if (!SolveWorking(u, c)) return QpStatus::kDegenerate;
      // Step toward the minimizer on W; the first blocking constraint enters.
      const Vector pe = trial_e_ - e_;
      const double pt = trial_t_ - t_;
      double alpha = 1.0;
      int blocking = -1;
      // In exact arithmetic p is orthogonal to the normals of W and of every
      // constraint they span; rates below rounding level are such ones.
      const double noise = 1e-10 * (scale * pe.norm() + std::abs(pt));
      for (int i = 0; i < count; ++i) {
        if (InWorking(i)) continue;
        const double rate = u[i].dot(pe) - pt;
        if (!(rate > noise)) continue;
        const double slack = std::max(0.0, t_ - c[i] - u[i].dot(e_));
        if (slack < alpha * rate) {
          alpha = slack / rate;
          blocking = i;
        }
      }
      e_ += alpha * pe;
      t_ += alpha * pt;
      if (blocking >= 0) {
        if (size_ == kMaxWorking) return QpStatus::kDegenerate;
        working_[size_] = blocking;
        multipliers_[size_] = 0.0;
        ++size_;
        continue;
      }
      // At the minimizer on W: optimal unless a multiplier is negative.
      int leaving = -1;
      double lowest = -64.0 * eps * size_;
      for (int k = 0; k < size_; ++k) {
        if (trial_multipliers_[k] < lowest) {
          lowest = trial_multipliers_[k];
          leaving = k;
        }
      }
      for (int k = 0; k < size_; ++k) multipliers_[k] = trial_multipliers_[k];
      if (leaving < 0) {
        Clean();
        return QpStatus::kOptimal;
      }
      for (int k = leaving; k + 1 < size_; ++k) {
        working_[k] = working_[k + 1];
        multipliers_[k] = multipliers_[k + 1];
      }
      --size_;
    }
    Clean();
    return QpStatus::kMaxIterations;
  }

  /// The step e of the last Solve.
  const Vector& Step() const { return e_; }
  /// The level t = max_i (c_i + u_i . e) of the last Solve.
  double Level() const { return t_; }
  /// Number of constraints in the final working set (1 ... N + 1).
  int WorkingSize() const { return size_; }
  /// Index (into the arrays passed to Solve) of working constraint k.
  int WorkingIndex(int k) const { return working_[k]; }
  /// Multiplier of working constraint k: non-negative, summing to 1, with
  /// e = -sum_k multiplier_k u_{index_k} at an optimum.
  double Multiplier(int k) const { return multipliers_[k]; }
  /// Active-set iterations of the last Solve.
  int Iterations() const { return iterations_; }

 private:
  /// QR pivots below this fraction of the largest mean a dependent W.
  static constexpr double kRankThreshold = 1e-13;

  using DiffMatrix = Eigen::Matrix<double, N, Eigen::Dynamic, 0, N, N>;
  using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, N, 1>;

  bool InWorking(int i) const {
    for (int k = 0; k < size_; ++k) {
      if (working_[k] == i) return true;
    }
    return false;
  }

  /// Minimizer of 1/2 |e|^2 + t with every constraint of W an equality, into
  /// trial_e_, trial_t_ and trial_multipliers_. Subtracting constraint w0
  /// from the others leaves min 1/2 |e + u_w0|^2 subject to V^T e = -delta
  /// (V = [u_w - u_w0], delta = c_w - c_w0). With the pivoted QR
  /// V P = Q [R; 0] and z = Q^T e, the constraints fix the first k entries
  /// of z (R^T z1 = -P^T delta) and the objective the others (z2 = -(Q^T
  /// u_w0)_2); the multipliers mu = P nu of e = -(u_w0 + V mu) solve
  /// R nu = -(z1 + (Q^T u_w0)_1), and the first one is 1 - sum mu. Only
  /// orthogonal transformations touch V, so an ill-conditioned B costs
  /// accuracy once, not squared as with the normal equations.
  bool SolveWorking(const Vector* u, const double* c) {
    const Vector& base = u[working_[0]];
    const int k = size_ - 1;
    if (k == 0) {
      trial_e_ = -base;
      trial_t_ = c[working_[0]] - base.squaredNorm();
      trial_multipliers_[0] = 1.0;
      return true;
    }
    differences_.resize(N, k);
    for (int l = 0; l < k; ++l) differences_.col(l) = u[working_[l + 1]] - base;
    qr_.setThreshold(kRankThreshold);
    qr_.compute(differences_);
    if (qr_.rank() < k) return false;
    const auto& permutation = qr_.colsPermutation().indices();
    const auto r = qr_.matrixQR().topLeftCorner(k, k).template triangularView<Eigen::Upper>();
    Vector w = base;  // Q^T u_w0
    qr_.householderQ().transpose().applyThisOnTheLeft(w, workspace_);
    Vector z = -w;
    permuted_.resize(k);
    for (int l = 0; l < k; ++l) {
      const int column = permutation[l];
      permuted_[l] = -(c[working_[column + 1]] - c[working_[0]]);
    }
    r.transpose().solveInPlace(permuted_);
    z.head(k) = permuted_;
    trial_e_ = z;
    qr_.householderQ().applyThisOnTheLeft(trial_e_, workspace_);
    permuted_ = -(z.head(k) + w.head(k));
    r.solveInPlace(permuted_);
    double sum = 0.0;
    for (int l = 0; l < k; ++l) {
      trial_multipliers_[permutation[l] + 1] = permuted_[l];
      sum += permuted_[l];
    }
    trial_multipliers_[0] = 1.0 - sum;
    trial_t_ = c[working_[0]] + base.dot(trial_e_);
    for (int l = 0; l <= k; ++l) {
      if (!std::isfinite(trial_multipliers_[l])) return false;
    }
    return trial_e_.allFinite() && std::isfinite(trial_t_);
  }

  /// Zeroes rounding-level negative multipliers and renormalizes to sum 1.
  void Clean() {
    double sum = 0.0;
    for (int k = 0; k < size_; ++k) {
      multipliers_[k] = std::max(0.0, multipliers_[k]);
      sum += multipliers_[k];
    }
    if (sum > 0.0) {
      for (int k = 0; k < size_; ++k) multipliers_[k] /= sum;
    }
  }

  std::array<int, kMaxWorking> working_{};
  std::array<double, kMaxWorking> multipliers_{};
  std::array<double, kMaxWorking> trial_multipliers_{};
  int size_ = 0;
  int iterations_ = 0;
  Vector e_ = Vector::Zero();
  double t_ = 0.0;
  Vector trial_e_ = Vector::Zero();
  double trial_t_ = 0.0;
  DiffMatrix differences_;
  SmallVector permuted_;
  Eigen::Matrix<double, 1, 1> workspace_;
  Eigen::ColPivHouseholderQR<DiffMatrix> qr_{N, N};
};

}  // namespace tetopt::minimax
