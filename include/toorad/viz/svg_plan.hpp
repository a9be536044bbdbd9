#pragma once
/// @file
/// The instructional pictures of a plan (front, side and top views): the person holding the planned
/// arm pose in the wheelchair, the PR2 at its planned base pose and spine height with its arm at
/// the first and the last goal, and the gripper's path with a dot at every goal.

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/human_model.hpp"
#include "toorad/body/wheelchair.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/dressing/planner.hpp"
#include "toorad/robot/pr2_model.hpp"
#include "toorad/viz/svg.hpp"
#include "toorad/viz/svg_person.hpp"
#include "toorad/viz/svg_robot.hpp"

namespace toorad {

namespace detail {
inline std::string plan_caption(const SubtaskPlan& s) {
  constexpr double kDeg = 180 / kPi;
  char line[320];
  std::snprintf(line, sizeof line,
                "%s: hold the arm at abduction %.0f°, rotation %.0f°, flexion %.0f°, elbow %.0f° — PR2 base at "
                "(%.2f m, %.2f m) facing %.0f°, spine %.3f m; reaches %zu of %zu goals, R_manip %.3f",
                to_string(s.subtask).c_str(), s.best.a[0] * kDeg, s.best.a[1] * kDeg, s.best.a[2] * kDeg,
                s.best.a[3] * kDeg, s.refined.config[0], s.refined.config[1], s.refined.config[2] * kDeg,
                s.refined.config[3], s.joint_path.size(), s.gripper_goals.size(), s.refined.score.manipulability);
  return line;
}

/// The PR2 at the first and last goal of the path (the first faint) and the gripper path.
inline void add_subtask_robot(SvgScene& scene, const Pr2Model<double>& pr2, const SubtaskPlan& s) {
  if (!s.joint_path.empty()) {
    add_pr2(scene, pr2, s.refined.config, s.joint_path.front(), SvgStyle{"#dfe6f5", "#7f8fb8", 0.8, 0.35});
    add_pr2(scene, pr2, s.refined.config, s.joint_path.back());
  }
  std::vector<Vec<double, 3>> path;
  for (const Iso3<double>& X : s.tool_goals) path.push_back(X.translation());
  if (!path.empty()) scene.add_polyline(path, "path_" + to_string(s.subtask), "gripper path");
}
}  // namespace detail

/// The picture of one planned subtask: its arm in the planned pose, the other arm at rest.
/// @throws InvalidArgument for a non-finite plan.
inline SvgScene subtask_plan_scene(const HumanModel<double>& human, const std::optional<Wheelchair<double>>& chair,
                                   const Pr2Model<double>& pr2, const SubtaskPlan& s) {
  SvgScene scene("toorad plan — " + to_string(s.subtask));
  const ArmAngles<double> rest = ArmAngles<double>();
  const bool left = s.subtask.side == Side::Left;
  add_person(scene, human, left ? s.best.a : rest, left ? rest : s.best.a);
  if (chair) add_wheelchair(scene, *chair);
  detail::add_subtask_robot(scene, pr2, s);
  scene.add_note(detail::plan_caption(s));
  return scene;
}

/// The overview of a plan's chosen sequence: each dressed arm in its first subtask's pose, the PR2
/// at every subtask's base pose, every gripper path, a caption line per subtask.
/// @throws InvalidArgument if the plan has no feasible sequence.
inline SvgScene plan_scene(const HumanModel<double>& human, const std::optional<Wheelchair<double>>& chair,
                           const Pr2Model<double>& pr2, const Plan& plan) {
  TOORAD_CHECK(plan.feasible(), "plan_scene: the plan has no feasible sequence");
  const SequencePlan& seq = plan.sequences[static_cast<std::size_t>(plan.best)];
  std::string title = "toorad plan —";
  for (const Subtask& t : seq.subtasks) title += " " + to_string(t);
  SvgScene scene(title);
  std::optional<ArmAngles<double>> a[2];
  for (int index : seq.plans) {
    const SubtaskPlan& s = plan.subtasks[static_cast<std::size_t>(index)];
    auto& slot = a[s.subtask.side == Side::Left ? 0 : 1];
    if (!slot) slot = s.best.a;
  }
  add_person(scene, human, a[0].value_or(ArmAngles<double>()), a[1].value_or(ArmAngles<double>()));
  if (chair) add_wheelchair(scene, *chair);
  for (int index : seq.plans) {
    const SubtaskPlan& s = plan.subtasks[static_cast<std::size_t>(index)];
    detail::add_subtask_robot(scene, pr2, s);
    scene.add_note(detail::plan_caption(s));
  }
  return scene;
}

}  // namespace toorad
