#pragma once
/// @file
/// A robot for TOORAD's robot level, whatever its arm: its chain with a limit set, the IK, the
/// collision geometry, how it holds the sleeve and which joint (if any) is its lift. The PR2's
/// built-in model (pr2_model.hpp) is the special case with a closed-form IK.

#include <utility>

#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/robot/chain_ik.hpp"
#include "toorad/robot/robot_chain.hpp"
#include "toorad/robot/robot_collision.hpp"

namespace toorad {

/// Model of a generic robot, validated at construction.
class ChainRobot {
 public:
  /// `X_GT_right`: TOORAD's tool frame T in the tool link's frame G for the person's right arm.
  /// `lift_joint`: −1, or 0 for a prismatic first joint that the planner sets (held by the IK).
  /// @throws InvalidArgument from ChainIk, or naming the lift joint or a non-rigid grasp.
  ChainRobot(const RobotChain<double>& chain, const ChainLimits<double>& limits, RobotCollisionModel collision,
             const Iso3<double>& X_GT_right, int lift_joint, const ChainIkOptions& ik_options = {})
      : ik_(chain, limits, with_held(ik_options, lift_joint)),
        collision_(std::move(collision)),
        X_GT_right_(X_GT_right),
        lift_joint_(lift_joint) {
    TOORAD_CHECK(lift_joint == -1 || (lift_joint == 0 && chain.joint(0).type == JointType::Prismatic),
                 "ChainRobot of robot '", chain.name(), "': lift_joint = ", lift_joint,
                 ": must be -1 or 0 (a prismatic first joint)");
    detail::check_rigid_transform(X_GT_right, "ChainRobot of robot '" + chain.name() + "': grasp X_GT_right");
  }

  const RobotChain<double>& chain() const noexcept { return ik_.chain(); }
  const ChainLimits<double>& limits() const noexcept { return ik_.limits(); }
  const ChainIk& ik() const noexcept { return ik_; }
  const RobotCollisionModel& collision() const noexcept { return collision_; }
  const Iso3<double>& X_GT_right() const noexcept { return X_GT_right_; }
  /// The tool's approach axis in G: T's −y (the PR2 gripper's x, the axis out of the palm).
  Vec<double, 3> approach_G() const noexcept { return -X_GT_right_.linear().col(1); }
  int lift_joint() const noexcept { return lift_joint_; }
  /// The first arm joint (after the lift).
  int first_arm_joint() const noexcept { return ik_.held_joints(); }

 private:
  /// The IK holds the lift unless the options say otherwise.
  static ChainIkOptions with_held(ChainIkOptions o, int lift_joint) {
    if (o.held_joints < 0) o.held_joints = lift_joint >= 0 ? 1 : 0;
    return o;
  }

  ChainIk ik_;
  RobotCollisionModel collision_;
  Iso3<double> X_GT_right_;
  int lift_joint_;
};

}  // namespace toorad
