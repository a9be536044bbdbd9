#include <catch2/catch.hpp>

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <toorad/core/parallel.hpp>
#include <toorad/core/random.hpp>

#include "support/alloc_guard.hpp"

namespace {
// Index-owned work: a seeded stream per index, as the determinism contract asks.
std::vector<double> compute(toorad::ThreadPool* pool, std::size_t n) {
  std::vector<double> out(n);
  toorad::parallel_for(pool, n, [&](std::size_t i) {
    toorad::Rng rng(99, i);
    double s = 0;
    for (int k = 0; k < 200; ++k) s += rng.normal();
    out[i] = s;
  });
  return out;
}
}  // namespace

TEST_CASE("core: parallel_for calls every index exactly once", "[core]") {
  for (int threads : {1, 2, 3, 8}) {
    toorad::ThreadPool pool(threads);
    REQUIRE(pool.size() == threads);
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{1000}}) {
      std::vector<std::atomic<int>> hits(n);
      toorad::parallel_for(&pool, n, [&](std::size_t i) { hits[i].fetch_add(1); });
      for (auto& h : hits) REQUIRE(h.load() == 1);
    }
  }
}

TEST_CASE("core: parallel results are bit-identical for any thread count", "[core]") {
  const std::vector<double> serial = compute(nullptr, 257);
  for (int threads : {1, 2, 4, 7}) {
    toorad::ThreadPool pool(threads);
    for (int repeat = 0; repeat < 3; ++repeat) REQUIRE(compute(&pool, 257) == serial);
  }
}

TEST_CASE("core: an exception in a task reaches the caller after all tasks ended", "[core]") {
  toorad::ThreadPool pool(3);
  std::atomic<int> done{0};
  REQUIRE_THROWS_AS(pool.run(100,
                             [&](std::size_t i) {
                               done.fetch_add(1);
                               if (i == 17) throw std::runtime_error("task 17");
                             }),
                    std::runtime_error);
  REQUIRE(done.load() == 100);
  // The pool is still usable afterwards.
  REQUIRE(compute(&pool, 50) == compute(nullptr, 50));
}

TEST_CASE("core: nested parallel_for on the same pool runs inline instead of deadlocking", "[core]") {
  toorad::ThreadPool pool(2);
  std::vector<std::vector<int>> grid(6, std::vector<int>(5, 0));
  toorad::parallel_for(&pool, grid.size(), [&](std::size_t i) {
    toorad::parallel_for(&pool, grid[i].size(), [&](std::size_t j) { grid[i][j] = int(i * 10 + j); });
  });
  for (std::size_t i = 0; i < grid.size(); ++i)
    for (std::size_t j = 0; j < grid[i].size(); ++j) REQUIRE(grid[i][j] == int(i * 10 + j));
}

TEST_CASE("core: ThreadPool rejects a negative thread count", "[core]") {
  REQUIRE_THROWS_WITH(toorad::ThreadPool(-1), Catch::Contains("ThreadPool.threads = -1"));
  toorad::ThreadPool all(0);
  REQUIRE(all.size() >= 1);
}

TEST_CASE("core: ThreadPool::run allocates nothing", "[core][alloc]") {
  toorad::ThreadPool pool(2);
  std::vector<double> out(64, 0.0);
  auto body = [&](std::size_t i) { out[i] += double(i); };
  pool.run(out.size(), body);  // warm-up
  long count = 0;
  {
    toorad::test::AllocScope scope;
    for (int r = 0; r < 100; ++r) pool.run(out.size(), body);
    count = scope.count();  // counts this thread's allocations (the caller's share of the work)
  }
  REQUIRE(count == 0);
  REQUIRE(out[63] == Approx(63.0 * 101));
}

TEST_CASE("core: process_share splits the indices round the processes", "[core]") {
  for (int size : {1, 2, 3, 7}) {
    for (std::size_t n : {0u, 1u, 2u, 6u, 7u, 8u, 100u}) {
      CAPTURE(size, n);
      std::size_t total = 0;
      for (int r = 0; r < size; ++r) {
        std::size_t owned = 0;
        for (std::size_t i = 0; i < n; ++i) owned += i % static_cast<std::size_t>(size) == static_cast<std::size_t>(r);
        CHECK(toorad::process_share(n, r, size) == owned);
        total += owned;
      }
      CHECK(total == n);
    }
  }
}

TEST_CASE("core: parallel_map without a group is f of every index for any thread count", "[core]") {
  auto f = [](std::size_t i) {
    toorad::Rng rng(5, i);
    return rng.uniform();
  };
  std::vector<double> serial;
  toorad::parallel_map(nullptr, nullptr, 257, f, serial);
  REQUIRE(serial.size() == 257);
  for (std::size_t i = 0; i < serial.size(); ++i) CHECK(serial[i] == f(i));
  for (int threads : {1, 2, 3}) {
    toorad::ThreadPool pool(threads);
    std::vector<double> out(3, -1.0);  // resized
    toorad::parallel_map(&pool, nullptr, 257, f, out);
    CHECK(out == serial);
  }
  std::vector<int> none(4, 1);
  toorad::parallel_map(
      nullptr, nullptr, 0, [](std::size_t) { return 0; }, none);
  CHECK(none.empty());
  CHECK_THROWS_WITH(toorad::parallel_map(
                        nullptr, nullptr, 5,
                        [](std::size_t i) -> int {
                          if (i == 3) throw std::runtime_error("index 3 failed");
                          return 0;
                        },
                        none),
                    "index 3 failed");
}
