// Exact predicates in four stages (predicate_stage.h).
//
// Stage 1 (filter, inline in predicates.h): the determinant in double
// arithmetic and a certified bound on its forward error, proportional to the
// permanent (the same expression on absolute values). Magnitude guards keep
// the bound valid under gradual underflow; overflow or non-finite input fails
// them. Everything below runs only when the filter cannot decide.
//
// Stages 2 and 3 (differences, expansions): the determinant exactly, on
// floating-point expansions (mesh/core/expansion.h). That arithmetic is exact
// while no product loses bits below 2^-1074 and nothing overflows. Every
// input double is a multiple of its quantum 2^(ilogb(x) - 52), so every
// component of a degree-k quantity is a multiple of Q^k for the smallest
// quantum Q, and Q^k >= 2^-1074 makes every TwoProduct error representable;
// the magnitudes of all intermediates are bounded by the permanent, at most
// 2^12 (2 max|x|)^k. Both hold when every nonzero |x| lies in
// [2^lo, 2^(hi+1)) for the windows below. Inputs that are all huge or all
// tiny are first scaled by a power of two into the window: exact, and it
// multiplies the determinant by a positive factor. Then the coordinate
// differences are formed exactly (TwoDiff). When every difference is a
// double (its rounding error is 0: points sharing a coordinate, as on the
// faces of a box, points on a grid, or points within a factor of two of each
// other by Sterbenz's lemma), stage 2 multiplies those doubles out exactly,
// which is short: at most 24 components for orient3d. Orient3d first tries
// a compensated (double-double) evaluation of those differences with a
// certified bound (Orient3dCompensated), which decides all but the exactly
// or very nearly coplanar sets. Otherwise stage 3 uses
// the two-component differences. InSphere's stage 3 uses, in order: the
// two-component differences with compressed intermediates and, if those grow
// past fixed caps, the raw coordinates (5x5 lifted determinant, with stack
// buffers sized for any input, about 110 KB).
//
// Stage 4 (rational): inputs whose exponents span more than the window (for
// example 1e-200 next to 1.0) are converted exactly to integers (all scaled
// by one power of two) and evaluated with boost::multiprecision::cpp_int.
//
// Non-finite coordinates give 0 (the mesh rejects them when reading).
#include "mesh/core/predicates.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include <boost/multiprecision/cpp_int.hpp>

#include "mesh/core/expansion.h"
#include "mesh/core/predicate_stage.h"

namespace tetopt {
namespace {

using Vec = Eigen::Vector3d;
using BigInt = boost::multiprecision::cpp_int;

using namespace predicates_internal;

// ------------------------------------------------------------------ stage 1
// The filters are inline in predicates.h.

// ------------------------------------------------------------------ stages 2, 3
// The stage functions of orient3d and insphere are kept out of line, so
// that profiles count the calls of each stage (their cost dwarfs a call).
// Exponent windows [lo, hi] for nonzero |inputs| (see the file comment):
// degree k needs k (lo - 52) >= -1074 and k (hi + 2) + 12 < 1024.
struct Window {
  int lo;
  int hi;
};
constexpr Window kOrient2dWindow{-480, 500};  // degree 2
constexpr Window kOrient3dWindow{-300, 320};  // degree 3
constexpr Window kInSphereWindow{-160, 190};  // degree 5

bool AllFinite(const double* x, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(x[i])) return false;
  }
  return true;
}

// Scales x[0..n) by one power of two so that every nonzero |x| lies in
// [2^w.lo, 2^(w.hi + 1)); returns false (x untouched) if their exponents
// span more than the window.
bool ScaleIntoWindow(double* x, int n, Window w) {
  double max_abs = 0.0;
  double min_abs = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const double m = std::abs(x[i]);
    if (m != 0.0) {
      max_abs = std::max(max_abs, m);
      min_abs = std::min(min_abs, m);
    }
  }
  if (max_abs == 0.0) return true;
  const int e_hi = std::ilogb(max_abs);
  const int e_lo = std::ilogb(min_abs);
  if (e_hi - e_lo > w.hi - w.lo) return false;
  int shift = 0;
  if (e_hi > w.hi) {
    shift = w.hi - e_hi;
  } else if (e_lo < w.lo) {
    shift = w.lo - e_lo;
  }
  if (shift != 0) {
    for (int i = 0; i < n; ++i) x[i] = std::ldexp(x[i], shift);
  }
  return true;
}

