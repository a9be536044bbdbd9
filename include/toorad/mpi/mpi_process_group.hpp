#pragma once
/// @file
/// The ranks of an MPI session as a ProcessGroup (core/parallel.hpp): parallel_map over them, and
/// the planner's arm level (plan_dressing's `group`) split across an MPI job.

#include <cstddef>
#include <cstring>
#include <vector>

#include "toorad/core/check.hpp"
#include "toorad/core/parallel.hpp"
#include "toorad/mpi/mpi_session.hpp"

namespace toorad {

/// MPI_COMM_WORLD's ranks as a ProcessGroup. share() gathers every rank's items on every rank
/// (MPI_Allgatherv of the items each owns, packed, then put back at their indices); any() is
/// MpiSession::any. The session must outlive the group.
class MpiProcessGroup final : public ProcessGroup {
 public:
  explicit MpiProcessGroup(const MpiSession& mpi) : mpi_(&mpi) {}

  int rank() const noexcept override { return mpi_->rank(); }
  int size() const noexcept override { return mpi_->size(); }
  bool any(bool failed) const override { return mpi_->any(failed); }

  /// Communication: this rank sends process_share(n, rank, K) · bytes and receives n · bytes.
  /// Allocation: two buffers of its items and of all n (n · bytes each).
  /// @throws InvalidArgument if n · bytes exceeds MpiSession::kMaxBytes; std::runtime_error if
  ///         MPI_Allgatherv fails.
  void share(void* items, std::size_t n, std::size_t bytes) const override {
    TOORAD_CHECK(bytes > 0 && n <= static_cast<std::size_t>(MpiSession::kMaxBytes) / bytes,
                 "MpiProcessGroup::share: ", n, " items of ", bytes, " bytes exceed one message's ",
                 MpiSession::kMaxBytes, " bytes");
    const int ranks = size(), me = rank();
    const auto K = static_cast<std::size_t>(ranks);
    auto* data = static_cast<unsigned char*>(items);
    const std::size_t mine = process_share(n, me, ranks);
    std::vector<unsigned char> packed(mine * bytes), all(n * bytes);
    for (std::size_t j = 0; j < mine; ++j)
      std::memcpy(packed.data() + j * bytes, data + (static_cast<std::size_t>(me) + j * K) * bytes, bytes);
    std::vector<int> counts(K), offsets(K);
    int offset = 0;
    for (int r = 0; r < ranks; ++r) {
      counts[static_cast<std::size_t>(r)] = static_cast<int>(process_share(n, r, ranks) * bytes);
      offsets[static_cast<std::size_t>(r)] = offset;
      offset += counts[static_cast<std::size_t>(r)];
    }
    check_mpi(MPI_Allgatherv(packed.data(), static_cast<int>(mine * bytes), MPI_BYTE, all.data(), counts.data(),
                             offsets.data(), MPI_BYTE, mpi_->comm()),
              "MPI_Allgatherv");
    for (int r = 0; r < ranks; ++r) {
      const unsigned char* from = all.data() + offsets[static_cast<std::size_t>(r)];
      for (std::size_t j = 0, m = process_share(n, r, ranks); j < m; ++j)
        std::memcpy(data + (static_cast<std::size_t>(r) + j * K) * bytes, from + j * bytes, bytes);
    }
  }

 private:
  const MpiSession* mpi_;
};

}  // namespace toorad
