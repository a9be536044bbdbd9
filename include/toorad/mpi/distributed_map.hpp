#pragma once
/// @file
/// distributed_map: parallel_for's contract (core/parallel.hpp) over the ranks of an MPI session
/// and each rank's threads, with the results gathered on every rank.
///
/// Index i belongs to rank i mod K (K ranks: neighbouring indices, which often cost alike, go to
/// different ranks). Each rank computes its indices on its own thread pool, then every rank
/// receives every result (MPI_Allgatherv) and places it at its index. Nothing is reduced: out[i]
/// is f(i), so the results are the same bytes for any rank count and any thread count, provided
/// f(i) depends on i alone (its random numbers from a stream derived from i).

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "toorad/core/check.hpp"
#include "toorad/core/parallel.hpp"
#include "toorad/mpi/mpi_session.hpp"

namespace toorad {

/// The number of the n indices that rank `rank` of `ranks` computes: those i < n with
/// i mod ranks = rank.
constexpr std::size_t distributed_share(std::size_t n, int rank, int ranks) noexcept {
  const auto r = static_cast<std::size_t>(rank), k = static_cast<std::size_t>(ranks);
  return n > r ? (n - r + k - 1) / k : 0;
}

/// out[i] = f(i) for every i in [0, n) on every rank (see the file comment). T: trivially copyable
/// (sent as bytes); f: callable as T(std::size_t), thread-safe as parallel_for requires; `pool` may
/// be null (this rank's indices in order on the calling thread).
/// Collective: every rank calls it with the same n. If f throws on any rank, no rank gathers: the
/// rank that caught the exception rethrows it, the others throw std::runtime_error naming that a
/// rank failed, so no rank waits for results that will not come.
/// Communication: each rank sends distributed_share(n, rank, K) · sizeof(T) bytes and receives
/// n · sizeof(T).
/// Allocation: this rank's results and the gathered ones (n · sizeof(T) bytes); `out` is resized to n.
/// Complexity: n calls of f over the ranks; O(n) copying.
/// @throws InvalidArgument if n · sizeof(T) exceeds MpiSession::kMaxBytes; std::runtime_error if an
///         MPI call fails or f failed on another rank; whatever f threw on this rank.
template <class T, class F>
void distributed_map(const MpiSession& mpi, ThreadPool* pool, std::size_t n, F&& f, std::vector<T>& out) {
  static_assert(std::is_trivially_copyable_v<T>, "distributed_map sends the results as bytes");
  TOORAD_CHECK(n <= static_cast<std::size_t>(MpiSession::kMaxBytes) / sizeof(T), "distributed_map: ", n, " results of ",
               sizeof(T), " bytes exceed one message's ", MpiSession::kMaxBytes, " bytes");
  const int ranks = mpi.size(), rank = mpi.rank();
  const std::size_t mine = distributed_share(n, rank, ranks);
  std::vector<T> local(mine);
  std::exception_ptr error;
  try {
    parallel_for(pool, mine, [&](std::size_t j) {
      local[j] = f(static_cast<std::size_t>(rank) + j * static_cast<std::size_t>(ranks));
    });
  } catch (...) {
    error = std::current_exception();
  }
  if (mpi.any(error != nullptr)) {
    if (error) std::rethrow_exception(error);
    throw std::runtime_error("distributed_map: the work failed on another rank");
  }
  std::vector<int> counts(static_cast<std::size_t>(ranks)), offsets(static_cast<std::size_t>(ranks));
  int offset = 0;
  for (int r = 0; r < ranks; ++r) {
    counts[static_cast<std::size_t>(r)] = static_cast<int>(distributed_share(n, r, ranks) * sizeof(T));
    offsets[static_cast<std::size_t>(r)] = offset;
    offset += counts[static_cast<std::size_t>(r)];
  }
  std::vector<T> gathered(n);
  check_mpi(MPI_Allgatherv(local.data(), static_cast<int>(mine * sizeof(T)), MPI_BYTE, gathered.data(), counts.data(),
                           offsets.data(), MPI_BYTE, mpi.comm()),
            "MPI_Allgatherv");
  out.resize(n);
  std::size_t at = 0;  // rank r's results lie together, in its index order
  for (int r = 0; r < ranks; ++r)
    for (std::size_t j = 0, m = distributed_share(n, r, ranks); j < m; ++j)
      out[static_cast<std::size_t>(r) + j * static_cast<std::size_t>(ranks)] = gathered[at++];
}

}  // namespace toorad
