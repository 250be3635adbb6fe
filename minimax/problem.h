// The problem concept that minimax::Solver takes.
//
// A problem is: maximize phi(x) = min_i f_i(x) over x in R^n, where every
// f_i is smooth and has an analytic gradient. The solver knows nothing else
// about the problem: mesh vertices, hex corners and textbook test functions
// all look the same to it. To minimize max_i f_i instead, wrap the problem in
// MinimizeMax (minimax/minimize_max.h).
#pragma once

#include <concepts>

#include <Eigen/Core>

namespace tetopt::minimax {

/// A minimax problem for Solver<P>. `Vector` below is
/// Eigen::Matrix<double, kDim, 1> (VectorOf<P>).
///
/// Required members:
///  - `static constexpr int kDim`: the dimension n of x, fixed at compile time.
///  - `int NumFunctions() const`: the number m of functions f_i (m >= 1).
///  - `void Values(const Vector& x, double* f) const`: writes f_0(x) ... f_{m-1}(x).
///    A non-finite value marks x as unusable (treated like an infeasible point).
///  - `void Gradients(const Vector& x, const int* which, int count,
///                    Vector* g) const`: writes grad f_{which[k]}(x) into g[k]
///    for k < count. Only the requested gradients are computed, because the
///    solver needs few of them and smoothing calls it millions of times. The
///    indices in `which` are distinct and come in ascending runs (active
///    functions first, then inactive ones), so neighbouring functions that
///    share work, such as the values of one tet, are requested together.
///
/// Optional member:
///  - `bool IsFeasible(const Vector& x) const`: false rejects a trial point
///    (mesh smoothing rejects positions that would invert a tet). A rejected
///    trial step is treated like a failed step and halved; Values is never
///    called at a rejected point.
///
///  - `bool EvaluateIfFeasible(const Vector& x, double* f, double* phi) const`:
///    the feasibility test, Values and their minimum in one sweep. Returns
///    false for a rejected x (then f and phi are unspecified); otherwise
///    writes f like Values and *phi = min_i f_i, or NaN if a value is not
///    finite. The solver then calls it at every point instead of IsFeasible,
///    Values and its own loop over f: a problem that walks the same data for
///    all three (a vertex patch walks its tets) saves two sweeps per trial.
///
/// None of the members may allocate if the solve is to be allocation-free.
template <typename P>
concept Problem = requires(const P& p, const Eigen::Matrix<double, P::kDim, 1>& x, double* f,
                           const int* which, int count, Eigen::Matrix<double, P::kDim, 1>* g) {
  { P::kDim } -> std::convertible_to<int>;
  { p.NumFunctions() } -> std::convertible_to<int>;
  p.Values(x, f);
  p.Gradients(x, which, count, g);
};

/// True when the problem supplies the optional feasibility test.
template <typename P>
concept HasFeasibility = requires(const P& p, const Eigen::Matrix<double, P::kDim, 1>& x) {
  { p.IsFeasible(x) } -> std::convertible_to<bool>;
};

/// True when the problem supplies the fused evaluation.
template <typename P>
concept HasFusedEvaluation =
    requires(const P& p, const Eigen::Matrix<double, P::kDim, 1>& x, double* f, double* phi) {
      { p.EvaluateIfFeasible(x, f, phi) } -> std::convertible_to<bool>;
    };

/// The point type of problem P: a fixed-size column vector of length P::kDim.
template <Problem P>
using VectorOf = Eigen::Matrix<double, P::kDim, 1>;

}  // namespace tetopt::minimax
