#include <catch2/catch.hpp>

#include <cmath>

#include <toorad/core/constants.hpp>
#include <toorad/optim/cmaes_parameters.hpp>

using toorad::cmaes_parameters;

namespace {
struct PycmaRow {
  int n, lambda, mu;
  double mu_eff, c_sigma, d_sigma, c_c, c1, c_mu, sum_negative;
};
// pycma 4.4.0 defaults, read from live pycma instances (`cma.CMAEvolutionStrategy(...).sp`).
constexpr PycmaRow kPycma[] = {
    {2, 6, 3, 2.02861, 0.57317, 1.57317, 0.62455, 0.154815, 0.085593, -2.20732},
    {4, 8, 4, 2.60018, 0.47918, 1.47918, 0.50000, 0.065167, 0.063977, -2.01860},
    {10, 10, 5, 3.16730, 0.31961, 1.31961, 0.29499, 0.015284, 0.023552, -1.64895},
    {20, 12, 6, 3.72946, 0.21435, 1.21435, 0.17177, 0.004372, 0.009217, -1.47440},
    {40, 15, 7, 4.54092, 0.13758, 1.13758, 0.09301, 0.001169, 0.003405, -1.34342},
};
}  // namespace

TEST_CASE("optim: default CMA-ES parameters equal pycma's", "[optim][cmaes]") {
  for (const PycmaRow& row : kPycma) {
    CAPTURE(row.n);
    const auto p = cmaes_parameters<double>(row.n);
    REQUIRE(p.lambda == row.lambda);
    REQUIRE(p.mu == row.mu);
    // The table is rounded to 5 decimals (c1, c_mu: 6): allow half a unit in the last place.
    const double eps = 1e-5;
    CHECK(p.mu_eff == Approx(row.mu_eff).epsilon(eps).margin(5e-6));
    CHECK(p.c_sigma == Approx(row.c_sigma).epsilon(eps).margin(5e-6));
    CHECK(p.d_sigma == Approx(row.d_sigma).epsilon(eps).margin(5e-6));
    CHECK(p.c_c == Approx(row.c_c).epsilon(eps).margin(5e-6));
    CHECK(p.c1 == Approx(row.c1).epsilon(eps).margin(5e-7));
    CHECK(p.c_mu == Approx(row.c_mu).epsilon(eps).margin(5e-7));
    double positive = 0, negative = 0;
    for (int i = 0; i < p.lambda; ++i) (p.weights[i] > 0 ? positive : negative) += p.weights[i];
    CHECK(negative == Approx(row.sum_negative).epsilon(eps).margin(5e-6));
    CHECK(positive == Approx(1.0).epsilon(1e-14));
    CHECK(p.sum_weights == Approx(1.0 + negative).epsilon(1e-14));
    // weights are sorted and the first μ are the positive ones
    for (int i = 0; i + 1 < p.lambda; ++i) CHECK(p.weights[i] >= p.weights[i + 1]);
    CHECK(p.weights[p.mu - 1] > 0);
  }
  // n = 4: pycma's positive weights.
  const auto p4 = cmaes_parameters<double>(4);
  CHECK(p4.weights[0] == Approx(0.52993).epsilon(2e-5));
  CHECK(p4.weights[1] == Approx(0.28571).epsilon(2e-5));
  CHECK(p4.weights[2] == Approx(0.14286).epsilon(2e-5));
  CHECK(p4.weights[3] == Approx(0.04150).epsilon(2e-4));
}

TEST_CASE("optim: zero decay: c1 + c_mu * sum(w) = 0 unless a cap binds", "[optim][cmaes]") {
  // For n = 4..40 pycma's negative weights sum to −(1 + c1/c_mu) (table T5); for n = 2 the
  // μ_eff⁻ cap binds (−2.207), so C decays slightly: c1 + c_mu Σw > 0.
  for (int n : {4, 7, 10, 20, 40}) {
    const auto p = cmaes_parameters<double>(n);
    CAPTURE(n);
    REQUIRE(p.c1 + p.c_mu * p.sum_weights == Approx(0.0).margin(1e-15));
  }
  for (int n : {1, 2, 3})
    REQUIRE(cmaes_parameters<double>(n).c1 +
                cmaes_parameters<double>(n).c_mu * cmaes_parameters<double>(n).sum_weights >
            0);
  // With a huge population c_mu is large and the positive-definiteness cap binds: decay ≥ 0.
  const auto big = cmaes_parameters<double>(2, 200);
  REQUIRE(big.c1 + big.c_mu * big.sum_weights >= -1e-15);
  REQUIRE(1 - big.c1 - big.c_mu * big.sum_weights <= 1 + 1e-15);
}

TEST_CASE("optim: expected norm of a standard normal vector is exact", "[optim][cmaes]") {
  REQUIRE(cmaes_parameters<double>(1).chi_n == Approx(std::sqrt(2.0 / toorad::kPi)).epsilon(1e-14));
  REQUIRE(cmaes_parameters<double>(2).chi_n == Approx(std::sqrt(toorad::kPi / 2.0)).epsilon(1e-14));
  REQUIRE(cmaes_parameters<double>(3).chi_n == Approx(2.0 * std::sqrt(2.0 / toorad::kPi)).epsilon(1e-14));
  // Where the asymptotic series takes over (n > 100) it stays within 1e-7 of the exact value.
  auto exact = [](double n) { return std::sqrt(2.0) * std::exp(std::lgamma((n + 1) / 2) - std::lgamma(n / 2)); };
  REQUIRE(cmaes_parameters<double>(100).chi_n == Approx(exact(100)).epsilon(1e-13));
  REQUIRE(cmaes_parameters<double>(101).chi_n == Approx(exact(101)).epsilon(1e-7));
  REQUIRE(cmaes_parameters<double>(400).chi_n == Approx(exact(400)).epsilon(1e-8));
}

TEST_CASE("optim: custom lambda and mu and the non-active variant", "[optim][cmaes]") {
  const auto p = cmaes_parameters<double>(4, 20, 5);
  REQUIRE(p.lambda == 20);
  REQUIRE(p.mu == 5);
  for (int i = 0; i < 5; ++i) REQUIRE(p.weights[i] > 0);
  for (int i = 5; i < 20; ++i) REQUIRE(p.weights[i] < 0);
  const auto passive = cmaes_parameters<double>(4, 0, 0, false);
  for (int i = passive.mu; i < passive.lambda; ++i) REQUIRE(passive.weights[i] == 0.0);
  REQUIRE(passive.sum_weights == Approx(1.0));
}

TEST_CASE("optim: bad parameter arguments are rejected by name", "[optim][cmaes]") {
  REQUIRE_THROWS_WITH(cmaes_parameters<double>(0), Catch::Contains("n = 0"));
  REQUIRE_THROWS_WITH(cmaes_parameters<double>(4, 1), Catch::Contains("CmaesOptions.lambda = 1"));
  REQUIRE_THROWS_WITH(cmaes_parameters<double>(4, 8, 9), Catch::Contains("CmaesOptions.mu = 9"));
  REQUIRE_THROWS_AS(cmaes_parameters<double>(4, -3), toorad::InvalidArgument);
}
