#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include <toorad/core/latin_hypercube.hpp>

#include "support/invalid_argument.hpp"

using namespace toorad;

TEST_CASE("core: a Latin hypercube puts one point in every stratum of every axis", "[core]") {
  const Vec<double, 3> lower(-1, 0, 2), upper(1, 10, 2.5);
  const int n = 97;
  const Eigen::Matrix<double, 3, Eigen::Dynamic> x = latin_hypercube<double, 3>(lower, upper, n, 9);
  REQUIRE(x.cols() == n);
  for (int d = 0; d < 3; ++d) {
    std::vector<int> hits(static_cast<std::size_t>(n), 0);
    for (int i = 0; i < n; ++i) {
      CHECK(x(d, i) >= lower[d]);
      CHECK(x(d, i) <= upper[d]);
      const int stratum = std::min(n - 1, static_cast<int>((x(d, i) - lower[d]) / (upper[d] - lower[d]) * n));
      ++hits[static_cast<std::size_t>(stratum)];
    }
    CHECK(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 1; }));
  }
  // Deterministic for a seed, different for another.
  CHECK((latin_hypercube<double, 3>(lower, upper, n, 9) - x).norm() == 0);
  CHECK((latin_hypercube<double, 3>(lower, upper, n, 10) - x).norm() > 0);
  // Axes are not paired up in order (the permutations are independent).
  int same = 0;
  for (int i = 0; i < n; ++i) same += static_cast<int>((x(0, i) + 1) / 2 * n) == static_cast<int>(x(1, i) / 10 * n);
  CHECK(same < n / 4);
}

TEST_CASE("core: Latin hypercube input validation", "[core]") {
  using toorad::test::invalid_argument_message;
  const Vec<double, 2> lo(0, 0), hi(1, 1);
  CHECK(invalid_argument_message([&] { latin_hypercube<double, 2>(lo, hi, 0, 1); }).find("n = 0") != std::string::npos);
  CHECK(invalid_argument_message([&] { latin_hypercube<double, 2>(hi, lo, 5, 1); }).find("axis 0 = [1, 0]") !=
        std::string::npos);
  // A degenerate axis is allowed: every point on it.
  const auto flat = latin_hypercube<double, 2>(lo, Vec<double, 2>(1, 0), 4, 1);
  CHECK(flat.row(1).cwiseAbs().maxCoeff() == 0);
}
