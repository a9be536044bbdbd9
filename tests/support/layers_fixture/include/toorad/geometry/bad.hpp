#pragma once
// A fixture for tests/support/check_layers.py: geometry may use core only.
#include "toorad/body/human_model.hpp"
#include "toorad/core/types.hpp"
#include "toorad/optim/cmaes.hpp"
