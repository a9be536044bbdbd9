#pragma once
// Shared by the mpi tests: one MPI session for the test process, made on first use (MPI_Init with
// no arguments). Each case runs alone under ctest (one rank) and all together under
// `mpirun -np 3 test_mpi` (every rank runs every case; the collectives meet).

#include <toorad/mpi/mpi_session.hpp>

namespace toorad::test {

inline const MpiSession& mpi_session() {
  static const MpiSession session(nullptr, nullptr);
  return session;
}

}  // namespace toorad::test
