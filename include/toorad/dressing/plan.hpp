#pragma once
/// @file
/// The planner's answer (dressing/planner.hpp): every candidate sequence with its score and every
/// distinct subtask's plan with the diagnostics of each level.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dressing/arm_feasibility.hpp"
#include "toorad/dressing/held_reach.hpp"
#include "toorad/dressing/robot_goal.hpp"
#include "toorad/dressing/robot_search.hpp"
#include "toorad/dressing/subtask_evaluation.hpp"
#include "toorad/robot/robot_chain.hpp"

namespace toorad {

/// The plan of one subtask.
struct SubtaskPlan {
  Subtask subtask;
  std::optional<Vec<double, 3>> stretch_anchor;  ///< the other armhole's top, if that arm is (partly) dressed
  bool complete = false;                         ///< feasible and every refined goal reached
  std::string reason;                            ///< why not, when not complete
  // Grid and seeds.
  std::int64_t grid_points = 0;
  int grid_feasible = 0;
  std::array<std::int64_t, kArmCheckCount> grid_rejected{};
  std::vector<ArmAngles<double>> seeds;
  // Mid level: the best evaluation (8-goal objective) — after the refinement, the one refined.
  SubtaskEvaluation<double> best;
  /// The evaluations that passed the person's checks that the refinement tries in order: the best
  /// PlannerOptions::refinement_candidates distinct ones, then more of the best that lie
  /// PlannerOptions::refinement_spacing apart (detail::refinement_ranking).
  std::vector<SubtaskEvaluation<double>> ranked;
  int refined_rank = 0;  ///< the refined evaluation's index in `ranked` (0: the mid level's best)
  std::int64_t arm_evaluations = 0;
  std::int64_t robot_evaluations = 0;
  // Refinement (20 goals) at best.a.
  RobotSearchResult<double> refined;
  double objective = -std::numeric_limits<double>::infinity();  ///< F with the refined R_r
  std::vector<Iso3<double>> tool_goals;                         ///< the refined goals of the sleeve's tool frame, in W
  std::vector<RobotGoal<double>> gripper_goals;  ///< …of the robot's tool link (the PR2's r_gripper_tool_frame), in W
  /// The arm's joints [rad] at each reached goal (the PR2's 7 right-arm joints; a ChainRobot's
  /// arm joints, after its lift).
  std::vector<ChainConfig<double>> joint_path;
  std::vector<double> path_values;    ///< JLWKI at each reached goal
  std::optional<PlannedReach> reach;  ///< a held sleeve's (subtask.assistance HoldOut) reach, once planned
  double seconds_grid = 0, seconds_optimize = 0, seconds_refine = 0;
};

/// One candidate sequence and its score.
struct SequencePlan {
  std::vector<Subtask> subtasks;
  std::vector<int> plans;  ///< index into Plan::subtasks, per subtask (up to one that could not be planned)
  bool feasible = false;
  double score = -std::numeric_limits<double>::infinity();  ///< −ψ·N + mean F
  std::string reason;
};

/// The planner's answer.
struct Plan {
  std::string budget;
  std::uint64_t seed = 0;
  std::vector<SubtaskPlan> subtasks;    ///< every distinct subtask planned
  std::vector<SequencePlan> sequences;  ///< every candidate, in the problem's order
  int best = -1;                        ///< the chosen sequence (−1: none feasible)
  double seconds = 0;
  bool feasible() const noexcept { return best >= 0; }
};

}  // namespace toorad
