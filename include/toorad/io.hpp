#pragma once
/// @file
/// Module umbrella: file formats (profiles).

#include "toorad/io/profile_json.hpp"
