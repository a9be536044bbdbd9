#pragma once
/// @file
/// Module umbrella: fixed-radius neighbor classification over a uniform-grid index.

#include "toorad/neighbors/radius_classifier.hpp"
