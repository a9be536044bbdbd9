#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include <toorad/core/constants.hpp>
#include <toorad/core/fast_atan2.hpp>
#include <toorad/core/random.hpp>

#include "support/ulps.hpp"

using toorad::test::ulps;

namespace {
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

TEST_CASE("core: fast_atan2 is within 2 ulp of std::atan2 in every octant and at every scale", "[core]") {
  toorad::Rng rng(17);
  double worst = 0;
  for (int k = 0; k < 4000000; ++k) {
    double x, y;
    switch (k % 4) {
      case 0:  // the unit square: what the IK feeds it
        x = rng.uniform(-1, 1);
        y = rng.uniform(-1, 1);
        break;
      case 1: {  // every angle, radius 1e-5 … 1e5
        const double angle = rng.uniform(-toorad::kPi, toorad::kPi), radius = std::pow(10.0, rng.uniform(-5, 5));
        x = radius * std::cos(angle);
        y = radius * std::sin(angle);
        break;
      }
      case 2: {  // independent magnitudes: ratios from 1e-300 to 1e300 (one draw per statement)
        const double sign_x = rng.uniform() < 0.5 ? -1 : 1;
        x = sign_x * std::pow(10.0, rng.uniform(-150, 150));
        const double sign_y = rng.uniform() < 0.5 ? -1 : 1;
        y = sign_y * std::pow(10.0, rng.uniform(-150, 150));
        break;
      }
      default: {  // near the table's breakpoints t = k/8 and the diagonals
        x = rng.uniform(0.5, 2);
        const double breakpoint = static_cast<double>(rng.uniform_int(9)) / 8;
        y = x * (breakpoint + rng.uniform(-1e-9, 1e-9));
        if (rng.uniform() < 0.5) std::swap(x, y);
        if (rng.uniform() < 0.5) x = -x;
        if (rng.uniform() < 0.5) y = -y;
      }
    }
    worst = std::max(worst, ulps(toorad::fast_atan2(y, x), std::atan2(y, x)));
  }
  CHECK(worst <= 2.0);
  // float arguments are computed in double and rounded once.
  for (int k = 0; k < 100000; ++k) {
    const auto x = static_cast<float>(rng.uniform(-3, 3)), y = static_cast<float>(rng.uniform(-3, 3));
    CHECK(toorad::fast_atan2(y, x) == static_cast<float>(std::atan2(static_cast<double>(y), static_cast<double>(x))));
  }
}

TEST_CASE("core: fast_atan2 keeps std::atan2's special cases bit for bit", "[core]") {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double values[] = {0.0, -0.0, 1.0, -1.0, 1e-310, -1e-310, 1e300, -1e300, inf, -inf};
  for (double y : values) {
    for (double x : values) {
      INFO("y = " << y << ", x = " << x);
      const bool special = x == 0 || y == 0 || std::isinf(x) || std::isinf(y);
      if (special) {
        CHECK(same_bits(toorad::fast_atan2(y, x), std::atan2(y, x)));  // signed zeros, ±π, ±π/2, ±π/4 …
      } else {
        CHECK(ulps(toorad::fast_atan2(y, x), std::atan2(y, x)) <= 2.0);
        CHECK(std::signbit(toorad::fast_atan2(y, x)) == std::signbit(std::atan2(y, x)));
      }
    }
  }
  CHECK(std::isnan(toorad::fast_atan2(nan, 1.0)));
  CHECK(std::isnan(toorad::fast_atan2(1.0, nan)));
  CHECK(toorad::fast_atan2(0.0, -1.0) == toorad::kPi);
  CHECK(toorad::fast_atan2(-0.0, -1.0) == -toorad::kPi);
  CHECK(toorad::fast_atan2(1.0, 1.0) == toorad::kPi / 4);
}
