#pragma once
/// @file
/// Module umbrella: file formats (profiles) and SVG pictures.

#include "toorad/io/profile_json.hpp"
#include "toorad/io/svg.hpp"
#include "toorad/io/svg_person.hpp"
