#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <toorad/core/check.hpp>
#include <toorad/core/parallel.hpp>
#include <toorad/core/random.hpp>
#include <toorad/mpi/mpi_process_group.hpp>

#include "mpi/mpi_test_support.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::mpi_session;

namespace {

struct Result {
  std::uint64_t index;
  double value;
  int rank;
};

}  // namespace

TEST_CASE("mpi: parallel_map over the ranks gives every rank f of every index in index order", "[mpi]") {
  const MpiSession& mpi = mpi_session();
  const MpiProcessGroup group(mpi);
  CHECK(group.rank() == mpi.rank());
  CHECK(group.size() == mpi.size());
  ThreadPool pool(2);
  for (ThreadPool* threads : {static_cast<ThreadPool*>(nullptr), &pool}) {
    for (std::size_t n : {0u, 1u, 2u, 5u, 101u}) {
      CAPTURE(n, threads != nullptr);
      std::vector<Result> out(3);
      parallel_map(
          threads, &group, n,
          [&](std::size_t i) {
            Rng rng(20261224, i);  // a stream of its own per index: the same value on any rank
            return Result{i, rng.uniform(), mpi.rank()};
          },
          out);
      REQUIRE(out.size() == n);
      for (std::size_t i = 0; i < n; ++i) {
        Rng rng(20261224, i);
        CHECK(out[i].index == i);
        CHECK(out[i].value == rng.uniform());
        CHECK(out[i].rank == static_cast<int>(i % static_cast<std::size_t>(mpi.size())));  // its owner computed it
      }
    }
  }
}

TEST_CASE("mpi: parallel_map over the ranks fails on every rank when f throws on one", "[mpi]") {
  const MpiSession& mpi = mpi_session();
  const MpiProcessGroup group(mpi);
  const std::size_t last_rank = static_cast<std::size_t>(mpi.size() - 1);
  const std::size_t bad = last_rank + static_cast<std::size_t>(mpi.size());  // the last rank's second index
  std::vector<int> out;
  auto run = [&] {
    parallel_map(
        nullptr, &group, bad + 1,
        [&](std::size_t i) {
          TOORAD_CHECK(i != bad, "index ", i, " cannot be computed");
          return static_cast<int>(i);
        },
        out);
  };
  if (static_cast<std::size_t>(mpi.rank()) == last_rank) {
    CHECK(toorad::test::invalid_argument_message(run) == "index " + std::to_string(bad) + " cannot be computed");
  } else {
    try {
      run();
      FAIL("parallel_map returned on a rank although another rank failed");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()) == "parallel_map: the work failed on another process");
    }
  }
  // The ranks are still in step: a collective after the failure meets.
  parallel_map(
      nullptr, &group, 4, [](std::size_t i) { return static_cast<int>(2 * i); }, out);
  CHECK(out == std::vector<int>{0, 2, 4, 6});
}
