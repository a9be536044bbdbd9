#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/core/sincos.hpp>

#include "support/ulps.hpp"

using toorad::test::ulps;

TEST_CASE("core: sincos is within 2 ulp of libm over the kinematic range and beyond", "[core]") {
  toorad::Rng rng(5);
  double worst = 0;
  for (int k = 0; k < 400000; ++k) {
    const double x = k % 4 == 0 ? rng.uniform(-1e5, 1e5) : rng.uniform(-8, 8);
    double s = 0, c = 0;
    toorad::sincos(x, s, c);
    // Away from zeros of sin/cos an ulp bound is meaningful; near them compare absolutely.
    const double es = std::abs(std::sin(x)) > 1e-3 ? ulps(s, std::sin(x)) : std::abs(s - std::sin(x)) / 2.3e-16;
    const double ec = std::abs(std::cos(x)) > 1e-3 ? ulps(c, std::cos(x)) : std::abs(c - std::cos(x)) / 2.3e-16;
    worst = std::max({worst, es, ec});
  }
  CHECK(worst <= 2.0);
}

TEST_CASE("core: sincos at special values", "[core]") {
  double s = 1, c = 0;
  toorad::sincos(0.0, s, c);
  CHECK(s == 0);
  CHECK(c == 1);
  for (double x :
       {toorad::kPi / 4, toorad::kPi / 2, toorad::kPi, -toorad::kPi, 3 * toorad::kPi / 2, 2 * toorad::kPi, 1e5, -1e5}) {
    toorad::sincos(x, s, c);
    CHECK(s == Approx(std::sin(x)).margin(1e-15));
    CHECK(c == Approx(std::cos(x)).margin(1e-15));
  }
  toorad::sincos(1e9, s, c);  // beyond the reduction range: libm
  CHECK(s == std::sin(1e9));
  CHECK(c == std::cos(1e9));
  toorad::sincos(std::numeric_limits<double>::quiet_NaN(), s, c);
  CHECK(std::isnan(s));
  CHECK(std::isnan(c));
  float fs = 0, fc = 0;
  toorad::sincos(0.5f, fs, fc);
  CHECK(fs == Approx(std::sin(0.5f)));
}

TEST_CASE("core: sincos of a vector equals the scalar form entry by entry", "[core]") {
  toorad::Rng rng(9);
  for (int trial = 0; trial < 2000; ++trial) {
    toorad::Vec<double, 7> x;
    for (int i = 0; i < 7; ++i) x[i] = trial % 3 == 0 ? rng.uniform(-1e5, 1e5) : rng.uniform(-8, 8);
    if (trial % 50 == 1) x[trial % 7] = 1e9;  // one entry beyond the reduction range: every entry by the scalar form
    toorad::Vec<double, 7> s, c;
    toorad::sincos(x, s, c);
    for (int i = 0; i < 7; ++i) {
      double si = 0, ci = 0;
      toorad::sincos(x[i], si, ci);
      CHECK(s[i] == si);
      CHECK(c[i] == ci);
    }
  }
  toorad::Vec<double, 3> special(0.0, -0.0, std::numeric_limits<double>::quiet_NaN());
  toorad::Vec<double, 3> s, c;
  toorad::sincos(special, s, c);
  CHECK(s[0] == 0);
  CHECK(c[0] == 1);
  CHECK(s[1] == 0);
  CHECK(c[1] == 1);
  CHECK(std::isnan(s[2]));
  CHECK(std::isnan(c[2]));
  toorad::Vec<float, 2> xf(0.5f, -2.0f), sf, cf;
  toorad::sincos(xf, sf, cf);
  CHECK(sf[0] == Approx(std::sin(0.5f)));
  CHECK(cf[1] == Approx(std::cos(-2.0f)));
}
