// Damped BFGS approximation B of a Hessian (here: of the Lagrangian of a
// minimax problem), with Powell's damping so that B stays positive definite
// even when the curvature s . y along a step is negative, as it is across a
// kink. B is kept as a dense N x N matrix and factored by Cholesky when
// asked; all storage is fixed-size, so nothing allocates.
#pragma once

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace tetopt::minimax {

template <int N>
class DampedBfgs {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;

  /// B = I, and the next Update first rescales it to the curvature seen
  /// (y.y / s.y), which makes the iteration independent of the units of x
  /// and f from the second step on.
  void Reset() {
    b_.setIdentity();
    scaled_ = false;
  }

  /// Powell-damped BFGS update with the step s and gradient change y.
  /// `damping` in (0, 1): y is blended with B s until s.y >= damping s.B s.
  /// Skipped (returns false) when s or the damped curvature vanishes.
  bool Update(const Vector& s, Vector y, double damping) {
    const double ss = s.squaredNorm();
    if (!(ss > 0.0) || !y.allFinite()) return false;
    if (!scaled_) {
      const double sy = s.dot(y);
      const double yy = y.squaredNorm();
      if (sy > 0.0 && yy > 0.0) b_ = Matrix::Identity() * (yy / sy);
      scaled_ = true;
    }
    bs_.noalias() = b_ * s;
    const double sbs = s.dot(bs_);
    double sy = s.dot(y);
    if (!(sbs > 0.0)) return false;
    if (sy < damping * sbs) {
      const double theta = (1.0 - damping) * sbs / (sbs - sy);
      y = theta * y + (1.0 - theta) * bs_;
      sy = s.dot(y);
    }
    if (!(sy > 0.0)) return false;
    b_.noalias() += y * y.transpose() / sy;
    b_.noalias() -= bs_ * bs_.transpose() / sbs;
    return true;
  }

  /// B *= factor (factor > 0).
  void Scale(double factor) { b_ *= factor; }

  /// Cholesky factor L of B + shift I = L L^T (shift >= 0, units of B).
  /// Returns false (and resets B to the identity times its mean diagonal)
  /// if B lost definiteness to rounding.
  bool Factor(double shift = 0.0) {
    shifted_ = b_;
    shifted_.diagonal().array() += shift;
    llt_.compute(shifted_);
    if (llt_.info() == Eigen::Success) return true;
    const double mean = b_.diagonal().cwiseAbs().mean();
    b_ = Matrix::Identity() * (std::isfinite(mean) && mean > 0.0 ? mean : 1.0);
    shifted_ = b_;
    shifted_.diagonal().array() += shift;
    llt_.compute(shifted_);
    return false;
  }

  /// L^-1 g: a gradient in the metric where B is the identity.
  void ToMetric(const Vector& g, Vector* u) const {
    *u = g;
    llt_.matrixL().solveInPlace(*u);
  }

  /// L^-T e: a step back from that metric.
  void FromMetric(const Vector& e, Vector* d) const {
    *d = e;
    llt_.matrixU().solveInPlace(*d);
  }

  const Matrix& B() const { return b_; }

 private:
  Matrix b_ = Matrix::Identity();
  Matrix shifted_ = Matrix::Identity();
  Vector bs_ = Vector::Zero();
  Eigen::LLT<Matrix> llt_{N};
  bool scaled_ = false;
};

}  // namespace tetopt::minimax