// x_i y_j - y_i x_j for points p, q given as (x, y, ...).
Expansion<4> MinorXY(const double* p, const double* q) {
  const Expansion<2> plus = ExactProduct(p[0], q[1]);
  const Expansion<2> minus = ExactProduct(-p[1], q[0]);
  Expansion<4> r;
  Add(plus, minus, &r);
  return r;
}

// det of rows p, q, r expanded along z, from their xy minors.
void Det3(const double* p, const double* q, const double* r, const Expansion<4>& m_qr,
          const Expansion<4>& m_pr, const Expansion<4>& m_pq, Expansion<24>* out) {
  Expansion<8> tp, tq, tr;
  Scale(m_qr, p[2], &tp);
  Scale(m_pr, -q[2], &tq);
  Scale(m_pq, r[2], &tr);
  Expansion<16> s;
  Add(tp, tq, &s);
  Add(s, tr, out);
}

// x^2 + y^2 + z^2.
Expansion<6> Lift(const double* p) {
  const Expansion<2> x2 = ExactProduct(p[0], p[0]);
  const Expansion<2> y2 = ExactProduct(p[1], p[1]);
  const Expansion<2> z2 = ExactProduct(p[2], p[2]);
  Expansion<4> xy;
  Add(x2, y2, &xy);
  Expansion<6> r;
  Add(xy, z2, &r);
  return r;
}

// Exact coordinate differences of the points p[1..n) from p[0]; *exact is
// set to whether every one is a double, hi[][] to their leading components.
template <int N, int D>
void Differences(const double (&p)[N][D], Expansion<2> (&u)[N - 1][D], double (&hi)[N - 1][D],
                 bool* exact) {
  bool all = true;
  for (int i = 0; i + 1 < N; ++i) {
    for (int k = 0; k < D; ++k) {
      u[i][k] = ExactDifference(p[i + 1][k], p[0][k]);
      hi[i][k] = u[i][k].n == 0 ? 0.0 : u[i][k].c[u[i][k].n - 1];
      all = all && u[i][k].n <= 1;
    }
  }
  *exact = all;
}

// Stage 2: ux vy - uy vx of double differences u, v.
int Orient2dFromDoubleDifferences(const double (&u)[2][2]) {
  const Expansion<2> left = ExactProduct(u[0][0], u[1][1]);
  const Expansion<2> right = ExactProduct(-u[0][1], u[1][0]);
  Expansion<4> det;
  Add(left, right, &det);
  return det.Sign();
}

// Stage 3: the same of two-component differences.
int Orient2dExpansion(const Expansion<2> (&u)[2][2]) {
  Expansion<8> left, right;
  Multiply(u[0][0], u[1][1], &left);
  Multiply(u[0][1], u[1][0], &right);
  Negate(&right);
  Expansion<16> det;
  Add(left, right, &det);
  return det.Sign();
}

// Stage 2: det[u, v, w] of double differences, expanded along u: three
// exact 2x2 minors of v, w (4 components each) scaled by u's components.
[[gnu::noinline]] int Orient3dFromDoubleDifferences(const double (&u)[3][3]) {
  Expansion<8> terms[3];
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3;
    const int k2 = (k + 2) % 3;
    if (u[0][k] == 0.0) {
      terms[k].n = 0;
      continue;
    }
    const Expansion<2> plus = ExactProduct(u[1][k1], u[2][k2]);
    const Expansion<2> minus = ExactProduct(-u[1][k2], u[2][k1]);
    Expansion<4> minor;
    Add(plus, minus, &minor);
    Scale(minor, u[0][k], &terms[k]);
  }
  Expansion<16> partial;
  Add(terms[0], terms[1], &partial);
  Expansion<24> det;
  Add(partial, terms[2], &det);
  return det.Sign();
}

