#pragma once
/// @file
/// Module umbrella: work spread over the ranks of an MPI session. Needs the CMake target
/// toorad::mpi (an MPI library); not part of toorad/toorad.hpp, so that the rest of the library
/// does not depend on MPI.

#include "toorad/mpi/distributed_stream.hpp"
#include "toorad/mpi/mpi_process_group.hpp"
#include "toorad/mpi/mpi_session.hpp"
