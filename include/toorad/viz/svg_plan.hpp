#pragma once
/// @file
/// The instructional pictures of a plan (front, side and top views): the person holding the planned
/// arm pose in the wheelchair, the robot at its planned base pose and spine (lift) height with its
/// arm at the first and the last goal — the built-in PR2 as its primitives, any other robot as its
/// posed collision geometry — and the gripper's path with a dot at every goal.

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/human_model.hpp"
#include "toorad/body/wheelchair.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/dressing/plan.hpp"
#include "toorad/dressing/planner_problem.hpp"
#include "toorad/robot/chain_robot.hpp"
#include "toorad/robot/pr2_model.hpp"
#include "toorad/robot/robot_chain.hpp"
#include "toorad/robot/robot_collision.hpp"
#include "toorad/viz/svg.hpp"
#include "toorad/viz/svg_person.hpp"
#include "toorad/viz/svg_robot.hpp"

namespace toorad {

namespace detail {
/// The robot a picture draws: the built-in PR2, or `chain` when set.
struct PlanPictureRobot {
  const Pr2Model<double>* pr2 = nullptr;
  const ChainRobot* chain = nullptr;
};

inline std::string plan_caption(const SubtaskPlan& s, const PlanPictureRobot& robot) {
  constexpr double kDeg = 180 / kPi;
  char arm[160], base[160];
  std::snprintf(arm, sizeof arm, "%s: hold the arm at abduction %.0f°, rotation %.0f°, flexion %.0f°, elbow %.0f°",
                to_string(s.subtask).c_str(), s.best.a[0] * kDeg, s.best.a[1] * kDeg, s.best.a[2] * kDeg,
                s.best.a[3] * kDeg);
  const RobotBasePose<double>& c = s.refined.config;
  if (!robot.chain)
    std::snprintf(base, sizeof base, "PR2 base at (%.2f m, %.2f m) facing %.0f°, spine %.3f m", c[0], c[1], c[2] * kDeg,
                  c[3]);
  else if (robot.chain->mount().type == RobotMount::Fixed)
    std::snprintf(base, sizeof base, "%s on its fixed mount", robot.chain->chain().name().c_str());
  else if (robot.chain->lift_joint() >= 0)
    std::snprintf(base, sizeof base, "%s base at (%.2f m, %.2f m) facing %.0f°, lift %.3f m",
                  robot.chain->chain().name().c_str(), c[0], c[1], c[2] * kDeg, c[3]);
  else
    std::snprintf(base, sizeof base, "%s base at (%.2f m, %.2f m) facing %.0f°", robot.chain->chain().name().c_str(),
                  c[0], c[1], c[2] * kDeg);
  char line[400];
  std::snprintf(line, sizeof line, "%s — %s; reaches %zu of %zu goals, R_manip %.3f", arm, base, s.joint_path.size(),
                s.gripper_goals.size(), s.refined.score.manipulability);
  return line;
}

/// A ChainRobot's collision geometry with its arm at q_arm (the lift at the configuration's).
inline void add_chain_robot(SvgScene& scene, const ChainRobot& robot, const RobotBasePose<double>& c,
                            const ChainConfig<double>& q_arm, const std::string& prefix, const std::string& label,
                            const SvgStyle& style) {
  ChainConfig<double> q = robot.reference_config(robot.lift_joint() >= 0 ? c[3] : 0.0);
  q.segment(robot.first_arm_joint(), robot.arm_joints()) = q_arm;
  RobotChainData<double> frames(robot.chain());
  forward_kinematics(robot.chain(), frames, q);
  RobotCollisionData posed(robot.collision());
  pose_robot_collision(robot.collision(), posed, frames, robot.mount().base_pose(c));
  add_robot_shapes(scene, robot.collision(), posed, prefix, label, style);
}

/// The robot at the first and last goal of the path (the first faint) and the gripper path.
inline void add_subtask_robot(SvgScene& scene, const PlanPictureRobot& robot, const SubtaskPlan& s) {
  const SvgStyle faint{"#dfe6f5", "#7f8fb8", 0.8, 0.35};
  if (!s.joint_path.empty() && robot.chain) {
    const std::string prefix = "robot_" + to_string(s.subtask) + "_";
    add_chain_robot(scene, *robot.chain, s.refined.config, s.joint_path.front(), prefix + "first_", "", faint);
    add_chain_robot(scene, *robot.chain, s.refined.config, s.joint_path.back(), prefix + "last_",
                    robot.chain->chain().name(), SvgStyle{"#b9c7e8", "#2c3e73", 1.0, 0.55});
  } else if (!s.joint_path.empty()) {
    add_pr2(scene, *robot.pr2, s.refined.config, Vec<double, 7>(s.joint_path.front()), faint);
    add_pr2(scene, *robot.pr2, s.refined.config, Vec<double, 7>(s.joint_path.back()));
  }
  std::vector<Vec<double, 3>> path;
  for (const Iso3<double>& X : s.tool_goals) path.push_back(X.translation());
  if (!path.empty()) scene.add_polyline(path, "path_" + to_string(s.subtask), "gripper path");
}
}  // namespace detail

namespace detail {
/// A held sleeve's picture for the person: the arm where the reach starts (drawn light) and the
/// fist's straight path from there into the planned pose, with a caption line.
inline void add_reach(SvgScene& scene, const HumanModel<double>& human, const SubtaskPlan& s) {
  ArmPose<double> start, end;
  arm_forward_kinematics(human, start, s.subtask.side, s.reach->start, ArmPoseContent::Collision);
  arm_forward_kinematics(human, end, s.subtask.side, s.best.a, ArmPoseContent::Collision);
  const SvgStyle ghost{"#f6e3b4", "#b9770e", 1.0, 0.55};
  const std::string arm = to_string(s.subtask.side);
  scene.add_capsule(start.upper_arm, arm + "_upper_arm_start", "", ghost);
  scene.add_capsule(start.forearm, arm + "_forearm_start", "", ghost);
  scene.add_capsule(start.hand, arm + "_hand_start", "start here", ghost);
  scene.add_polyline({start.fist, end.fist}, arm + "_fist_path", "fist path", SvgStyle{"none", "#b9770e", 2.5, 1.0});
  constexpr double kDeg = 180 / kPi;
  char line[200];
  std::snprintf(line, sizeof line,
                "%s: start with the arm at (%.0f, %.0f, %.0f, %.0f) deg (light), then push the fist %.2f m along "
                "the line into the held sleeve in about %.1f s",
                to_string(s.subtask).c_str(), s.reach->start[0] * kDeg, s.reach->start[1] * kDeg,
                s.reach->start[2] * kDeg, s.reach->start[3] * kDeg, s.reach->travel_m, s.reach->duration_s);
  scene.add_note(line);
}

inline SvgScene subtask_plan_scene(const HumanModel<double>& human, const std::optional<Wheelchair<double>>& chair,
                                   const PlanPictureRobot& robot, const SubtaskPlan& s) {
  SvgScene scene("toorad plan — " + to_string(s.subtask));
  const ArmAngles<double> rest = ArmAngles<double>();
  const bool left = s.subtask.side == Side::Left;
  add_person(scene, human, left ? s.best.a : rest, left ? rest : s.best.a);
  if (chair) add_wheelchair(scene, *chair);
  if (s.reach) add_reach(scene, human, s);
  add_subtask_robot(scene, robot, s);
  scene.add_note(plan_caption(s, robot));
  return scene;
}

inline SvgScene plan_scene(const HumanModel<double>& human, const std::optional<Wheelchair<double>>& chair,
                           const PlanPictureRobot& robot, const Plan& plan) {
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
    add_subtask_robot(scene, robot, s);
    scene.add_note(plan_caption(s, robot));
  }
  return scene;
}

inline PlanPictureRobot picture_robot(const PlannerProblem& p) noexcept { return {&p.robot, p.chain_robot.get()}; }
}  // namespace detail

