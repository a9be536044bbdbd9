#pragma once
/// @file
/// Module umbrella: the dressing method (so far: the robot score for one robot configuration).

#include "toorad/dressing/robot_reach_score.hpp"
