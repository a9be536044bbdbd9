#pragma once
/// @file
/// A robot for TOORAD's robot level, whatever its arm: its chain with a limit set, the IK, the
/// collision geometry, how it holds the sleeve, how it stands and which joint (if any) is its lift.
/// The PR2's built-in model (pr2_model.hpp) is the special case with a closed-form IK.

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/robot/chain_ik.hpp"
#include "toorad/robot/robot_base_pose.hpp"
#include "toorad/robot/robot_chain.hpp"
#include "toorad/robot/robot_collision.hpp"

namespace toorad {

/// How a robot stands: `Mobile` (the planner chooses the base's x, y and heading for each subtask,
/// and the lift's height if the robot has one), `Stand` (x, y and heading chosen by the planner at
/// a fixed height; no lift), `Fixed` (one pose in W, e.g. on the wheelchair: only the arm moves).
enum class RobotMount { Mobile, Stand, Fixed };

/// "mobile" / "stand" / "fixed".
constexpr const char* to_string(RobotMount m) noexcept {
  return m == RobotMount::Mobile ? "mobile" : m == RobotMount::Stand ? "stand" : "fixed";
}

/// Where a robot's base link is: a mount type with its height or pose.
struct RobotMounting {
  RobotMount type = RobotMount::Mobile;
  double height_m = 0;                           ///< mobile and stand: the base link above the floor [m]
  Iso3<double> X_WB = Iso3<double>::Identity();  ///< fixed: the base link's pose in W

  /// The base link's pose in W for the robot level's configuration c = (x, y, θ, lift):
  /// [Rz(θ) | (x, y, height_m)] for a mobile robot or a stand, X_WB for a fixed one.
  /// Allocation: none. Complexity: O(1).
  Iso3<double> base_pose(const RobotBasePose<double>& c) const noexcept {
    if (type == RobotMount::Fixed) return X_WB;
    Iso3<double> X = base_footprint_pose(c);
    X.translation().z() = height_m;
    return X;
  }
};

/// Model of a generic robot, validated at construction.
class ChainRobot {
 public:
  /// `X_GT_right`: TOORAD's tool frame T in the tool link's frame G for the person's right arm.
  /// `lift_joint`: −1, or 0 for a prismatic first joint that the planner sets (held by the IK; a
  /// mobile robot's only).
  /// @throws InvalidArgument from ChainIk, or naming the lift joint, a non-rigid grasp, a height
  ///         that is not finite or a fixed pose that is not rigid.
  ChainRobot(const RobotChain<double>& chain, const ChainLimits<double>& limits, RobotCollisionModel collision,
             const Iso3<double>& X_GT_right, int lift_joint, const RobotMounting& mount = {},
             const ChainIkOptions& ik_options = {})
      : ik_(chain, limits, with_held(ik_options, lift_joint)),
        collision_(std::move(collision)),
        X_GT_right_(X_GT_right),
        lift_joint_(lift_joint),
        mount_(mount) {
    const std::string what = "ChainRobot of robot '" + chain.name() + "'";
    TOORAD_CHECK(lift_joint == -1 || (lift_joint == 0 && chain.joint(0).type == JointType::Prismatic), what,
                 ": lift_joint = ", lift_joint, ": must be -1 or 0 (a prismatic first joint)");
    TOORAD_CHECK(lift_joint == -1 || mount.type == RobotMount::Mobile, what, ": a ", to_string(mount.type),
                 " robot has no lift joint");
    TOORAD_CHECK(std::isfinite(mount.height_m), what, ": mount height ", mount.height_m, ": must be finite");
    detail::check_rigid_transform(X_GT_right, what + ": grasp X_GT_right");
    detail::check_rigid_transform(mount.X_WB, what + ": mount X_WB");
    // A bound on the tool's distance from the first arm joint's origin: the arm's rotations keep
    // every origin-to-origin offset's length (+∞ with a prismatic arm joint).
    reach_ = chain.tip().translation().norm();
    for (int i = first_arm_joint(); i < chain.size(); ++i) {
      if (chain.joint(i).type == JointType::Prismatic) reach_ = std::numeric_limits<double>::infinity();
      if (i > first_arm_joint()) reach_ += chain.joint(i).origin.translation().norm();
    }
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
  /// Joints of the arm (after the lift): 6 or 7.
  int arm_joints() const noexcept { return chain().size() - first_arm_joint(); }
  const RobotMounting& mount() const noexcept { return mount_; }
  /// How many coordinates of (x, y, θ, lift) the robot level searches: 4 for a mobile robot with a
  /// lift, 3 for one without or a stand, 0 for a fixed robot.
  int search_dimension() const noexcept { return mount_.type == RobotMount::Fixed ? 0 : lift_joint_ >= 0 ? 4 : 3; }
  /// A bound [m] on the tool origin's distance from the first arm joint's origin, for any arm
  /// configuration (the sum of the arm's origin offsets and the tip's).
  double arm_reach() const noexcept { return reach_; }
  /// The configuration the robot level starts each goal's IK from and poses the base at: the
  /// limits' middle, with the lift (if any) at `lift` [m]. Allocation: none. Complexity: O(n).
  ChainConfig<double> reference_config(double lift) const noexcept {
    ChainConfig<double> q = limits().middle();
    if (lift_joint_ >= 0) q[lift_joint_] = lift;
    return q;
  }
  /// The first arm joint's origin in the base link's frame, with the joints before it (the lift,
  /// the IK's held joints) at their values in q. Allocation: none. Complexity: O(held joints).
  Vec<double, 3> arm_origin_B(const ChainConfig<double>& q) const noexcept {
    const RobotChain<double>& c = chain();
    Iso3<double> X_BL = Iso3<double>::Identity();
    for (int i = 0; i < first_arm_joint(); ++i) {
      const ChainJoint<double>& j = c.joint(i);
      X_BL = X_BL * j.origin;
      if (j.type == JointType::Prismatic) X_BL.translate(q[i] * j.axis.normalized());
      else X_BL.rotate(Eigen::AngleAxisd(q[i], j.axis.normalized()));
    }
    return X_BL * c.joint(first_arm_joint()).origin.translation();
  }

 private:
  /// The IK holds the lift unless the options say otherwise (without a lift, ChainIk's default:
  /// all but the last 7 joints).
  static ChainIkOptions with_held(ChainIkOptions o, int lift_joint) {
    if (o.held_joints < 0 && lift_joint >= 0) o.held_joints = 1;
    return o;
  }

  ChainIk ik_;
  RobotCollisionModel collision_;
  Iso3<double> X_GT_right_;
  int lift_joint_;
  RobotMounting mount_;
  double reach_ = 0;
};

}  // namespace toorad
