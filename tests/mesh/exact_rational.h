// The exact rational value of a double, the reference that the predicate
// and expansion tests compare against (Boost.Multiprecision).
#pragma once

#include <cmath>
#include <cstdint>

#include <boost/multiprecision/cpp_int.hpp>

namespace tetopt::test {

/// x as an exact rational: its 53-bit mantissa times a power of two.
inline boost::multiprecision::cpp_rational Exact(double x) {
  using boost::multiprecision::cpp_int;
  using boost::multiprecision::cpp_rational;
  int e = 0;
  const double m = std::frexp(x, &e);
  const auto mantissa = static_cast<std::int64_t>(std::ldexp(m, 53));
  cpp_rational r(cpp_int(mantissa < 0 ? -mantissa : mantissa));
  const int shift = e - 53;
  if (shift >= 0) {
    r *= cpp_rational(cpp_int(1) << shift);
  } else {
    r /= cpp_rational(cpp_int(1) << -shift);
  }
  return mantissa < 0 ? cpp_rational(-r) : r;
}

}  // namespace tetopt::test
