#pragma once
/// @file
/// Module umbrella: file formats (profiles, feasibility datasets, plans) and SVG pictures (person,
/// wheelchair, robot, sleeve-outcome maps, plans).

#include "toorad/io/execution_json.hpp"
#include "toorad/io/feasibility_dataset.hpp"
#include "toorad/io/json_reader.hpp"
#include "toorad/io/plan_json.hpp"
#include "toorad/io/planner_problem.hpp"
#include "toorad/io/profile_json.hpp"
#include "toorad/io/svg.hpp"
#include "toorad/io/svg_execution.hpp"
#include "toorad/io/svg_person.hpp"
#include "toorad/io/svg_plan.hpp"
#include "toorad/io/svg_robot.hpp"
#include "toorad/io/svg_sleeve_map.hpp"
