// Floating-point expansion arithmetic: exact sums and products of doubles.
//
// An expansion is an unevaluated sum of doubles (components) stored in order
// of increasing magnitude, nonoverlapping and without zeros (Priest;
// Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust
// Geometric Predicates", 1997). Its sign is the sign of its largest
// component. Every operation here is exact provided that no intermediate
// overflows and no product loses bits below 2^-1074; callers guarantee that
// by bounding the exponents of their inputs (see predicates.cpp). Requires
// IEEE double arithmetic with round-to-nearest-even (the default mode).
//
// Capacities are compile-time template arguments, so an expansion lives on
// the stack and nothing here allocates.
#pragma once

#include <algorithm>
#include <cmath>

namespace tetopt {

/// a + b = *hi + *lo exactly, *hi = fl(a + b) (Knuth's branch-free TwoSum).
inline void TwoSum(double a, double b, double* hi, double* lo) {
  const double s = a + b;
  const double b_virtual = s - a;
  const double a_virtual = s - b_virtual;
  *hi = s;
  *lo = (a - a_virtual) + (b - b_virtual);
}

/// a - b = *hi + *lo exactly, *hi = fl(a - b).
inline void TwoDiff(double a, double b, double* hi, double* lo) { TwoSum(a, -b, hi, lo); }

/// a + b = *hi + *lo exactly for |a| >= |b| or a == 0 (Dekker's FastTwoSum).
inline void FastTwoSum(double a, double b, double* hi, double* lo) {
  const double s = a + b;
  *hi = s;
  *lo = b - (s - a);
}

/// a * b = *hi + *lo exactly, *hi = fl(a * b): the rounding error of a
/// product is itself a double, and one fused multiply-add computes it.
inline void TwoProduct(double a, double b, double* hi, double* lo) {
  const double p = a * b;
  *hi = p;
  *lo = std::fma(a, b, -p);
}

/// h = e + f for expansions of n and m components; returns the length of h
/// (at most n + m, 0 for an exact zero). h must not alias e or f.
int SumExpansions(const double* e, int n, const double* f, int m, double* h);

/// h = b * e for an expansion of n components; returns the length of h (at
/// most 2n). h must not alias e.
int ScaleExpansion(const double* e, int n, double b, double* h);

/// Rewrites e[0..n) in place as an expansion of the same value with as few
/// components as two renormalization passes give (Shewchuk's compress): the
/// result is nonadjacent and its largest component approximates the value
/// to within a relative error of 2^-52. Returns the new length.
int CompressExpansion(double* e, int n);

/// An expansion with room for N components; c[0..n) are meaningful.
template <int N>
struct Expansion {
  static constexpr int kCapacity = N;
  double c[N];  // left uninitialized on purpose: only c[0..n) are read
  int n = 0;

  /// Sign of the exact value: +1, -1 or 0.
  int Sign() const { return n == 0 ? 0 : (c[n - 1] > 0.0 ? 1 : -1); }
};

/// Exact a - b as an expansion of at most two components.
inline Expansion<2> ExactDifference(double a, double b) {
  Expansion<2> r;
  double hi, lo;
  TwoDiff(a, b, &hi, &lo);
  if (lo != 0.0) r.c[r.n++] = lo;
  if (hi != 0.0) r.c[r.n++] = hi;
  return r;
}

/// Exact a * b as an expansion of at most two components.
inline Expansion<2> ExactProduct(double a, double b) {
  Expansion<2> r;
  double hi, lo;
  TwoProduct(a, b, &hi, &lo);
  if (lo != 0.0) r.c[r.n++] = lo;
  if (hi != 0.0) r.c[r.n++] = hi;
  return r;
}

/// *e = -*e (exact).
template <int N>
void Negate(Expansion<N>* e) {
  for (int i = 0; i < e->n; ++i) e->c[i] = -e->c[i];
}

/// Shortens *e (same value, fewer components).
template <int N>
void Compress(Expansion<N>* e) {
  e->n = CompressExpansion(e->c, e->n);
}

/// Compresses *e and copies it to *out if it fits there; false otherwise.
template <int N, int K>
bool CompressInto(Expansion<N>* e, Expansion<K>* out) {
  Compress(e);
  if (e->n > K) return false;
  std::copy(e->c, e->c + e->n, out->c);
  out->n = e->n;
  return true;
}

/// *h = e + f.
template <int N, int M, int K>
void Add(const Expansion<N>& e, const Expansion<M>& f, Expansion<K>* h) {
  static_assert(K >= N + M, "sum needs N + M components");
  h->n = SumExpansions(e.c, e.n, f.c, f.n, h->c);
}

/// *h = b * e.
template <int N, int K>
void Scale(const Expansion<N>& e, double b, Expansion<K>* h) {
  static_assert(K >= 2 * N, "scaling needs 2N components");
  h->n = ScaleExpansion(e.c, e.n, b, h->c);
}

/// *h = e * f, as the sum of the longer operand scaled by each component of
/// the shorter one (fewest passes).
template <int N, int M, int K>
void Multiply(const Expansion<N>& e, const Expansion<M>& f, Expansion<K>* h) {
  static_assert(K >= 2 * N * M, "product needs 2NM components");
  const bool e_longer = e.n >= f.n;
  const double* longer = e_longer ? e.c : f.c;
  const int n_longer = e_longer ? e.n : f.n;
  const double* shorter = e_longer ? f.c : e.c;
  const int n_shorter = e_longer ? f.n : e.n;
  if (n_shorter <= 1) {
    h->n = n_shorter == 0 ? 0 : ScaleExpansion(longer, n_longer, shorter[0], h->c);
    return;
  }
  double part[2 * std::max(N, M)];
  double spare[2 * N * M];
  // Ping-pong between h->c and spare so that the last sum lands in h->c.
  double* acc = (n_shorter % 2 == 0) ? spare : h->c;
  double* other = (n_shorter % 2 == 0) ? h->c : spare;
  int n_acc = ScaleExpansion(longer, n_longer, shorter[0], acc);
  for (int j = 1; j < n_shorter; ++j) {
    const int n_part = ScaleExpansion(longer, n_longer, shorter[j], part);
    n_acc = SumExpansions(acc, n_acc, part, n_part, other);
    std::swap(acc, other);
  }
  h->n = n_acc;
}

}  // namespace tetopt
