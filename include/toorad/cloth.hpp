#pragma once
/// @file
/// Module umbrella: XPBD cloth (model, data, step) and the sleeve trial.
#include "toorad/cloth/cloth_mesh.hpp"
#include "toorad/cloth/constraint_colouring.hpp"
#include "toorad/cloth/mesh_geodesics.hpp"
#include "toorad/cloth/mirror_pairing.hpp"
#include "toorad/cloth/sleeve.hpp"
#include "toorad/cloth/sleeve_outcome.hpp"
#include "toorad/cloth/sleeve_trial.hpp"
#include "toorad/cloth/xpbd_cloth.hpp"
