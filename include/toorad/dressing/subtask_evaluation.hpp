#pragma once
/// @file
/// One evaluation of TOORAD's objective for a subtask at an arm configuration, and the objective's
/// weights (the objective itself: objective.hpp).

#include <limits>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/core/parallel.hpp"
#include "toorad/dressing/arm_feasibility.hpp"
#include "toorad/dressing/robot_search.hpp"

namespace toorad {

/// The objective's weights on the person's costs and the robot's score (defaults: the paper's).
template <class Scalar>
struct ObjectiveWeights {
  Scalar zeta = Scalar(0.5);  ///< on C_t, the shoulder torque
  Scalar eta = Scalar(5);     ///< on C_s, the stretch excess [1/m]
  Scalar gamma = Scalar(1);   ///< on R_r
};

/// One evaluation of the objective, with everything that decided it.
template <class Scalar>
struct SubtaskEvaluation {
  ArmAngles<Scalar> a = ArmAngles<Scalar>();
  ArmFeasibility<Scalar> human;     ///< the person's checks and costs (C_t, C_s)
  RobotSearchResult<Scalar> robot;  ///< the robot search (only when the person's checks passed)
  bool robot_searched = false;
  /// F (−∞ when the person's checks failed).
  Scalar objective = -std::numeric_limits<Scalar>::infinity();
  Scalar cost = std::numeric_limits<Scalar>::infinity();  ///< J, what the mid level minimizes
  /// The person can hold a and the robot reaches every goal.
  bool complete() const noexcept { return human.feasible && robot_searched && robot.score.complete; }
};

/// A SubtaskEvaluation is its bytes (numbers, enums, fixed-size Eigen vectors): the arm level
/// shares evaluations between the processes of a ProcessGroup. Keep every member of it and of its
/// members a fixed-size value.
template <class Scalar>
struct is_bytewise_copyable<SubtaskEvaluation<Scalar>> : std::true_type {};

}  // namespace toorad
