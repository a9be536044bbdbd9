#pragma once
/// @file
/// TOORAD's objective for one subtask at one arm configuration a (docs/dressing.md):
///   F = −ζ·C_t − η·C_s + γ·R_r,   R_r = α·R_reach + β·R_manip (the robot search's best),
/// with ζ = 0.5, η = 5, γ = 1 (α = 10, β = 1 in RobotSearchOptions). The mid level minimizes the
/// cost J, which is −F for a configuration the person can hold and the robot reaches, and a graded
/// penalty otherwise (never a random one):
///  - a person's check fails (arm_feasibility.hpp): J = 20 + level + v/(1 + v), v the check's
///    violation, level 6 for the range of motion down to 1 for the sleeve map (a configuration that
///    passes more checks is closer to feasible) — J ∈ [21, 27);
///  - the robot reaches no goal: J = 10 + ζ·C_t + η·C_s + p, p ∈ [1, 4] the robot search's graded
///    penalty — J ∈ [11, 15);
///  - otherwise J = −F ∈ [−(α + β)γ, ζ + 0.2η].

#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

#include <fcl/narrowphase/collision_object.h>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/core/check.hpp"
#include "toorad/dressing/arm_feasibility.hpp"
#include "toorad/dressing/chain_robot_search.hpp"
#include "toorad/dressing/dressing_scene.hpp"
#include "toorad/dressing/robot_search.hpp"
#include "toorad/dressing/subtask_evaluation.hpp"
#include "toorad/dressing/trajectory_policy.hpp"
#include "toorad/geometry/fcl_shapes.hpp"
#include "toorad/robot/chain_robot.hpp"
#include "toorad/robot/pr2_model.hpp"

namespace toorad {

/// The penalty of a failed person's check (see the file comment).
template <class Scalar>
Scalar human_check_penalty(ArmCheck failed, Scalar violation) noexcept {
  const int level = static_cast<int>(ArmCheck::SleeveMap) + 1 - static_cast<int>(failed);  // ROM 6 … map 1
  const Scalar v = std::max(Scalar(0), violation);
  return Scalar(20 + level) + v / (1 + v);
}

/// A thread's buffers for evaluating the objective: its own copy of the scene (the dressed arm is
/// posed into it), a robot-search workspace and the goal buffers. Allocated once. The robot is
/// the built-in PR2 (its closed-form IK and primitives) or any ChainRobot (generic IK, FCL
/// geometry: the scene's obstacles mirrored as FCL objects that follow the posed arm; double only).
template <class Scalar>
class SubtaskEvaluator {
 public:
  /// @throws InvalidArgument for invalid options or sampling.
  SubtaskEvaluator(const Pr2Model<Scalar>& robot, const DressingScene<Scalar>& scene,
                   const RobotSearchOptions<Scalar>& search, const GoalSampling& sampling,
                   const ObjectiveWeights<Scalar>& weights = ObjectiveWeights<Scalar>{})
      : robot_(&robot),
        scene_(scene),
        search_(std::in_place, robot, search, max_goals(sampling)),
        sampling_(sampling),
        weights_(weights) {
    reserve_goals();
  }
  /// For any robot: the goals are those of `robot`'s tool link (its grasp), the low level
  /// chain_robot_search.
  /// @throws InvalidArgument for invalid options or sampling.
  SubtaskEvaluator(const ChainRobot& robot, const DressingScene<Scalar>& scene,
                   const RobotSearchOptions<Scalar>& search, const GoalSampling& sampling,
                   const ObjectiveWeights<Scalar>& weights = ObjectiveWeights<Scalar>{})
      : chain_(&robot),
        scene_(scene),
        chain_search_(std::in_place, robot, search, max_goals(sampling)),
        fcl_obstacles_(fcl_objects(scene.obstacles())),
        sampling_(sampling),
        weights_(weights) {
    static_assert(std::is_same_v<Scalar, double>, "a ChainRobot's score is in double");
    reserve_goals();
  }