// Stage 2, first step: det[u, v, w] of exact double differences in
// compensated (double-double) arithmetic, with a certified bound; kUndecided
// when the bound cannot decide. Notation: for each k, p = fl(v_k1 w_k2),
// q = fl(v_k2 w_k1), pl and ql their FMA errors (|pl| <= eps |p|), and
// (mh, e) = TwoSum(p, -q), ml = fl(fl(e + pl) - ql), so the exact minor is
// M = mh + ml + d with |d| <= 2.01 eps^2 (|mh| + |p| + |q|). The terms u_k mh
// are split exactly by TwoProduct into h + l, the h summed by TwoSum, and
// every error term (the l, the TwoSum errors, u_k ml) gathered in c. With
// T = sum |u_k| (|mh| + |p| + |q|): the gathered terms are at most
// 4.02 eps T in sum, so c (9 roundings) carries at most 36.2 eps^2 T of error,
// the d add 2.01 eps^2 T, and the final sum eps |D~|. The bound
// 2 eps |D~| + 64 eps^2 T covers that, T's roundings and, since every
// nonzero difference lies in [2^-300, 2^300] (so T >= 2^-900 when nonzero),
// any subnormal rounding (at most 2^-1071).
int Orient3dCompensated(const double (&u)[3][3]) {
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      const double x = std::abs(u[i][k]);
      if (x != 0.0 && !(x >= 0x1p-300 && x <= 0x1p+300)) return kUndecided;
    }
  }
  double sum = 0.0, c = 0.0, t = 0.0;
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    const double p = u[1][k1] * u[2][k2], pl = std::fma(u[1][k1], u[2][k2], -p);
    const double q = u[1][k2] * u[2][k1], ql = std::fma(u[1][k2], u[2][k1], -q);
    double mh = 0.0, e = 0.0;
    TwoSum(p, -q, &mh, &e);
    const double ml = (e + pl) - ql;
    const double h = u[0][k] * mh, l = std::fma(u[0][k], mh, -h);
    double next = 0.0, error = 0.0;
    TwoSum(sum, h, &next, &error);
    sum = next;
    c += (error + l) + u[0][k] * ml;
    t += std::abs(u[0][k]) * ((std::abs(mh) + std::abs(p)) + std::abs(q));
  }
  if (t == 0.0) return 0;  // every product is zero, so is the determinant
  const double det = sum + c;
  return CertifiedSign(det, 2.0 * kEpsilon * std::abs(det) + 64.0 * kEpsilon * kEpsilon * t);
}

// Stage 3: det[u, v, w] of the exact differences u = b - a, v = c - a,
// w = d - a.
[[gnu::noinline]] int Orient3dExpansion(const Expansion<2> (&u)[3][3]) {
  Expansion<64> terms[3];
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3;
    const int k2 = (k + 2) % 3;
    Expansion<8> plus, minus;
    Multiply(u[1][k1], u[2][k2], &plus);
    Multiply(u[1][k2], u[2][k1], &minus);
    Negate(&minus);
    Expansion<16> minor;
    Add(plus, minus, &minor);
    Compress(&minor);
    Multiply(u[0][k], minor, &terms[k]);
  }
  Expansion<128> partial;
  Add(terms[0], terms[1], &partial);
  Expansion<192> det;
  Add(partial, terms[2], &det);
  return det.Sign();
}

