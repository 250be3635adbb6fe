// How much randomized work a test does. The Release suite runs the full
// counts. Under the sanitizers (scripts/test_sanitize.sh), which run the
// same code paths about ten times slower to look for memory errors and
// undefined behaviour, the heaviest randomized loops run a quarter of their
// cases and the per-vertex smoothing sweeps visit every second vertex.
#pragma once

namespace tetopt::test {

#ifdef TETOPT_SANITIZED
inline constexpr int kBudgetDivisor = 4;
inline constexpr int kBudgetStride = 2;
#else
inline constexpr int kBudgetDivisor = 1;
inline constexpr int kBudgetStride = 1;
#endif

/// The number of random cases to run out of `full`, at least 1.
constexpr int RandomCases(int full) { return full / kBudgetDivisor > 0 ? full / kBudgetDivisor : 1; }

/// The vertex stride of a sweep that would visit every `stride`-th vertex.
template <typename I>
constexpr I SweepStride(I stride) {
  return stride * kBudgetStride;
}

}  // namespace tetopt::test
