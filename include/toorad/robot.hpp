#pragma once
/// @file
/// Module umbrella: serial chains (fixed and run-time size, generic IK) and the PR2 (model, tool pose,
/// Jacobian, closed-form IK, placement).

#include "toorad/robot/chain_ik.hpp"
#include "toorad/robot/chain_robot.hpp"
#include "toorad/robot/pr2_collision.hpp"
#include "toorad/robot/pr2_ik.hpp"
#include "toorad/robot/pr2_model.hpp"
#include "toorad/robot/robot_base_pose.hpp"
#include "toorad/robot/robot_chain.hpp"
#include "toorad/robot/robot_collision.hpp"
#include "toorad/robot/serial_chain.hpp"
