#pragma once
// Shared helpers of the dressing tests.
#include <vector>

#include <toorad/core/types.hpp>
#include <toorad/dressing/robot_goal.hpp>
#include <toorad/robot/pr2_ik.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/robot_base_pose.hpp>

namespace toorad::test {

/// `count` goals of the PR2's gripper by forward kinematics of a smooth arm motion from base
/// configuration c: a configuration that reaches all of them exists (c itself).
inline std::vector<RobotGoal<double>> smooth_pr2_goals(const Pr2Model<double>& model, const RobotBasePose<double>& c,
                                                       int count) {
  Vec<double, 7> q;
  q << -0.6, 0.3, -1.2, -1.1, 0.4, -0.9, 0.2;
  std::vector<RobotGoal<double>> goals;
  for (int g = 0; g < count; ++g) {
    Vec<double, 7> qg = q;
    qg[0] += 0.05 * g;
    qg[3] += 0.03 * g;
    RobotGoal<double> goal;
    goal.X_WG = base_footprint_pose(c) * pr2_tool_pose(model, pr2_full_config(c[3], qg));
    goals.push_back(goal);
  }
  return goals;
}

}  // namespace toorad::test
