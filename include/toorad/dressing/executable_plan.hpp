#pragma once
/// @file
/// What executing a plan needs of it: the planner's answer is a Plan of SubtaskPlans
/// (dressing/planner.hpp) with every diagnostic; this is the part the executor uses, as
/// io/plan_json.hpp reads it back from plan.json.

#include <cstdint>
#include <string>
#include <vector>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/core/types.hpp"
#include "toorad/robot/robot_base_pose.hpp"

namespace toorad {

/// One subtask of a plan as the executor sees it.
struct ExecutableSubtask {
  Subtask subtask;
  ArmAngles<double> a = ArmAngles<double>();              ///< how the person holds the arm [rad]
  RobotBasePose<double> robot = RobotBasePose<double>();  ///< base (x, y, θ) in W and spine height
  std::vector<Iso3<double>> gripper_W;                    ///< r_gripper_tool_frame goals in W
  std::vector<Vec<double, 7>> joint_path;                 ///< right-arm joints per goal [rad]
  double r_reach = 0, r_manip = 0, objective = 0;
};

/// A plan as the executor sees it: its identity (profile, profile hash, budget, seed) and the
/// chosen sequence's subtasks in order.
struct ExecutablePlan {
  std::string profile, profile_hash, budget;
  std::uint64_t seed = 0;
  bool feasible = false;
  std::vector<Subtask> sequence;
  std::vector<ExecutableSubtask> subtasks;
};

}  // namespace toorad
