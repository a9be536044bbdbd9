#pragma once
/// @file
/// Module umbrella: file formats (profiles) and SVG pictures (person, wheelchair, robot).

#include "toorad/io/profile_json.hpp"
#include "toorad/io/svg.hpp"
#include "toorad/io/svg_person.hpp"
#include "toorad/io/svg_robot.hpp"