// Rows other than i of a 4-row determinant, in order.
constexpr int kOtherRows[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

// Stage 2: det[[|d_i|^2, d_i]] when every difference d_i = p_i - e is a
// double (the usual case of near-degenerate inputs: Sterbenz, or points on a
// grid):
// sum_i (-1)^i |d_i|^2 det3(other rows), each 3x3 determinant compressed
// before it is multiplied by its lift.
[[gnu::noinline]] int InSphereFromDoubleDifferences(const double (&d)[4][3]) {
  Expansion<4> m[4][4];
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) m[i][j] = MinorXY(d[i], d[j]);
  }
  Expansion<288> terms[4];
  for (int i = 0; i < 4; ++i) {
    const int p = kOtherRows[i][0], q = kOtherRows[i][1], r = kOtherRows[i][2];
    Expansion<24> det3;
    Det3(d[p], d[q], d[r], m[q][r], m[p][r], m[p][q], &det3);
    Compress(&det3);
    Expansion<6> lift = Lift(d[i]);
    if (i % 2 == 1) Negate(&lift);
    Multiply(lift, det3, &terms[i]);
  }
  Expansion<576> s01, s23;
  Add(terms[0], terms[1], &s01);
  Add(terms[2], terms[3], &s23);
  Expansion<1152> det;
  Add(s01, s23, &det);
  return det.Sign();
}

// Caps on compressed lengths in InSphereFromDifferences. Ordinary inputs
// give at most 3 (lift), 4 (3x3 determinant) and 6 (product) components;
// only contrived bit patterns (such as sums of far-apart powers of two)
// exceed a cap, and then fall back to the raw-coordinate evaluation, whose
// buffers fit any input.
constexpr int kLiftCap = 8;
constexpr int kDet3Cap = 16;
constexpr int kTermCap = 16;

// The same from exact two-component differences d_i = p_i - e, compressing
// every intermediate to keep it short. Returns false if a compressed length
// exceeds its cap.
[[gnu::noinline]] bool InSphereFromDifferences(const Expansion<2> (&d)[4][3], int* sign) {
  Expansion<16> m[4][4];  // xy minors
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      Expansion<8> plus, minus;
      Multiply(d[i][0], d[j][1], &plus);
      Multiply(d[i][1], d[j][0], &minus);
      Negate(&minus);
      Add(plus, minus, &m[i][j]);
      Compress(&m[i][j]);
    }
  }
  Expansion<kTermCap> terms[4];
  for (int i = 0; i < 4; ++i) {
    const int p = kOtherRows[i][0], q = kOtherRows[i][1], r = kOtherRows[i][2];
    Expansion<64> tp, tq, tr;
    Multiply(d[p][2], m[q][r], &tp);
    Multiply(d[q][2], m[p][r], &tq);
    Negate(&tq);
    Multiply(d[r][2], m[p][q], &tr);
    Expansion<128> tpq;
    Add(tp, tq, &tpq);
    Expansion<192> det3;
    Add(tpq, tr, &det3);
    Expansion<kDet3Cap> det3_short;
    if (!CompressInto(&det3, &det3_short)) return false;

    Expansion<8> x2, y2, z2;
    Multiply(d[i][0], d[i][0], &x2);
    Multiply(d[i][1], d[i][1], &y2);
    Multiply(d[i][2], d[i][2], &z2);
    Expansion<16> xy;
    Add(x2, y2, &xy);
    Expansion<24> lift;
    Add(xy, z2, &lift);
    Expansion<kLiftCap> lift_short;
    if (!CompressInto(&lift, &lift_short)) return false;
    if (i % 2 == 1) Negate(&lift_short);

    Expansion<2 * kLiftCap * kDet3Cap> term;
    Multiply(lift_short, det3_short, &term);
    if (!CompressInto(&term, &terms[i])) return false;
  }
  Expansion<2 * kTermCap> s01, s23;
  Add(terms[0], terms[1], &s01);
  Add(terms[2], terms[3], &s23);
  Expansion<4 * kTermCap> det;
  Add(s01, s23, &det);
  *sign = det.Sign();
  return true;
}

