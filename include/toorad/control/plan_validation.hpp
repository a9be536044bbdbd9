#pragma once
/// @file
/// Whether a plan read back from a file still means what the planner meant, checked before the
/// robot moves: a plan is text that anyone can edit, and the executor's runtime stops (force,
/// capacitive distance) are the last line of defence, not the first.
///
/// validate_executable_plan() checks, for the profile and the robot the plan is executed for:
///  - the plan is that robot's (its name and arm joints);
///  - the sequence dresses each arm the plan was to dress exactly once (subtask_sequence_error; the
///    plan's `dress`, arms of the profile's, or the profile's without the record);
///  - each subtask's arm angles lie within that arm's range of motion (check_range_of_motion,
///    every predicate of the profile);
///  - the lift (the PR2's spine) and every joint of every joint vector lie within the robot's hard
///    limits (RobotArm::hard_lower, hard_upper; the continuous joints excepted);
///  - forward kinematics of each joint vector from the recorded base pose reaches the recorded
///    tool-link goal (within a tolerance);
///  - each goal's sleeve-tool position lies on the trajectory policy's path for the subtask's arm,
///    part and arm angles, through the robot's grasp (the first and the last goal at the path's
///    ends): a goal list that
///    belongs to the other arm, another arm pose or another base does not pass.

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/human_model.hpp"
#include "toorad/body/profile.hpp"
#include "toorad/body/range_of_motion.hpp"
#include "toorad/control/robot_arm.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/dressing/executable_plan.hpp"
#include "toorad/dressing/held_reach.hpp"
#include "toorad/dressing/trajectory_policy.hpp"
#include "toorad/geometry/segment_distance.hpp"
#include "toorad/robot/robot_base_pose.hpp"

namespace toorad {

/// Tolerances of validate_executable_plan. A plan written by toorad_plan meets them by orders of
/// magnitude (its numbers carry 17 significant digits; forward kinematics of its IK solutions
/// matches the goals to ~1e-12 m); a hand edit of a millimetre or of a tenth of a degree does not.
struct PlanCheckOptions {
  double position_tolerance_m = 1e-4;    ///< FK vs goal, and goal vs the policy's path
  double rotation_tolerance_rad = 1e-3;  ///< FK vs goal (angle of the relative rotation)
  TrajectoryPolicy<double> policy;       ///< the policy the plan was made with (the planner's default)
  HoldOutOptions<double> hold_out;       ///< the held sleeve's, likewise (its pose and the person's reach)
};

/// @throws InvalidArgument naming the field for a non-finite or negative tolerance, or an invalid
///         policy.
inline void validate_plan_check_options(const PlanCheckOptions& o) {
  TOORAD_CHECK(std::isfinite(o.position_tolerance_m) && o.position_tolerance_m > 0,
               "PlanCheckOptions.position_tolerance_m = ", o.position_tolerance_m, ": must be finite and > 0");
  TOORAD_CHECK(std::isfinite(o.rotation_tolerance_rad) && o.rotation_tolerance_rad > 0,
               "PlanCheckOptions.rotation_tolerance_rad = ", o.rotation_tolerance_rad, ": must be finite and > 0");
  validate_trajectory_policy(o.policy);
  validate_hold_out_options(o.hold_out);
}

namespace detail {
[[noreturn]] inline void plan_fail(const std::string& document, const std::string& path, const std::string& what) {
  throw InvalidArgument(document + ": " + path + ": " + what);
}
inline std::string plan_number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}
}  // namespace detail

