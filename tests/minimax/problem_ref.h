// ProblemRef<N>: any minimax::Problem of dimension N behind plain function
// pointers. The classic-problem tests solve all 17 problems through it, so
// the solver is compiled once per dimension (8 times) instead of once per
// problem type. Under GCC with the sanitizers, known_answers_test.cpp went
// from 305 s to 184 s to compile; no_allocation_test.cpp did not gain
// (171 s before, 204 s after, both timed beside another compile). The
// solver does not depend on how a problem's functions are
// dispatched, so what the tests check is unchanged. The benchmarks keep the
// concrete types.
#pragma once

#include <Eigen/Core>

#include "minimax/problem.h"

namespace tetopt::minimax::test {

template <int N>
class ProblemRef {
 public:
  static constexpr int kDim = N;
  using Vector = Eigen::Matrix<double, N, 1>;

  /// Refers to `problem`, which must outlive this object.
  template <Problem P>
    requires(P::kDim == N)
  explicit ProblemRef(const P& problem)
      : object_(&problem),
        num_functions_([](const void* p) { return static_cast<const P*>(p)->NumFunctions(); }),
        values_([](const void* p, const Vector& x, double* f) {
          static_cast<const P*>(p)->Values(x, f);
        }),
        gradients_([](const void* p, const Vector& x, const int* which, int count, Vector* g) {
          static_cast<const P*>(p)->Gradients(x, which, count, g);
        }) {}

  int NumFunctions() const { return num_functions_(object_); }
  void Values(const Vector& x, double* f) const { values_(object_, x, f); }
  void Gradients(const Vector& x, const int* which, int count, Vector* g) const {
    gradients_(object_, x, which, count, g);
  }

 private:
  const void* object_;
  int (*num_functions_)(const void*);
  void (*values_)(const void*, const Vector&, double*);
  void (*gradients_)(const void*, const Vector&, const int*, int, Vector*);
};

}  // namespace tetopt::minimax::test
