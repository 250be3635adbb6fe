#include "mesh/core/expansion.h"

#include <cmath>

namespace tetopt {

// Merge the components of e and f by increasing magnitude and run a TwoSum
// chain through them, emitting each nonzero rounding error as a component.
// The running sum absorbs every component, so the result is exact; with
// round-to-nearest-even and strongly nonoverlapping inputs the output is
// strongly nonoverlapping (Shewchuk's fast expansion sum, Theorem 13).
int SumExpansions(const double* e, int n, const double* f, int m, double* h) {
  if (n == 0 || m == 0) {
    const double* src = n == 0 ? f : e;
    const int len = n == 0 ? m : n;
    for (int i = 0; i < len; ++i) h[i] = src[i];
    return len;
  }
  int i = 0;
  int j = 0;
  auto next = [&]() {
    if (j == m || (i < n && std::abs(e[i]) < std::abs(f[j]))) return e[i++];
    return f[j++];
  };
  double q = next();
  int k = 0;
  while (i < n || j < m) {
    double sum, err;
    TwoSum(q, next(), &sum, &err);
    if (err != 0.0) h[k++] = err;
    q = sum;
  }
  if (q != 0.0) h[k++] = q;
  return k;
}

// Multiply each component by b exactly (TwoProduct) and fold the pieces into
// a running sum from the smallest up; the high part of each product is at
// least as large as the running sum, so FastTwoSum is valid there
// (Shewchuk's scale-expansion, Theorem 19).
int ScaleExpansion(const double* e, int n, double b, double* h) {
  if (n == 0 || b == 0.0) return 0;
  int k = 0;
  double q, err;
  TwoProduct(e[0], b, &q, &err);
  if (err != 0.0) h[k++] = err;
  for (int i = 1; i < n; ++i) {
    double p_hi, p_lo, sum;
    TwoProduct(e[i], b, &p_hi, &p_lo);
    TwoSum(q, p_lo, &sum, &err);
    if (err != 0.0) h[k++] = err;
    FastTwoSum(p_hi, sum, &q, &err);
    if (err != 0.0) h[k++] = err;
  }
  if (q != 0.0) h[k++] = q;
  return k;
}

// Top-down pass: accumulate from the largest component with FastTwoSum,
// starting a new component whenever a rounding error appears (written
// from the top of the array down, never over unread input). Bottom-up
// pass: fold those components back from the smallest, emitting the
// rounding errors. Shewchuk, Theorem 23.
int CompressExpansion(double* e, int n) {
  if (n <= 1) return n;
  int bottom = n - 1;
  double q = e[n - 1];
  for (int i = n - 2; i >= 0; --i) {
    double sum, err;
    FastTwoSum(q, e[i], &sum, &err);
    if (err != 0.0) {
      e[bottom--] = sum;
      q = err;
    } else {
      q = sum;
    }
  }
  e[bottom] = q;
  int top = 0;
  for (int i = bottom + 1; i < n; ++i) {
    double sum, err;
    FastTwoSum(e[i], q, &sum, &err);
    if (err != 0.0) e[top++] = err;
    q = sum;
  }
  if (q != 0.0) e[top++] = q;
  return top;
}

}  // namespace tetopt