// The same sign from the raw coordinates of P0..P4 = a, b, c, d, e:
// det[[|p - e|^2, p - e]] = -det[[x, y, z, |P|^2, 1]] (subtract row e, then
// expand along the last column), and the 5x5 determinant expanded along
// its lift column is -sum_i (-1)^i |P_i|^2 M_i with M_i = det[[x, y, z, 1]]
// of the other four rows.
int InSphereFromCoordinates(const double (&p)[5][3]) {
  Expansion<4> m[5][5];
  for (int i = 0; i < 5; ++i) {
    for (int j = i + 1; j < 5; ++j) m[i][j] = MinorXY(p[i], p[j]);
  }
  // det3[missing_i][missing_j]: the rows other than i < j, in order.
  Expansion<24> det3[5][5];
  for (int i = 0; i < 5; ++i) {
    for (int j = i + 1; j < 5; ++j) {
      int rows[3];
      int n = 0;
      for (int k = 0; k < 5; ++k) {
        if (k != i && k != j) rows[n++] = k;
      }
      const int a = rows[0], b = rows[1], c = rows[2];
      Det3(p[a], p[b], p[c], m[b][c], m[a][c], m[a][b], &det3[i][j]);
    }
  }
  Expansion<5760> acc_a, acc_b;
  Expansion<5760>* acc = &acc_a;
  Expansion<5760>* next = &acc_b;
  for (int i = 0; i < 5; ++i) {
    // M_i = sum_t (-1)^(t + 1) det3 of the others without their t-th row.
    int others[4];
    int n = 0;
    for (int k = 0; k < 5; ++k) {
      if (k != i) others[n++] = k;
    }
    const Expansion<24>* part[4];
    for (int t = 0; t < 4; ++t) {
      const int lo = std::min(i, others[t]), hi = std::max(i, others[t]);
      part[t] = &det3[lo][hi];
    }
    Expansion<24> neg0 = *part[0], neg2 = *part[2];
    Negate(&neg0);
    Negate(&neg2);
    Expansion<48> s01, s23;
    Add(neg0, *part[1], &s01);
    Add(neg2, *part[3], &s23);
    Expansion<96> minor4;
    Add(s01, s23, &minor4);
    Expansion<6> lift = Lift(p[i]);
    if (i % 2 == 1) Negate(&lift);
    Expansion<1152> term;
    Multiply(lift, minor4, &term);
    next->n = SumExpansions(acc->c, acc->n, term.c, term.n, next->c);
    std::swap(acc, next);
  }
  return acc->Sign();
}

// ------------------------------------------------------------------ stage 4
// out[i] = x[i] 2^-base, integers, where 2^base is the smallest quantum
// (value of the last mantissa bit) among the nonzero x[i].
void ToScaledIntegers(const double* x, int n, BigInt* out) {
  std::int64_t mantissa[15];
  int exponent[15];
  int base = std::numeric_limits<int>::max();
  for (int i = 0; i < n; ++i) {
    int e = 0;
    const double m = std::frexp(x[i], &e);
    mantissa[i] = static_cast<std::int64_t>(std::ldexp(m, 53));
    exponent[i] = e - 53;
    if (mantissa[i] != 0) base = std::min(base, exponent[i]);
  }
  for (int i = 0; i < n; ++i) {
    // Shift the magnitude: shifting a negative cpp_int is not portable.
    out[i] = mantissa[i] < 0 ? -mantissa[i] : mantissa[i];
    if (mantissa[i] != 0) out[i] <<= (exponent[i] - base);
    if (mantissa[i] < 0) out[i] = -out[i];
  }
}

BigInt BigDet3(const BigInt* p, const BigInt* q, const BigInt* r) {
  return p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) +
         p[2] * (q[0] * r[1] - q[1] * r[0]);
}

int Orient2dRational(const double (&p)[3][2]) {
  BigInt x[6];
  ToScaledIntegers(&p[0][0], 6, x);
  const BigInt det = (x[2] - x[0]) * (x[5] - x[1]) - (x[3] - x[1]) * (x[4] - x[0]);
  return det.sign();
}

int Orient3dRational(const double (&p)[4][3]) {
  BigInt x[12];
  ToScaledIntegers(&p[0][0], 12, x);
  BigInt u[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) u[i][k] = x[3 * (i + 1) + k] - x[k];
  }
  return BigDet3(u[0], u[1], u[2]).sign();
}

