#pragma once
/// @file
/// Module umbrella: optimizers (CMA-ES and its ask/tell driver) and K-means clustering.

#include "toorad/optim/cmaes.hpp"
#include "toorad/optim/cmaes_parameters.hpp"
#include "toorad/optim/kmeans.hpp"
#include "toorad/optim/run_cmaes.hpp"
