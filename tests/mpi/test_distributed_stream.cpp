#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <toorad/core/check.hpp>
#include <toorad/core/parallel.hpp>
#include <toorad/core/random.hpp>
#include <toorad/mpi/distributed_stream.hpp>
#include <toorad/mpi/mpi_process_group.hpp>

#include "mpi/mpi_test_support.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::mpi_session;

namespace {

struct StreamedValue {
  std::uint64_t index;
  double value;
};

StreamedValue streamed(std::size_t i) {
  Rng rng(77, i);  // a stream of its own per index: the same value on any rank
  return StreamedValue{i, rng.uniform()};
}

}  // namespace

TEST_CASE("mpi: distributed_stream hands rank 0 f of every index in index order", "[mpi]") {
  const MpiSession& mpi = mpi_session();
  ThreadPool pool(2);
  for (ThreadPool* threads : {static_cast<ThreadPool*>(nullptr), &pool}) {
    for (std::size_t batch : {0u, 1u, 3u}) {
      for (std::size_t n : {0u, 1u, 2u, 5u, 101u}) {
        CAPTURE(n, batch, threads != nullptr);
        std::vector<std::size_t> order;
        std::vector<StreamedValue> seen;
        distributed_stream<StreamedValue>(
            mpi, threads, n, [](std::size_t i) { return streamed(i); },
            [&](std::size_t i, const StreamedValue& v) {
              order.push_back(i);
              seen.push_back(v);
            },
            batch);
        if (!mpi.root()) {
          CHECK(order.empty());  // the sink is rank 0's
          continue;
        }
        REQUIRE(order.size() == n);
        for (std::size_t i = 0; i < n; ++i) {
          CHECK(order[i] == i);
          CHECK(seen[i].index == i);
          CHECK(seen[i].value == streamed(i).value);
        }
      }
    }
  }
}

TEST_CASE("mpi: distributed_stream reports a failed rank and leaves the ranks in step", "[mpi]") {
  const MpiSession& mpi = mpi_session();
  const auto last_rank = static_cast<std::size_t>(mpi.size() - 1);
  const std::size_t bad = last_rank + 2 * static_cast<std::size_t>(mpi.size());  // the last rank's third index
  const std::size_t n = bad + 3 * static_cast<std::size_t>(mpi.size());
  std::vector<std::size_t> order;
  auto run = [&] {
    distributed_stream<int>(
        mpi, nullptr, n,
        [&](std::size_t i) {
          TOORAD_CHECK(i != bad, "index ", i, " cannot be computed");
          return static_cast<int>(i);
        },
        [&](std::size_t i, const int&) { order.push_back(i); }, 1);
  };
  const std::string message = "index " + std::to_string(bad) + " cannot be computed";
  if (static_cast<std::size_t>(mpi.rank()) == last_rank) {
    CHECK(toorad::test::invalid_argument_message(run) == message);
  } else if (mpi.root()) {
    try {
      run();
      FAIL("distributed_stream returned on rank 0 although a rank failed");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()) == "distributed_stream: rank " + std::to_string(last_rank) + " failed: " + message);
    }
  } else {
    run();  // the other ranks send everything and return
  }
  if (mpi.root()) {
    // The sink saw every index before the failed one, and nothing past it.
    REQUIRE(order.size() == bad);
    for (std::size_t i = 0; i < bad; ++i) CHECK(order[i] == i);
  }
  // No message was left behind: the next collectives meet and see only their own results.
  std::vector<int> out;
  const MpiProcessGroup group(mpi);
  parallel_map(
      nullptr, &group, 5, [](std::size_t i) { return static_cast<int>(3 * i); }, out);
  CHECK(out == std::vector<int>{0, 3, 6, 9, 12});
  std::vector<std::size_t> again;
  distributed_stream<int>(
      mpi, nullptr, 4, [](std::size_t i) { return static_cast<int>(i); },
      [&](std::size_t i, const int& v) {
        CHECK(static_cast<std::size_t>(v) == i);
        again.push_back(i);
      },
      1);
  if (mpi.root()) CHECK(again == std::vector<std::size_t>{0, 1, 2, 3});
}
