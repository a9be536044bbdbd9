#pragma once
/// @file
/// distributed_stream: f(i) for every index over the ranks of an MPI session and each rank's
/// threads, the results handed to a sink on rank 0 in index order as soon as every earlier one has
/// arrived — for long runs that write their results as they go (label_configurations: a file that
/// a stopped run resumes).
///
/// Index i belongs to rank i mod K (K ranks). Each rank computes its indices in batches of `batch`
/// on its own thread pool (whose threads take the batch's indices as they come free) and, on ranks
/// other than 0, sends each batch's results to rank 0 in one message (a few KB: MPI sends it
/// eagerly, so a rank never waits for rank 0). Rank 0 computes its own batches and, between them,
/// receives what has arrived; the sink sees the results in index order. Nothing is reduced: the
/// sink's sequence is f(0), f(1), … for any rank count and thread count, provided f(i) depends on
/// i alone. Ranks wait for nobody until the end, so uneven costs even out over the run instead of
/// at every batch (the loss is the last batch's imbalance).

#include <algorithm>
#include <cstddef>
#include <cstdint>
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

namespace detail {
inline constexpr int kStreamResultsTag = 1;
inline constexpr int kStreamErrorTag = 2;
}  // namespace detail

/// Computes f(i) for every i in [0, n) over the ranks (see the file comment) and calls
/// sink(i, f(i)) on rank 0 for i = 0, 1, …, n − 1, in that order. T: trivially copyable (sent as
/// bytes); f: callable as T(std::size_t), thread-safe as parallel_for requires; sink: callable as
/// void(std::size_t, const T&), called on rank 0's calling thread only. `batch`: indices per batch
/// of a rank (0: four per thread of the rank's pool). `pool` may be null (serial on the rank).
/// Collective: every rank calls it with the same n and batch.
/// Errors: a rank whose f throws (rank 0: or whose sink throws) computes no more; another rank sends rank 0 the
/// message, and rethrows. Rank 0 goes on receiving until every rank has sent all its batches or its error (so no
/// message is left behind and the ranks stay in step), hands the sink every result up to the first
/// missing one, then rethrows its own exception or throws std::runtime_error naming the first
/// failed rank and its message.
/// Communication: rank r ≠ 0 sends process_share(n, r, K) · sizeof(T) bytes in ⌈share/batch⌉
/// messages; rank 0 receives (n − its share) · sizeof(T).
/// Allocation: on rank 0, n · sizeof(T) bytes of results waiting for their turn and one receive
/// buffer; on every rank, one batch of results.
/// Complexity: n calls of f over the ranks; O(n) copying.
/// @throws InvalidArgument if a batch's results exceed MpiSession::kMaxBytes; std::runtime_error if
///         an MPI call fails or f failed on another rank; whatever f threw on this rank.
template <class T, class F, class Sink>
void distributed_stream(const MpiSession& mpi, ThreadPool* pool, std::size_t n, F&& f, Sink&& sink,
                        std::size_t batch = 0) {
  static_assert(std::is_trivially_copyable_v<T>, "distributed_stream sends the results as bytes");
  const int ranks = mpi.size(), rank = mpi.rank();
  const auto K = static_cast<std::size_t>(ranks), r = static_cast<std::size_t>(rank);
  if (batch == 0) batch = 4 * static_cast<std::size_t>(pool ? pool->size() : 1);
  TOORAD_CHECK(batch <= static_cast<std::size_t>(MpiSession::kMaxBytes) / sizeof(T), "distributed_stream: batch ",
               batch, " of ", sizeof(T), "-byte results exceeds one message's ", MpiSession::kMaxBytes, " bytes");
  const std::size_t mine = process_share(n, rank, ranks);
  std::vector<T> local(std::min(batch, mine));
  // A communicator of this call's own: a rank that has finished and gone on to the next call never
  // has its messages taken for this one's.
  MPI_Comm comm = MPI_COMM_NULL;
  check_mpi(MPI_Comm_dup(mpi.comm(), &comm), "MPI_Comm_dup");
  struct FreeComm {
    MPI_Comm& c;
    ~FreeComm() { MPI_Comm_free(&c); }
  } free_comm{comm};
  // This rank's batch starting at its first-th index into `local`; returns its size.
  auto compute_batch = [&](std::size_t first) {
    const std::size_t count = std::min(batch, mine - first);
    parallel_for(pool, count, [&](std::size_t j) { local[j] = f(r + (first + j) * K); });
    return count;
  };
  if (!mpi.root()) {
    for (std::size_t first = 0; first < mine; first += batch) {
      std::size_t count = 0;
      try {
        count = compute_batch(first);
      } catch (...) {  // rank 0 is told, whatever was thrown, so that it does not wait for this rank
        std::string what = "an exception not derived from std::exception";
        try {
          throw;
        } catch (const std::exception& e) {
          what = e.what();
        } catch (...) {}
        MPI_Send(what.data(), static_cast<int>(what.size()), MPI_BYTE, 0, detail::kStreamErrorTag, comm);
        throw;
      }
      check_mpi(
          MPI_Send(local.data(), static_cast<int>(count * sizeof(T)), MPI_BYTE, 0, detail::kStreamResultsTag, comm),
          "MPI_Send");
    }
    return;
  }
  // Rank 0: every result until its turn comes, and which have come; what each rank has still to send.
  std::vector<T> results(n);
  std::vector<char> arrived(n, 0);
  std::vector<std::size_t> batches_in(K, 0), batches_due(K, 0);
  std::size_t pending = 0;  // ranks other than 0 that have not sent everything
  for (std::size_t s = 1; s < K; ++s) {
    batches_due[s] = (process_share(n, static_cast<int>(s), ranks) + batch - 1) / batch;
    pending += batches_due[s] > 0;
  }
  std::string failure;  // the first failed rank's
  std::vector<char> buffer;
  auto receive = [&](bool wait) {
    while (pending > 0) {
      int ready = 1;
      MPI_Status status;
      if (wait) check_mpi(MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, comm, &status), "MPI_Probe");
      else check_mpi(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, comm, &ready, &status), "MPI_Iprobe");
      if (!ready) return;
      int bytes = 0;
      check_mpi(MPI_Get_count(&status, MPI_BYTE, &bytes), "MPI_Get_count");
      buffer.resize(static_cast<std::size_t>(bytes));
      check_mpi(MPI_Recv(buffer.data(), bytes, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, comm, MPI_STATUS_IGNORE),
                "MPI_Recv");
      const auto source = static_cast<std::size_t>(status.MPI_SOURCE);
      if (status.MPI_TAG == detail::kStreamErrorTag) {  // the rank sends nothing more
        if (failure.empty())
          failure = "distributed_stream: rank " + std::to_string(source) +
                    " failed: " + std::string(buffer.begin(), buffer.end());
        batches_due[source] = batches_in[source];
        --pending;
        continue;
      }
      // Messages from one rank arrive in the order it sent them: this is its next batch.
      const std::size_t share = process_share(n, static_cast<int>(source), ranks);
      const std::size_t first = batches_in[source] * batch;
      const std::size_t count = static_cast<std::size_t>(bytes) / sizeof(T);
      if (!(batches_in[source] < batches_due[source] && count == std::min(batch, share - first) &&
            static_cast<std::size_t>(bytes) == count * sizeof(T)))
        throw std::runtime_error("distributed_stream: rank " + std::to_string(source) + " sent " +
                                 std::to_string(bytes) + " bytes, not its batch " + std::to_string(batches_in[source]) +
                                 " (the ranks called it with other arguments)");
      ++batches_in[source];
      for (std::size_t j = 0; j < count; ++j) {
        const std::size_t i = source + (first + j) * K;
        std::memcpy(static_cast<void*>(&results[i]), buffer.data() + j * sizeof(T), sizeof(T));
        arrived[i] = 1;
      }
      if (batches_in[source] == batches_due[source]) --pending;
      if (wait) return;
    }
  };
  std::exception_ptr own;  // rank 0's f's or the sink's: computing and emitting stop, receiving goes on
  std::size_t next = 0;    // the next index for the sink
  auto emit_ready = [&] {
    try {
      for (; !own && next < n && arrived[next]; ++next) sink(next, results[next]);
    } catch (...) {
      own = std::current_exception();
    }
  };
  for (std::size_t first = 0; first < mine && !own; first += batch) {
    std::size_t count = 0;
    try {
      count = compute_batch(first);
    } catch (...) {
      own = std::current_exception();
      break;
    }
    for (std::size_t j = 0; j < count; ++j) {
      results[(first + j) * K] = local[j];
      arrived[(first + j) * K] = 1;
    }
    receive(false);
    emit_ready();
  }
  while (pending > 0) {
    emit_ready();
    receive(true);
  }
  emit_ready();
  if (own) std::rethrow_exception(own);
  if (!failure.empty()) throw std::runtime_error(failure);
}

}  // namespace toorad