/// Checks that `plan` means, for `profile` and `robot`, what a plan of toorad_plan means (see the
/// file comment), before any of it is executed. `document` names the plan in messages (its path).
/// @throws InvalidArgument "<document>: <JSON path of the field>: <what is wrong>", for the first
///         problem found in file order; or for invalid `options` or profile measurements.
/// Allocation: O(goals). Complexity: O(subtasks · goals).
inline void validate_executable_plan(const ExecutablePlan& plan, const Profile& profile, const RobotArm& robot,
                                     const std::string& document = "plan", const PlanCheckOptions& options = {}) {
  using detail::plan_fail;
  using detail::plan_number;
  constexpr double kDegPerRad = 180 / kPi;
  validate_plan_check_options(options);
  if (!plan.feasible) plan_fail(document, "feasible", "is false: the plan holds nothing to execute");
  if (plan.robot.name != robot.name())
    plan_fail(document, "robot.name",
              "is '" + plan.robot.name + "': a plan for another robot than '" + robot.name() + "'");
  if (plan.robot.joints != robot.arm_joint_names())
    plan_fail(document, "robot.joints", "are not the arm joints of '" + robot.name() + "', in its order");
  for (std::size_t k = 0; k < plan.dress.size(); ++k)
    if (std::find(profile.dress.begin(), profile.dress.end(), plan.dress[k]) == profile.dress.end())
      plan_fail(document, "dress[" + std::to_string(k) + "]",
                std::string("is the ") + to_string(plan.dress[k]) + " arm, which profile '" + profile.name +
                    "' leaves to the person");
  const std::string order = subtask_sequence_error(plan.sequence, plan.dress.empty() ? profile.dress : plan.dress);
  if (!order.empty()) plan_fail(document, "sequence", order + " (profile '" + profile.name + "')");
  TOORAD_CHECK(plan.subtasks.size() == plan.sequence.size(), document, ": subtasks: ", plan.subtasks.size(),
               " entries for a sequence of ", plan.sequence.size());
  const HumanModel<double> human(profile.body);
  const RobotArm::Joints& lower = robot.hard_lower();
  const RobotArm::Joints& upper = robot.hard_upper();
  for (std::size_t i = 0; i < plan.subtasks.size(); ++i) {
    const ExecutableSubtask& s = plan.subtasks[i];
    const std::string at = "subtasks[" + std::to_string(i) + "]";
    if (s.subtask != plan.sequence[i])
      plan_fail(
          document, at + ".name",
          "is " + to_string(s.subtask) + " but sequence[" + std::to_string(i) + "] is " + to_string(plan.sequence[i]));
    // The person: arm angles within the range of motion.
    ArmPose<double> pose;
    arm_forward_kinematics(human, pose, s.subtask.side, s.a);
    const RomCheck<double> rom = check_range_of_motion(profile.rom(s.subtask.side), s.a, pose);
    if (!rom.feasible)
      plan_fail(document, at + ".arm_angles_rad",
                "(" + plan_number(s.a[0] * kDegPerRad) + ", " + plan_number(s.a[1] * kDegPerRad) + ", " +
                    plan_number(s.a[2] * kDegPerRad) + ", " + plan_number(s.a[3] * kDegPerRad) +
                    ") deg is outside the " + to_string(s.subtask.side) + " arm's range of motion (" +
                    to_string(rom.first_violated) + ", by " + plan_number(rom.violation * kDegPerRad) + " deg)");
    // The robot: the lift and the joints within the hard limits.
    if (robot.has_lift() && !(s.robot.spine() >= lower[0] && s.robot.spine() <= upper[0]))
      plan_fail(document, at + ".robot.spine_m",
                plan_number(s.robot.spine()) + " is outside " + robot.joint_name(0) + "'s range [" +
                    plan_number(lower[0]) + ", " + plan_number(upper[0]) + "] m");
    if (s.joint_path.size() != s.gripper_W.size())
      plan_fail(
          document, at + ".joint_path",
          std::to_string(s.joint_path.size()) + " joint vectors for " + std::to_string(s.gripper_W.size()) + " goals");
    for (std::size_t k = 0; k < s.joint_path.size(); ++k) {
      if (s.joint_path[k].size() != robot.arm_size())
        plan_fail(
            document, at + ".joint_path[" + std::to_string(k) + "]",
            "has " + std::to_string(s.joint_path[k].size()) + " joints, the arm " + std::to_string(robot.arm_size()));
      const RobotArm::Joints q = robot.full_config(s.robot, s.joint_path[k]);
      for (int j = 1; j <= robot.arm_size(); ++j) {
        if (robot.continuous()[static_cast<std::size_t>(j)] && std::isfinite(q[j])) continue;
        if (!(q[j] >= lower[j] && q[j] <= upper[j]))
          plan_fail(document, at + ".joint_path[" + std::to_string(k) + "][" + std::to_string(j - 1) + "]",
                    plan_number(q[j]) + " is outside " + robot.joint_name(j) + "'s limits [" + plan_number(lower[j]) +
                        ", " + plan_number(upper[j]) + "]");
      }
    }
    // The joints reach the recorded goals from the recorded base.
    const Iso3<double> X_WB = robot.base_pose(s.robot);
    for (std::size_t k = 0; k < s.joint_path.size(); ++k) {
      const Iso3<double> X_WG = X_WB * robot.tool_pose(robot.full_config(s.robot, s.joint_path[k]));
      const Iso3<double>& goal = s.gripper_W[k];
      const double dp = (X_WG.translation() - goal.translation()).norm();
      const double dr = Eigen::AngleAxisd(X_WG.linear().transpose() * goal.linear()).angle();
      if (!(dp <= options.position_tolerance_m && dr <= options.rotation_tolerance_rad))
        plan_fail(document, at + ".joint_path[" + std::to_string(k) + "]",
                  "from the plan's base pose its tool link is " + plan_number(dp * 1000) + " mm and " +
                      plan_number(dr * kDegPerRad) + " deg from goals[" + std::to_string(k) +
                      "].gripper_W: the joints, the base pose and the goal do not agree");
    }
    // The goals are this arm's path: the sleeve tool on the policy's waypoints, end to end (a
    // held sleeve: its held pose alone, and the person's reach into it as recorded).
    SubtaskPath<double> path = subtask_path(pose, s.subtask.kind, options.policy);
    if (s.subtask.assistance == Assistance::HoldOut) {
      path.waypoints[0] = held_sleeve_pose(pose, options.policy, options.hold_out);
      path.count = 1;
      if (s.gripper_W.size() != 1)
        plan_fail(document, at + ".goals",
                  "a held sleeve has one goal, the plan " + std::to_string(s.gripper_W.size()));
      if (!s.reach) plan_fail(document, at + ".reach", "missing: a held sleeve's subtask records the person's reach");
      const ArmReach<double> reach = held_sleeve_reach(human, s.subtask.side, s.a, path.waypoints[0], options.hold_out);
      if (!(std::abs(reach.travel - s.reach->travel_m) <= options.position_tolerance_m))
        plan_fail(document, at + ".reach.travel_m",
                  "is " + plan_number(s.reach->travel_m) + " m; the reach into the held pose travels " +
                      plan_number(reach.travel) + " m");
    }
    const Iso3<double> X_GT = robot.X_GT(s.subtask.side);
    for (std::size_t k = 0; k < s.gripper_W.size(); ++k) {
      const Vec<double, 3> p = (s.gripper_W[k] * X_GT).translation();
      double off = std::numeric_limits<double>::infinity();
      if (k == 0 || k + 1 == s.gripper_W.size()) {
        const auto& end = path.waypoints[k == 0 ? 0 : static_cast<std::size_t>(path.count - 1)];
        off = (p - end.translation()).norm();
      } else {
        for (int w = 0; w + 1 < path.count; ++w) {
          const Vec<double, 3> a = path.waypoints[static_cast<std::size_t>(w)].translation();
          const Vec<double, 3> b = path.waypoints[static_cast<std::size_t>(w) + 1].translation();
          off = std::min(off, (a + closest_segment_parameter(p, a, b) * (b - a) - p).norm());
        }
      }
      if (!(off <= options.position_tolerance_m))
        plan_fail(document, at + ".goals[" + std::to_string(k) + "].gripper_W",
                  "the sleeve is " + plan_number(off * 1000) + " mm off the " + to_string(s.subtask) +
                      " path of the arm at the plan's arm angles");
    }
  }
}

}  // namespace toorad