/// The picture of one planned subtask with the built-in PR2: its arm in the planned pose, the
/// other arm at rest.
/// @throws InvalidArgument for a non-finite plan.
inline SvgScene subtask_plan_scene(const HumanModel<double>& human, const std::optional<Wheelchair<double>>& chair,
                                   const Pr2Model<double>& pr2, const SubtaskPlan& s) {
  return detail::subtask_plan_scene(human, chair, detail::PlanPictureRobot{&pr2, nullptr}, s);
}

/// The picture of one planned subtask of problem `p` (its person, wheelchair and robot).
/// @throws InvalidArgument for a non-finite plan.
inline SvgScene subtask_plan_scene(const PlannerProblem& p, const SubtaskPlan& s) {
  return detail::subtask_plan_scene(p.human, p.wheelchair, detail::picture_robot(p), s);
}

/// The overview of a plan's chosen sequence with the built-in PR2: each dressed arm in its first
/// subtask's pose, the PR2 at every subtask's base pose, every gripper path, a caption line per
/// subtask.
/// @throws InvalidArgument if the plan has no feasible sequence.
inline SvgScene plan_scene(const HumanModel<double>& human, const std::optional<Wheelchair<double>>& chair,
                           const Pr2Model<double>& pr2, const Plan& plan) {
  return detail::plan_scene(human, chair, detail::PlanPictureRobot{&pr2, nullptr}, plan);
}

/// The overview of a plan of problem `p` (its person, wheelchair and robot).
/// @throws InvalidArgument if the plan has no feasible sequence.
inline SvgScene plan_scene(const PlannerProblem& p, const Plan& plan) {
  return detail::plan_scene(p.human, p.wheelchair, detail::picture_robot(p), plan);
}

}  // namespace toorad
