#pragma once
/// @file
/// An MPI session (Open MPI, MPICH: any MPI-3 library) for programs that spread work over the ranks
/// of MPI_COMM_WORLD: initialisation and finalisation, the rank and the rank count, and the
/// broadcasts a driver needs (a status, a message, a vector of plain values). Part of the optional
/// CMake target `toorad::mpi` (docs/cluster.md); nothing else in toorad depends on MPI.

#include <mpi.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "toorad/core/check.hpp"

namespace toorad {

/// Throws std::runtime_error naming `call` unless `code` is MPI_SUCCESS.
inline void check_mpi(int code, const char* call) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING] = {};
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw std::runtime_error(std::string(call) + " failed: " + std::string(text, static_cast<std::size_t>(length)));
}

/// MPI for the life of the object: MPI_Init_thread with MPI_THREAD_FUNNELED (the thread that made
/// the session makes every MPI call; the ranks' thread pools never call MPI), MPI_Finalize at the
/// end — unless MPI was initialised already, in which case the session neither initialises nor
/// finalises it. A program started without mpirun is one rank (MPI's singleton start).
/// One session per process; not copyable.
class MpiSession {
 public:
  /// @throws std::runtime_error if MPI cannot start or cannot give the thread level.
  MpiSession(int* argc, char*** argv) {
    int initialized = 0;
    check_mpi(MPI_Initialized(&initialized), "MPI_Initialized");
    if (!initialized) {
      int provided = MPI_THREAD_SINGLE;
      check_mpi(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
      owner_ = true;
      if (provided < MPI_THREAD_FUNNELED) {
        MPI_Finalize();
        throw std::runtime_error("MPI_Init_thread: the MPI library gives no MPI_THREAD_FUNNELED support");
      }
    }
    check_mpi(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
    check_mpi(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  ~MpiSession() {
    if (owner_) MPI_Finalize();
  }

  /// This process's rank in MPI_COMM_WORLD, in [0, size()).
  int rank() const noexcept { return rank_; }
  /// The number of ranks (1 without mpirun).
  int size() const noexcept { return size_; }
  /// Rank 0: the one that reads and writes the files.
  bool root() const noexcept { return rank_ == 0; }
  MPI_Comm comm() const noexcept { return MPI_COMM_WORLD; }

  /// Every rank leaves with rank 0's `value`. Collective.
  /// @throws std::runtime_error if the broadcast fails.
  void broadcast(int& value) const { check_mpi(MPI_Bcast(&value, 1, MPI_INT, 0, comm()), "MPI_Bcast"); }

  /// Every rank leaves with rank 0's string. Collective.
  /// @throws std::runtime_error if a broadcast fails.
  void broadcast(std::string& text) const {
    int length = static_cast<int>(text.size());
    broadcast(length);
    text.resize(static_cast<std::size_t>(length));
    if (length > 0) check_mpi(MPI_Bcast(text.data(), length, MPI_CHAR, 0, comm()), "MPI_Bcast");
  }

  /// Every rank leaves with rank 0's vector. T: trivially copyable (sent as bytes). Collective.
  /// @throws InvalidArgument if the vector holds more than INT_MAX bytes; std::runtime_error if a
  ///         broadcast fails.
  template <class T>
  void broadcast(std::vector<T>& values) const {
    static_assert(std::is_trivially_copyable_v<T>, "MpiSession::broadcast sends the values as bytes");
    TOORAD_CHECK(values.size() <= static_cast<std::size_t>(kMaxBytes) / sizeof(T),
                 "MpiSession::broadcast: ", values.size(), " values of ", sizeof(T), " bytes exceed one message's ",
                 kMaxBytes, " bytes");
    int count = static_cast<int>(values.size());
    broadcast(count);
    values.resize(static_cast<std::size_t>(count));
    if (count > 0)
      check_mpi(MPI_Bcast(values.data(), count * static_cast<int>(sizeof(T)), MPI_BYTE, 0, comm()), "MPI_Bcast");
  }

  /// Whether `failed` holds on any rank (a logical or over the ranks, the same on every rank).
  /// Collective: the ranks agree before a collective that a failed rank would not reach.
  /// @throws std::runtime_error if the reduction fails.
  bool any(bool failed) const {
    int local = failed ? 1 : 0, global = 0;
    check_mpi(MPI_Allreduce(&local, &global, 1, MPI_INT, MPI_MAX, comm()), "MPI_Allreduce");
    return global != 0;
  }

  /// The largest message [bytes] one MPI call carries here (MPI counts are int).
  static constexpr int kMaxBytes = 2147483647;

 private:
  int rank_ = 0;
  int size_ = 1;
  bool owner_ = false;
};

}  // namespace toorad
