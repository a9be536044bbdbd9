#pragma once
/// @file
/// What executing a plan needs of it: the planner's answer is a Plan of SubtaskPlans
/// (dressing/planner.hpp) with every diagnostic; this is the part the executor uses, as
/// io/plan_json.hpp reads it back from plan.json.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dressing/held_reach.hpp"
#include "toorad/robot/chain_robot.hpp"
#include "toorad/robot/pr2_model.hpp"
#include "toorad/robot/robot_base_pose.hpp"
#include "toorad/robot/robot_chain.hpp"

namespace toorad {

/// The robot a plan was made for: the built-in PR2 (file_hash empty) or a robot file's.
struct PlanRobot {
  std::string name = "pr2";
  std::string file_hash;  ///< the robot file's hash (urdf/robot_file.hpp); empty for the built-in PR2
  RobotMounting mount;    ///< how it stands (the PR2: mobile, base_footprint on the floor)
  std::vector<std::string> joints = builtin_pr2_joints();  ///< the joint path's joints, in order

  bool builtin_pr2() const noexcept { return file_hash.empty(); }
  /// The built-in PR2's right-arm joints, in Pr2Model's order (after the torso).
  static std::vector<std::string> builtin_pr2_joints() {
    const Pr2Model<double> pr2;
    std::vector<std::string> names;
    for (int j = 1; j < Pr2Model<double>::kJoints; ++j) names.emplace_back(pr2.chain().joint(j).name);
    return names;
  }
};

/// The garment a plan was made for: the built-in hospital gown (file_hash empty) or a garment
/// file's (io/garment_json.hpp).
struct PlanGarment {
  std::string name = "hospital-gown";
  std::string file_hash;  ///< the garment file's hash; empty for the built-in gown

  bool builtin_gown() const noexcept { return file_hash.empty(); }
};

/// One subtask of a plan as the executor sees it.
struct ExecutableSubtask {
  Subtask subtask;
  ArmAngles<double> a = ArmAngles<double>();              ///< how the person holds the arm [rad]
  RobotBasePose<double> robot = RobotBasePose<double>();  ///< base (x, y, θ) in W and spine (lift) height
  std::vector<Iso3<double>> gripper_W;                    ///< tool-link goals in W (the PR2's r_gripper_tool_frame)
  std::vector<ChainConfig<double>> joint_path;            ///< arm joints per goal [rad] (PlanRobot::joints)
  double r_reach = 0, r_manip = 0, objective = 0;
  std::optional<PlannedReach> reach;  ///< a held sleeve's: the person's reach into it
};

/// A plan as the executor sees it: its identity (profile, profile hash, budget, seed, robot) and
/// the chosen sequence's subtasks in order.
struct ExecutablePlan {
  std::string profile, profile_hash, budget;
  std::uint64_t seed = 0;
  PlanRobot robot;
  PlanGarment garment;
  /// The arms the robot was to dress (toorad_plan --dress); empty: the profile's (a plan without
  /// the record).
  std::vector<Side> dress;
  bool feasible = false;
  std::vector<Subtask> sequence;
  std::vector<ExecutableSubtask> subtasks;
};

}  // namespace toorad