int InSphereRational(const double (&p)[5][3]) {
  BigInt x[15];
  ToScaledIntegers(&p[0][0], 15, x);
  BigInt d[4][3];
  BigInt lift[4];
  for (int i = 0; i < 4; ++i) {
    for (int k = 0; k < 3; ++k) d[i][k] = x[3 * i + k] - x[12 + k];
    lift[i] = d[i][0] * d[i][0] + d[i][1] * d[i][1] + d[i][2] * d[i][2];
  }
  BigInt det = 0;
  for (int i = 0; i < 4; ++i) {
    const BigInt term =
        lift[i] * BigDet3(d[kOtherRows[i][0]], d[kOtherRows[i][1]], d[kOtherRows[i][2]]);
    if (i % 2 == 0) {
      det += term;
    } else {
      det -= term;
    }
  }
  return det.sign();
}

// ------------------------------------------------------------ stage drivers
// True if stage `stage` is skipped when starting at `first`.
constexpr bool Skips(PredicateStage first, PredicateStage stage) {
  return static_cast<int>(first) > static_cast<int>(stage);
}

// Every stage after the filter, starting no earlier than `first`. Kept out
// of line so that the filters inline into the callers.
[[gnu::noinline]] PredicateOutcome Orient2dExact(const double (&p)[3][2], PredicateStage first) {
  double q[3][2];
  std::copy(&p[0][0], &p[0][0] + 6, &q[0][0]);
  if (!AllFinite(&q[0][0], 6)) return {0, PredicateStage::kFilter};
  if (Skips(first, PredicateStage::kExpansion) || !ScaleIntoWindow(&q[0][0], 6, kOrient2dWindow)) {
    return {Orient2dRational(q), PredicateStage::kRational};
  }
  Expansion<2> u[2][2];
  double hi[2][2];
  bool exact = false;
  Differences(q, u, hi, &exact);
  if (exact && !Skips(first, PredicateStage::kDifferences)) {
    return {Orient2dFromDoubleDifferences(hi), PredicateStage::kDifferences};
  }
  return {Orient2dExpansion(u), PredicateStage::kExpansion};
}

[[gnu::noinline]] PredicateOutcome Orient3dExact(const Vec& a, const Vec& b, const Vec& c,
                                                 const Vec& d, PredicateStage first) {
  double p[4][3];
  const Vec* points[4] = {&a, &b, &c, &d};
  for (int i = 0; i < 4; ++i) {
    for (int k = 0; k < 3; ++k) p[i][k] = (*points[i])[k];
  }
  if (!AllFinite(&p[0][0], 12)) return {0, PredicateStage::kFilter};
  if (!Skips(first, PredicateStage::kDifferences)) {
    double u[3][3];
    bool exact = true;
    for (int i = 0; i < 3 && exact; ++i) {
      for (int k = 0; k < 3; ++k) {
        double lo = 0.0;
        TwoDiff(p[i + 1][k], p[0][k], &u[i][k], &lo);
        exact = exact && lo == 0.0 && std::isfinite(u[i][k]);
      }
    }
    if (exact) {
      const int sign = Orient3dCompensated(u);
      if (sign != kUndecided) return {sign, PredicateStage::kDifferences};
    }
  }
  if (Skips(first, PredicateStage::kExpansion) ||
      !ScaleIntoWindow(&p[0][0], 12, kOrient3dWindow)) {
    return {Orient3dRational(p), PredicateStage::kRational};
  }
  Expansion<2> u[3][3];
  double hi[3][3];
  bool exact = false;
  Differences(p, u, hi, &exact);
  if (exact && !Skips(first, PredicateStage::kDifferences)) {
    return {Orient3dFromDoubleDifferences(hi), PredicateStage::kDifferences};
  }
  return {Orient3dExpansion(u), PredicateStage::kExpansion};
}

