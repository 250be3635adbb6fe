// A minimax problem restricted to an affine subspace: the K-dimensional
// problem u -> P(origin + basis u). Values are P's; gradients are chained,
// grad_u f = basis^T grad_x f. It lets the same solver work in the 2-D
// parameter space of a plane or the 1-D one of a line (boundary vertices
// sliding within a facet or along a segment) without P knowing.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "minimax/problem.h"

namespace tetopt::minimax {

template <Problem P, int K>
class AffineSubspace {
 public:
  static constexpr int kDim = K;
  using Vector = Eigen::Matrix<double, K, 1>;
  using Outer = VectorOf<P>;
  using Basis = Eigen::Matrix<double, P::kDim, K>;

  /// problem, origin and basis must outlive the view; `scratch` holds the
  /// outer gradients (grown on first use, then reused: no allocation).
  AffineSubspace(const P& problem, const Outer& origin, const Basis& basis, std::vector<Outer>& scratch)
      : problem_(problem), origin_(origin), basis_(basis), scratch_(scratch) {}

  /// The point of the outer space at parameters u.
  Outer Point(const Vector& u) const { return origin_ + basis_ * u; }

  int NumFunctions() const { return problem_.NumFunctions(); }
  void Values(const Vector& u, double* f) const { problem_.Values(Point(u), f); }
  void Gradients(const Vector& u, const int* which, int count, Vector* g) const {
    if (static_cast<int>(scratch_.size()) < count) scratch_.resize(count);
    problem_.Gradients(Point(u), which, count, scratch_.data());
    for (int k = 0; k < count; ++k) g[k] = basis_.transpose() * scratch_[k];
  }
  bool IsFeasible(const Vector& u) const {
    if constexpr (HasFeasibility<P>) {
      return problem_.IsFeasible(Point(u));
    } else {
      return true;
    }
  }

 private:
  const P& problem_;
  const Outer& origin_;
  const Basis& basis_;
  std::vector<Outer>& scratch_;
};

}  // namespace tetopt::minimax
