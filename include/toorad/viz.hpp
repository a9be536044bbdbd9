#pragma once
/// @file
/// Module umbrella: SVG pictures of the person, the wheelchair, the robot, sleeve-outcome maps,
/// plans and executions.

#include "toorad/viz/svg.hpp"
#include "toorad/viz/svg_execution.hpp"
#include "toorad/viz/svg_person.hpp"
#include "toorad/viz/svg_plan.hpp"
#include "toorad/viz/svg_robot.hpp"
#include "toorad/viz/svg_sleeve_map.hpp"
#include "toorad/viz/svg_sleeve_state.hpp"
