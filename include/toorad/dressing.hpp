#pragma once
/// @file
/// Module umbrella: the dressing method — the trajectory policy, the stretch constraint, the
/// person's checks and the grid search, the sleeve maps, the robot score and the planner.

#include "toorad/dressing/arm_feasibility.hpp"
#include "toorad/dressing/arm_grid.hpp"
#include "toorad/dressing/arm_seeds.hpp"
#include "toorad/dressing/boundary_labelling.hpp"
#include "toorad/dressing/chain_reach_score.hpp"
#include "toorad/dressing/chain_robot_search.hpp"
#include "toorad/dressing/dressing_scene.hpp"
#include "toorad/dressing/executable_plan.hpp"
#include "toorad/dressing/garment.hpp"
#include "toorad/dressing/held_sleeve.hpp"
#include "toorad/dressing/objective.hpp"
#include "toorad/dressing/plan.hpp"
#include "toorad/dressing/planner.hpp"
#include "toorad/dressing/planner_options.hpp"
#include "toorad/dressing/planner_problem.hpp"
#include "toorad/dressing/robot_goal.hpp"
#include "toorad/dressing/robot_reach_score.hpp"
#include "toorad/dressing/robot_search.hpp"
#include "toorad/dressing/sleeve_labeller.hpp"
#include "toorad/dressing/sleeve_maps.hpp"
#include "toorad/dressing/sleeve_sweep.hpp"
#include "toorad/dressing/stretch.hpp"
#include "toorad/dressing/subtask_evaluation.hpp"
#include "toorad/dressing/trajectory_policy.hpp"
