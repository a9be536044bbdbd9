#pragma once
/// @file
/// A goal pose of the robot's gripper: what the trajectory policy produces and the robot score
/// consumes (kept apart so that the policy does not depend on IK, collision or JLWKI).

#include "toorad/core/types.hpp"

namespace toorad {

/// One goal pose of the gripper's tool frame in W.
template <class Scalar>
struct RobotGoal {
  Iso3<Scalar> X_WG = Iso3<Scalar>::Identity();
  /// Test the gown proxy box hanging from the tool against RobotEnvironment::gown_obstacles (the
  /// authors did so for the first three goals of forearm and whole-arm subtasks).
  bool check_gown_box = false;
};

}  // namespace toorad
