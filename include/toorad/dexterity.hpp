#pragma once
/// @file
/// Module umbrella: dexterity measures (kinematic isotropy, JLWKI).

#include "toorad/dexterity/isotropy.hpp"
