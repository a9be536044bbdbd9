#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <toorad/core/random.hpp>

#include "support/alloc_guard.hpp"

using toorad::Rng;

TEST_CASE("core: SplitMix64 and the seeded xoshiro256++ stream match independent reference values", "[core]") {
  // Values computed outside C++ from the published algorithms (SplitMix64 from state 0 is the
  // well-known e220a8397b1dcdaf, 6e789e6aa1b965f4, ...).
  std::uint64_t state = 0;
  REQUIRE(toorad::splitmix64(state) == 0xe220a8397b1dcdafULL);
  REQUIRE(toorad::splitmix64(state) == 0x6e789e6aa1b965f4ULL);
  REQUIRE(toorad::splitmix64(state) == 0x06c45d188009454fULL);
  Rng rng(42, 7);
  REQUIRE(rng() == 0x25234ee1b8834e93ULL);
  REQUIRE(rng() == 0x8d0024fb23e3f3ebULL);
  REQUIRE(rng() == 0x42c8a408ee7f1a6bULL);
}

TEST_CASE("core: normal stream is pinned (regression values)", "[core]") {
  // Recorded from this implementation: a change here changes every seeded result in toorad.
  Rng rng(2026, 0);
  std::vector<double> first(5);
  for (double& x : first) x = rng.normal();
  Rng again(2026, 0);
  for (double x : first) REQUIRE(again.normal() == x);
  CHECK(first[0] == Approx(0.41736939176638937).epsilon(1e-15));
  CHECK(first[4] == Approx(0.17807760753060264).epsilon(1e-15));
}

TEST_CASE("core: streams of neighbouring seeds and indices are unrelated", "[core]") {
  const std::uint64_t pairs[][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}, {0x9e3779b97f4a7c15ULL, 0}, {2, 0}};
  std::vector<std::uint64_t> firsts;
  for (const auto& p : pairs) firsts.push_back(Rng(p[0], p[1])());
  std::sort(firsts.begin(), firsts.end());
  REQUIRE(std::adjacent_find(firsts.begin(), firsts.end()) == firsts.end());
  // Bits of two adjacent streams agree about half of the time.
  Rng a(5, 0), b(5, 1);
  int equal_bits = 0;
  for (int i = 0; i < 1000; ++i) equal_bits += 64 - __builtin_popcountll(a() ^ b());
  REQUIRE(equal_bits / 64000.0 == Approx(0.5).margin(0.01));
}

TEST_CASE("core: uniform draws lie in the unit interval with the right moments", "[core]") {
  Rng rng(11);
  double sum = 0, sum_sq = 0, lo = 1, hi = 0;
  const int n = 1000000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
    sum_sq += u * u;
  }
  REQUIRE(lo >= 0.0);
  REQUIRE(hi < 1.0);
  REQUIRE(sum / n == Approx(0.5).margin(0.002));
  REQUIRE(sum_sq / n - (sum / n) * (sum / n) == Approx(1.0 / 12).margin(0.001));
}

TEST_CASE("core: uniform_int is unbiased (chi-square) and handles edge cases", "[core]") {
  Rng rng(3);
  REQUIRE(rng.uniform_int(0) == 0);
  REQUIRE(rng.uniform_int(1) == 0);
  const int k = 7, n = 700000;
  std::vector<int> counts(k, 0);
  for (int i = 0; i < n; ++i) ++counts[static_cast<std::size_t>(rng.uniform_int(k))];
  double chi2 = 0;
  for (int c : counts) chi2 += (c - n / k) * double(c - n / k) / (n / k);
  REQUIRE(chi2 < 22.5);  // 99.9 % quantile of chi-square with 6 degrees of freedom
  // n close to 2^64 exercises the rejection step without bias toward small values.
  const std::uint64_t big = (std::uint64_t{1} << 63) + 12345;
  int below_half = 0;
  for (int i = 0; i < 10000; ++i) {
    const std::uint64_t v = rng.uniform_int(big);
    REQUIRE(v < big);
    below_half += v < big / 2;
  }
  REQUIRE(below_half / 10000.0 == Approx(0.5).margin(0.03));
}

namespace {
double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }
}  // namespace

TEST_CASE("core: ziggurat normals have the standard normal distribution", "[core]") {
  Rng rng(20261213);
  const int n = 400000;
  std::vector<double> xs(n);
  double m1 = 0, m2 = 0, m3 = 0, m4 = 0;
  int tail = 0;
  for (double& x : xs) {
    x = rng.normal();
    m1 += x;
    m2 += x * x;
    m3 += x * x * x;
    m4 += x * x * x * x;
    tail += std::abs(x) > toorad::detail::kZigR;
  }
  REQUIRE(m1 / n == Approx(0.0).margin(0.006));
  REQUIRE(m2 / n == Approx(1.0).margin(0.01));
  REQUIRE(m3 / n == Approx(0.0).margin(0.03));
  REQUIRE(m4 / n == Approx(3.0).margin(0.06));
  // The tail beyond the base strip (sampled by a separate method) has the right mass.
  const double tail_p = 2 * (1 - normal_cdf(toorad::detail::kZigR));
  REQUIRE(tail / double(n) == Approx(tail_p).margin(4 * std::sqrt(tail_p / n)));
  // Kolmogorov–Smirnov distance against Φ.
  std::sort(xs.begin(), xs.end());
  double ks = 0;
  for (int i = 0; i < n; ++i) {
    const double F = normal_cdf(xs[static_cast<std::size_t>(i)]);
    ks = std::max({ks, std::abs(F - double(i) / n), std::abs(F - double(i + 1) / n)});
  }
  REQUIRE(ks < 1.95 / std::sqrt(double(n)));  // 99.9 % critical value
}

TEST_CASE("core: embedded ziggurat tables satisfy their defining recurrence", "[core]") {
  using toorad::detail::kZigF;
  using toorad::detail::kZigX;
  const double v = 9.91256303526217e-3;
  auto f = [](double x) { return std::exp(-0.5 * x * x); };
  REQUIRE(kZigX[1] == toorad::detail::kZigR);
  REQUIRE(kZigX[0] == Approx(v / f(kZigX[1])).epsilon(1e-14));
  REQUIRE(kZigX[128] == 0.0);
  for (int i = 1; i < 127; ++i) {
    REQUIRE(kZigX[i + 1] == Approx(std::sqrt(-2 * std::log(f(kZigX[i]) + v / kZigX[i]))).epsilon(1e-12));
    // every strip has area v
    REQUIRE(kZigX[i] * (kZigF[i + 1] - kZigF[i]) == Approx(v).epsilon(1e-9));
  }
  REQUIRE(kZigX[127] * (1 - kZigF[127]) == Approx(v).epsilon(1e-8));  // the top strip closes at f = 1
  for (int i = 0; i < 129; ++i) REQUIRE(kZigF[i] == Approx(f(kZigX[i])).epsilon(1e-14));
}

TEST_CASE("core: drawing random numbers allocates nothing", "[core][alloc]") {
  Rng rng(1);
  double sink = 0;
  long count = 0;
  {
    toorad::test::AllocScope scope;
    for (int i = 0; i < 10000; ++i) sink += rng.normal() + rng.uniform() + double(rng.uniform_int(10));
    count = scope.count();
  }
  REQUIRE(count == 0);
  REQUIRE(std::isfinite(sink));
}
