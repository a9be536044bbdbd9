#pragma once
/// @file
/// Module umbrella: segment and tapered-capsule geometry.

#include "toorad/geometry/capsule.hpp"
#include "toorad/geometry/segment_distance.hpp"
