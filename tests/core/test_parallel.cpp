#include <catch2/catch.hpp>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <toorad/core/parallel.hpp>
#include <toorad/core/random.hpp>

#include "support/alloc_guard.hpp"

namespace {

// A ProcessGroup of threads in one process: what the processes of an MPI job do, with a barrier for
// the collectives, so that parallel_map's split and sharing are tested without MPI.
struct Board {
  explicit Board(int processes) : size(processes) {}
  std::mutex m;
  std::condition_variable cv;
  int size;
  int arrived = 0;
  std::uint64_t round = 0;
  bool flag = false, result = false;
  std::vector<unsigned char> items;
};

class ThreadGroup final : public toorad::ProcessGroup {
 public:
  ThreadGroup(Board& board, int rank) : board_(&board), rank_(rank) {}
  int rank() const noexcept override { return rank_; }
  int size() const noexcept override { return board_->size; }
  bool any(bool failed) const override {
    std::unique_lock<std::mutex> lock(board_->m);
    board_->flag = board_->flag || failed;
    wait(lock, [&] {
      board_->result = board_->flag;
      board_->flag = false;
    });
    return board_->result;
  }
  void share(void* items, std::size_t n, std::size_t bytes) const override {
    auto* data = static_cast<unsigned char*>(items);
    std::unique_lock<std::mutex> lock(board_->m);
    board_->items.resize(n * bytes);
    for (std::size_t i = static_cast<std::size_t>(rank_); i < n; i += static_cast<std::size_t>(board_->size))
      std::memcpy(board_->items.data() + i * bytes, data + i * bytes, bytes);
    wait(lock, [] {});
    std::memcpy(data, board_->items.data(), n * bytes);
    wait(lock, [] {});  // nobody writes the next round's items before everyone has read these
  }

 private:
  template <class Last>
  void wait(std::unique_lock<std::mutex>& lock, Last last) const {
    const std::uint64_t round = board_->round;
    if (++board_->arrived == board_->size) {
      last();
      board_->arrived = 0;
      ++board_->round;
      board_->cv.notify_all();
    } else {
      board_->cv.wait(lock, [&] { return board_->round != round; });
    }
  }
  Board* board_;
  int rank_;
};

struct Computed {
  double value;
  int by;
};

}  // namespace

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

TEST_CASE("core: parallel_map over a group splits the indices and gives every process all results", "[core]") {
  constexpr int kProcesses = 3;
  constexpr std::size_t kCount = 50;
  Board board(kProcesses);
  std::vector<std::vector<Computed>> out(kProcesses);
  std::vector<std::string> errors(kProcesses);
  std::vector<std::thread> processes;
  for (int r = 0; r < kProcesses; ++r)
    processes.emplace_back([&, r] {
      const ThreadGroup group(board, r);
      toorad::ThreadPool pool(2);
      toorad::parallel_map(
          &pool, &group, kCount,
          [&](std::size_t i) {
            toorad::Rng rng(9, i);
            return Computed{rng.uniform(), r};
          },
          out[static_cast<std::size_t>(r)]);
      // One process fails: every process throws, none waits for the missing results.
      std::vector<int> none;
      try {
        toorad::parallel_map(
            nullptr, &group, kCount,
            [&](std::size_t i) -> int {
              if (i == 7) throw std::runtime_error("index 7 failed");  // process 7 mod 3 = 1's
              return 0;
            },
            none);
      } catch (const std::exception& e) {
        errors[static_cast<std::size_t>(r)] = e.what();
      }
    });
  for (std::thread& t : processes) t.join();
  for (int r = 0; r < kProcesses; ++r) {
    CAPTURE(r);
    const std::vector<Computed>& o = out[static_cast<std::size_t>(r)];
    REQUIRE(o.size() == kCount);
    for (std::size_t i = 0; i < kCount; ++i) {
      toorad::Rng rng(9, i);
      CHECK(o[i].value == rng.uniform());
      CHECK(o[i].by == static_cast<int>(i % kProcesses));  // computed once, by its owner
    }
  }
  CHECK(errors[0] == "parallel_map: the work failed on another process");
  CHECK(errors[1] == "index 7 failed");
  CHECK(errors[2] == "parallel_map: the work failed on another process");
}
