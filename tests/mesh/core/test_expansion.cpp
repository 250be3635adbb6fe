// Floating-point expansion arithmetic (mesh/core/expansion.h) against exact
// rationals: results are exact, and components stay sorted, nonzero and
// nonoverlapping, so that the largest one gives the sign.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <random>

#include <boost/multiprecision/cpp_int.hpp>

#include "mesh/core/expansion.h"

#include "exact_rational.h"

namespace {

using boost::multiprecision::cpp_int;
using boost::multiprecision::cpp_rational;
using tetopt::test::Exact;

}  // namespace

TEST_CASE("expansion arithmetic is exact and nonoverlapping", "[expansion]") {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> exponent(-60, 60);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  auto random_double = [&] { return std::ldexp(mantissa(rng), exponent(rng)); };
  auto exact_sum = [](const double* c, int n) {
    cpp_rational s = 0;
    for (int i = 0; i < n; ++i) s += Exact(c[i]);
    return s;
  };
  // Components increase in magnitude and occupy disjoint bit ranges.
  auto well_formed = [](const double* c, int n) {
    for (int i = 0; i < n; ++i) {
      if (c[i] == 0.0) return false;
      if (i + 1 < n) {
        int e = 0;
        const double m = std::frexp(c[i + 1], &e);
        auto bits = static_cast<std::int64_t>(std::ldexp(std::abs(m), 53));
        int lowest = e - 53;
        while ((bits & 1) == 0) {
          bits >>= 1;
          ++lowest;
        }
        if (!(std::abs(c[i]) < std::ldexp(1.0, lowest))) return false;
      }
    }
    return true;
  };
  int bad = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    tetopt::Expansion<16> e, f;
    cpp_rational e_exact = 0, f_exact = 0;
    for (int k = 0; k < 8; ++k) {
      const double x = random_double(), y = random_double();
      e_exact += Exact(x);
      f_exact += Exact(y);
      tetopt::Expansion<16> grown;
      const double xs[1] = {x};
      grown.n = tetopt::SumExpansions(e.c, e.n, xs, 1, grown.c);
      e = grown;
      const double ys[1] = {y};
      grown.n = tetopt::SumExpansions(f.c, f.n, ys, 1, grown.c);
      f = grown;
    }
    tetopt::Expansion<32> sum;
    tetopt::Add(e, f, &sum);
    tetopt::Expansion<32> scaled;
    const double b = random_double();
    tetopt::Scale(e, b, &scaled);
    tetopt::Expansion<512> product;
    tetopt::Multiply(e, f, &product);
    bad += !(exact_sum(e.c, e.n) == e_exact && well_formed(e.c, e.n));
    bad += !(exact_sum(sum.c, sum.n) == e_exact + f_exact && well_formed(sum.c, sum.n));
    bad +=
        !(exact_sum(scaled.c, scaled.n) == e_exact * Exact(b) && well_formed(scaled.c, scaled.n));
    bad += !(exact_sum(product.c, product.n) == e_exact * f_exact &&
             well_formed(product.c, product.n));
    bad += product.Sign() != cpp_rational(e_exact * f_exact).sign();
  }
  CHECK(bad == 0);
  // Cancellation to an exact zero leaves no component.
  tetopt::Expansion<4> zero;
  tetopt::Add(tetopt::ExactProduct(0.1, 0.3), tetopt::ExactProduct(-0.3, 0.1), &zero);
  CHECK(zero.n == 0);
  CHECK(zero.Sign() == 0);
}

TEST_CASE("compression keeps the value and shortens", "[expansion]") {
  std::mt19937_64 rng(8);
  std::uniform_int_distribution<int> exponent(-40, 40);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  int bad = 0;
  int shorter = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    // A long product expansion: many components, most of them compressible.
    tetopt::Expansion<2> a = tetopt::ExactDifference(std::ldexp(mantissa(rng), exponent(rng)),
                                                     std::ldexp(mantissa(rng), exponent(rng)));
    tetopt::Expansion<2> b = tetopt::ExactDifference(std::ldexp(mantissa(rng), exponent(rng)),
                                                     std::ldexp(mantissa(rng), exponent(rng)));
    tetopt::Expansion<8> ab;
    tetopt::Multiply(a, b, &ab);
    tetopt::Expansion<128> abab;
    tetopt::Multiply(ab, ab, &abab);
    cpp_rational exact = 0;
    for (int i = 0; i < abab.n; ++i) exact += Exact(abab.c[i]);
    const int before = abab.n;
    tetopt::Compress(&abab);
    cpp_rational after = 0;
    for (int i = 0; i < abab.n; ++i) after += Exact(abab.c[i]);
    bad += after != exact;
    bad += abab.Sign() != exact.sign();
    for (int i = 0; i + 1 < abab.n; ++i) bad += !(std::abs(abab.c[i]) < std::abs(abab.c[i + 1]));
    // The largest component approximates the value to 2^-52 relative.
    if (abab.n > 0) {
      const cpp_rational top = Exact(abab.c[abab.n - 1]);
      const cpp_rational rel = (top - exact) / exact;
      bad += (rel < 0 ? cpp_rational(-rel) : rel) > Exact(0x1p-52);
    }
    shorter += abab.n < before;
  }
  CHECK(bad == 0);
  CHECK(shorter > 1000);
  tetopt::Expansion<4> single;
  single.c[0] = 3.0;
  single.n = 1;
  tetopt::Compress(&single);
  CHECK((single.n == 1 && single.c[0] == 3.0));
}
