#pragma once
// ulps(got, want): the error of `got` in units of the ulp of `want` (a libm value, itself within an
// ulp of the truth), for accuracy tests of the fast elementary functions.

#include <cmath>
#include <limits>

namespace toorad::test {

inline double ulps(double got, double want) {
  const double ulp = std::abs(std::nextafter(want, std::numeric_limits<double>::infinity()) - want);
  return std::abs(got - want) / (ulp > 0 ? ulp : std::numeric_limits<double>::denorm_min());
}

}  // namespace toorad::test
