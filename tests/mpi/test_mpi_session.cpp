#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include <toorad/mpi/mpi_session.hpp>

#include "mpi/mpi_test_support.hpp"

using toorad::MpiSession;
using toorad::test::mpi_session;

TEST_CASE("mpi: the session knows its rank among the ranks", "[mpi]") {
  const MpiSession& mpi = mpi_session();
  CHECK(mpi.size() >= 1);
  CHECK(mpi.rank() >= 0);
  CHECK(mpi.rank() < mpi.size());
  CHECK(mpi.root() == (mpi.rank() == 0));
}

TEST_CASE("mpi: every rank leaves a broadcast with rank 0's values", "[mpi]") {
  const MpiSession& mpi = mpi_session();
  int status = mpi.root() ? 7 : -1;
  mpi.broadcast(status);
  CHECK(status == 7);
  std::string text = mpi.root() ? "rank 0's message" : "";
  mpi.broadcast(text);
  CHECK(text == "rank 0's message");
  std::vector<int> values;
  if (mpi.root()) values = {4, 8, 15, 16, 23, 42};
  else values = {1};
  mpi.broadcast(values);
  CHECK(values == std::vector<int>{4, 8, 15, 16, 23, 42});
  std::vector<double> none = mpi.root() ? std::vector<double>{} : std::vector<double>{1.0, 2.0};
  mpi.broadcast(none);
  CHECK(none.empty());
}

TEST_CASE("mpi: any is the logical or over the ranks", "[mpi]") {
  const MpiSession& mpi = mpi_session();
  CHECK_FALSE(mpi.any(false));
  CHECK(mpi.any(true));
  CHECK(mpi.any(mpi.rank() == mpi.size() - 1));  // one rank only
}