[[gnu::noinline]] PredicateOutcome InSphereExact(const Vec& a, const Vec& b, const Vec& c,
                                                 const Vec& d, const Vec& e, PredicateStage first) {
  double p[5][3];
  const Vec* points[5] = {&a, &b, &c, &d, &e};
  for (int i = 0; i < 5; ++i) {
    for (int k = 0; k < 3; ++k) p[i][k] = (*points[i])[k];
  }
  if (!AllFinite(&p[0][0], 15)) return {0, PredicateStage::kFilter};
  if (Skips(first, PredicateStage::kExpansion) ||
      !ScaleIntoWindow(&p[0][0], 15, kInSphereWindow)) {
    return {InSphereRational(p), PredicateStage::kRational};
  }
  Expansion<2> u[4][3];  // p_i - e
  double hi[4][3];
  bool exact = true;
  for (int i = 0; i < 4; ++i) {
    for (int k = 0; k < 3; ++k) {
      u[i][k] = ExactDifference(p[i][k], p[4][k]);
      hi[i][k] = u[i][k].n == 0 ? 0.0 : u[i][k].c[u[i][k].n - 1];
      exact = exact && u[i][k].n <= 1;
    }
  }
  if (exact && !Skips(first, PredicateStage::kDifferences)) {
    return {InSphereFromDoubleDifferences(hi), PredicateStage::kDifferences};
  }
  int sign = 0;
  if (InSphereFromDifferences(u, &sign)) return {sign, PredicateStage::kExpansion};
  return {InSphereFromCoordinates(p), PredicateStage::kExpansion};
}

}  // namespace

PredicateOutcome Orient3dStaged(const Vec& a, const Vec& b, const Vec& c, const Vec& d,
                                PredicateStage first) {
  if (first == PredicateStage::kFilter) {
    const int sign = Orient3dFilter(a, b, c, d);
    if (sign != kUndecided) return {sign, PredicateStage::kFilter};
  }
  return Orient3dExact(a, b, c, d, first);
}

PredicateOutcome InSphereStaged(const Vec& a, const Vec& b, const Vec& c, const Vec& d,
                                const Vec& e, PredicateStage first) {
  if (first == PredicateStage::kFilter) {
    const int sign = InSphereFilter(a, b, c, d, e);
    if (sign != kUndecided) return {sign, PredicateStage::kFilter};
  }
  return InSphereExact(a, b, c, d, e, first);
}

// Keeps axes (k + 1) % 3 and (k + 2) % 3 in that order, so the result is the
// sign of component k of (b - a) x (c - a). Any other drop_axis gives 0.
PredicateOutcome Orient2dProjectedStaged(const Vec& a, const Vec& b, const Vec& c, int drop_axis,
                                         PredicateStage first) {
  if (drop_axis < 0 || drop_axis > 2) return {0, PredicateStage::kFilter};
  const int i = (drop_axis + 1) % 3;
  const int j = (drop_axis + 2) % 3;
  if (first == PredicateStage::kFilter) {
    const int sign = Orient2dFilter(a[i], a[j], b[i], b[j], c[i], c[j]);
    if (sign != kUndecided) return {sign, PredicateStage::kFilter};
  }
  const double p[3][2] = {{a[i], a[j]}, {b[i], b[j]}, {c[i], c[j]}};
  return Orient2dExact(p, first);
}

namespace predicates_internal {

int Orient3dAdaptive(const Vec& a, const Vec& b, const Vec& c, const Vec& d) {
  return Orient3dExact(a, b, c, d, PredicateStage::kDifferences).sign;
}

int InSphereAdaptive(const Vec& a, const Vec& b, const Vec& c, const Vec& d, const Vec& e) {
  return InSphereExact(a, b, c, d, e, PredicateStage::kDifferences).sign;
}

}  // namespace predicates_internal

int Orient2dProjected(const Vec& a, const Vec& b, const Vec& c, int drop_axis) {
  return Orient2dProjectedStaged(a, b, c, drop_axis, PredicateStage::kFilter).sign;
}

}  // namespace tetopt
