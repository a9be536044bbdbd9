#pragma once
/// @file
/// Module umbrella: checks, constants, field bounds, Eigen type aliases, seeded random numbers, the thread pool and
/// progress reporting, symmetric eigensolvers.

#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/coordinates.hpp"
#include "toorad/core/fast_atan2.hpp"
#include "toorad/core/field_bounds.hpp"
#include "toorad/core/jacobi_eigen.hpp"
#include "toorad/core/latin_hypercube.hpp"
#include "toorad/core/parallel.hpp"
#include "toorad/core/progress.hpp"
#include "toorad/core/random.hpp"
#include "toorad/core/sincos.hpp"
#include "toorad/core/symmetric_eigen_solver.hpp"
#include "toorad/core/types.hpp"
#include "toorad/core/version.hpp"
