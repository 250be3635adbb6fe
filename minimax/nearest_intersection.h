// The step prediction's inner loop (minimax/solver.h, step 4, with slopes
// from a difference probe): the nearest point along the search direction at
// which an inactive function's linear model meets the active one. It runs
// over every function at every iteration, so it is written without branches
// (two SIMD lanes at a time where SSE2 is available): a loop that branched on
// each function mispredicted on most of them and cost a seventh of a vertex
// patch's smoothing time.
#pragma once

#include <algorithm>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace tetopt::minimax {

/// min over the usable j of (f[j] - phi) / (h_rate - (probe[j] - f[j])),
/// where j is usable when f[j] > threshold and the denominator is positive
/// and finite (a NaN probe value is unusable); +infinity if none is. The
/// denominator is h times the gap between the active rate and the slope of
/// f_j estimated from the probe at step h, so the result times h is the
/// step to the nearest intersection.
inline double NearestIntersectionRatio(const double* f, const double* probe, int m,
                                       double threshold, double h_rate, double phi) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double nearest = kInf;
  int j = 0;
#if defined(__SSE2__)
  const __m128d thr = _mm_set1_pd(threshold), hr = _mm_set1_pd(h_rate), ph = _mm_set1_pd(phi);
  const __m128d inf = _mm_set1_pd(kInf), zero = _mm_setzero_pd();
  __m128d best = inf;
  for (; j + 2 <= m; j += 2) {
    const __m128d fj = _mm_loadu_pd(f + j);
    const __m128d den = _mm_sub_pd(hr, _mm_sub_pd(_mm_loadu_pd(probe + j), fj));
    const __m128d q = _mm_div_pd(_mm_sub_pd(fj, ph), den);
    // Ordered comparisons: false for NaN.
    const __m128d ok = _mm_and_pd(_mm_cmpgt_pd(fj, thr),
                                  _mm_and_pd(_mm_cmpgt_pd(den, zero), _mm_cmplt_pd(den, inf)));
    best = _mm_min_pd(best, _mm_or_pd(_mm_and_pd(ok, q), _mm_andnot_pd(ok, inf)));
  }
  nearest = std::min(_mm_cvtsd_f64(best), _mm_cvtsd_f64(_mm_unpackhi_pd(best, best)));
#endif
  for (; j < m; ++j) {
    const double den = h_rate - (probe[j] - f[j]);
    if (f[j] > threshold && den > 0.0 && den < kInf) nearest = std::min(nearest, (f[j] - phi) / den);
  }
  return nearest;
}

}  // namespace tetopt::minimax
