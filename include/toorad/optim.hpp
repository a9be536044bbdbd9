#pragma once
/// @file
/// Module umbrella: optimizers (CMA-ES) and K-means clustering.

#include "toorad/optim/cmaes.hpp"
#include "toorad/optim/cmaes_parameters.hpp"
#include "toorad/optim/kmeans.hpp"