  /// The largest goal count of any subtask under `sampling` (the whole arm's).
  static int max_goals(const GoalSampling& s) noexcept { return 1 + 2 * s.per_limb_segment + s.per_shoulder_segment; }

  /// Evaluates subtask `kind` of `side` at configuration a against `ctx` and `checks` (valid; ctx's
  /// human the scene's; checks.policy also places the gripper on the tool); the arm of `side` is
  /// posed into this evaluator's scene.
  /// Allocation: none once the robot-search workspace has seen the scene. Complexity: the person's
  /// checks, then (if they pass) one robot search.
  SubtaskEvaluation<Scalar> evaluate(const ArmFeasibilityContext<Scalar>& ctx, Side side, SubtaskKind kind,
                                     const ArmAngles<Scalar>& a, const ArmFeasibilityOptions<Scalar>& checks) {
    SubtaskEvaluation<Scalar> out;
    out.a = a;
    ArmPose<Scalar> pose;
    SubtaskPath<Scalar> path;
    out.human = check_arm_configuration(ctx, side, kind, a, checks, &pose, &path);
    if (!out.human.feasible) {
      out.cost = human_check_penalty(out.human.failed, out.human.violation);
      return out;
    }
    scene_.pose_arm(pose);
    sample_goals(path, sampling_, tool_goals_);
    if constexpr (std::is_same_v<Scalar, double>) {
      if (chain_) {
        tool_link_goals(path, sampling_, tool_goals_, tool_link_in_tool(side, chain_->X_GT_right()), robot_goals_);
        update_fcl_objects(scene_.obstacles(), fcl_obstacles_);
        out.robot = chain_robot_search(*chain_, robot_goals_, chain_environment(), *chain_search_);
      }
    }
    if (!chain_) {
      gripper_goals(path, sampling_, tool_goals_, robot_goals_, checks.policy);
      out.robot = robot_search(*robot_, robot_goals_, scene_.environment(), *search_);
    }
    out.robot_searched = true;
    const Scalar person = weights_.zeta * out.human.torque_cost + weights_.eta * out.human.stretch_excess;
    out.objective = -person + weights_.gamma * out.robot.value;
    out.cost = out.robot.score.depth > 0 ? -out.objective : 10 + person + out.robot.penalty;
    return out;
  }

  /// The tool and gripper goals of the last evaluation that reached the robot search.
  const std::vector<Iso3<Scalar>>& tool_goals() const noexcept { return tool_goals_; }
  const std::vector<RobotGoal<Scalar>>& robot_goals() const noexcept { return robot_goals_; }
  DressingScene<Scalar>& scene() noexcept { return scene_; }
  /// The PR2's robot-search workspace (built-in robot only).
  RobotSearchWorkspace<Scalar>& search() noexcept { return *search_; }
  /// The generic robot-search workspace (ChainRobot only).
  ChainRobotSearchWorkspace& chain_search() noexcept { return *chain_search_; }
  /// The generic score's view of the scene as last posed (ChainRobot only).
  ChainRobotEnvironment chain_environment() const noexcept {
    return ChainRobotEnvironment{&fcl_obstacles_,
                                 scene_.gown_obstacles().size() > 0 ? &scene_.gown_obstacles() : nullptr};
  }

 private:
  void reserve_goals() {
    validate_goal_sampling(sampling_);
    tool_goals_.reserve(static_cast<std::size_t>(max_goals(sampling_)));
    robot_goals_.reserve(static_cast<std::size_t>(max_goals(sampling_)));
  }

  const Pr2Model<Scalar>* robot_ = nullptr;
  const ChainRobot* chain_ = nullptr;
  DressingScene<Scalar> scene_;
  std::optional<RobotSearchWorkspace<Scalar>> search_;
  std::optional<ChainRobotSearchWorkspace> chain_search_;
  std::vector<fcl::CollisionObjectd> fcl_obstacles_;
  GoalSampling sampling_;
  ObjectiveWeights<Scalar> weights_;
  std::vector<Iso3<Scalar>> tool_goals_;
  std::vector<RobotGoal<Scalar>> robot_goals_;
};

}  // namespace toorad
