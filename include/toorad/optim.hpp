#pragma once
/// @file
/// Module umbrella: optimizers (CMA-ES).

#include "toorad/optim/cmaes.hpp"
#include "toorad/optim/cmaes_parameters.hpp"
