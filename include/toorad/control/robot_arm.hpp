#pragma once
/// @file
/// The robot as the executor and the mock drive it: a lift and an arm of 6 or 7 joints in the 8
/// joints of the hardware interface's State (the lift first: the PR2's torso; held at 0 by a robot
/// without one; a 6-joint arm leaves the last slot unused, held at 0 likewise), forward kinematics
/// of the tool link G in the base frame B, and inverse kinematics of a tool-link pose with the lift
/// held — at one value of a 7-joint arm's redundant joint (the free joint: the PR2's upper-arm roll)
/// or over that joint's sweep. Implementations: Pr2Arm (the built-in PR2, its closed-form IK) and
/// ChainArm (any robot of a robot file).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "toorad/body/subtask.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/robot/pr2_ik.hpp"
#include "toorad/robot/robot_base_pose.hpp"

namespace toorad {

/// Arm solutions (the 7 arm joints each) of RobotArm's IK, fixed capacity (the PR2 IK's set).
using ArmSolutions = Pr2IkSolutions<double>;

/// A lift and an arm of 6 or 7 joints (see the file comment). Each executor and mock holds its own copy
/// (clone()): the IK may keep a workspace, so one copy serves one thread.
class RobotArm {
 public:
  static constexpr int kJoints = 8;  ///< the lift and the 7 arm slots
  using Joints = Vec<double, kJoints>;

  virtual ~RobotArm() = default;
  /// A copy with its own workspace. Allocation: the copy.
  virtual std::unique_ptr<RobotArm> clone() const = 0;

  /// The robot's name ("pr2", a robot file's name).
  const std::string& name() const noexcept { return name_; }
  /// Joint i's name (0: the lift, "" when the robot has none; "" in a 6-joint arm's unused slot 7).
  const std::string& joint_name(int i) const noexcept { return joint_names_[static_cast<std::size_t>(i)]; }
  /// The arm's joint count: 6 or 7 (slots 1 … arm_size() of the 8).
  int arm_size() const noexcept { return arm_size_; }
  /// The arm joints' names, in order: what a plan's `robot.joints` lists. Allocation: the vector.
  std::vector<std::string> arm_joint_names() const {
    return {joint_names_.begin() + 1, joint_names_.begin() + 1 + arm_size_};
  }
  bool has_lift() const noexcept { return has_lift_; }
  /// The limits the executor's IK keeps within [rad or m] (Pr2Arm: its model's limit set; ChainArm:
  /// the robot's hard limits; the lift of a robot without one and a 6-joint arm's unused slot:
  /// [0, 0]; a continuous joint: ±∞).
  const Joints& lower() const noexcept { return lower_; }
  const Joints& upper() const noexcept { return upper_; }
  /// The limits the mock's joints stop at: the robot's hard limits.
  const Joints& hard_lower() const noexcept { return hard_lower_; }
  const Joints& hard_upper() const noexcept { return hard_upper_; }
  /// Joint speed limits [m/s, rad/s] (+∞ where the robot file gives none).
  const Joints& velocity_limit() const noexcept { return velocity_limit_; }
  const std::array<bool, kJoints>& continuous() const noexcept { return continuous_; }
  /// The free joint, as an index into the 8 (the PR2's upper-arm roll: 3); −1 for a 6-joint arm.
  int free_joint() const noexcept { return free_joint_; }
  /// TOORAD's sleeve tool frame T in G for the person's right arm: the grasp. Its origin is where
  /// the gown is held and the capacitive electrode sits; its z is the axis the tool approaches the
  /// arm along (the arm lies along −z).
  const Iso3<double>& X_GT_right() const noexcept { return X_GT_right_; }
  /// The rotation of the frame the executor servos in, in G: G itself turned so that its z is
  /// T's z (the PR2's gripper frame already is: the identity).
  const Mat<double, 3, 3>& R_GC() const noexcept { return R_GC_; }

  /// T in G for the person's `side` arm (the left arm's grasp turned half a turn about T's z).
  virtual Iso3<double> X_GT(Side side) const noexcept = 0;
  /// G's pose in W with the base at the robot level's configuration c = (x, y, θ, lift).
  virtual Iso3<double> base_pose(const RobotBasePose<double>& c) const noexcept = 0;
  /// The 8 joints of a plan's robot configuration c and the arm's joints (arm_size() of them, as a
  /// plan lists them): the lift c[3] (0 without one), the arm, 0 in a 6-joint arm's unused slot.
  /// @throws InvalidArgument naming the robot unless `arm` has arm_size() entries.
  Joints full_config(const RobotBasePose<double>& c, const Eigen::Ref<const VecX<double>>& arm) const {
    TOORAD_CHECK(arm.size() == arm_size_, "robot '", name_, "': an arm configuration of ", arm.size(),
                 " joints; the arm has ", arm_size_);
    Joints q = Joints::Zero();
    q[0] = has_lift_ ? c[3] : 0.0;
    q.segment(1, arm_size_) = arm;
    return q;
  }
  /// X_BG at q. Allocation: none. Complexity: O(joints).
  virtual Iso3<double> tool_pose(const Joints& q) const noexcept = 0;
  /// Arm solutions for X_BG with the lift at q[0] and the free joint at `free_value` (within
  /// [lower, upper] of the free joint; else none; unused by a 6-joint arm), written to `out`
  /// (cleared first; a 6-joint arm's solutions hold 0 in the seventh entry). Pr2Arm: every
  /// closed-form solution (≤ 8); ChainArm: the one Newton steps reach from q's arm joints.
  /// Allocation: none.
  virtual void ik_at(const Iso3<double>& X_BG, const Joints& q, double free_value, ArmSolutions& out) noexcept = 0;
  /// Every arm solution for X_BG with the lift at q[0] over the free joint's sweep (the step set
  /// at construction; a 6-joint arm: every solution), written to `out` (cleared first; at most
  /// its capacity).
  /// Allocation: none.
  virtual void ik_all(const Iso3<double>& X_BG, const Joints& q, ArmSolutions& out) noexcept = 0;

 protected:
  RobotArm() = default;
  RobotArm(const RobotArm&) = default;
  RobotArm& operator=(const RobotArm&) = default;

  std::string name_;
  std::array<std::string, kJoints> joint_names_;
  bool has_lift_ = false;
  Joints lower_ = Joints::Zero(), upper_ = Joints::Zero(), hard_lower_ = Joints::Zero(), hard_upper_ = Joints::Zero();
  Joints velocity_limit_ = Joints::Zero();
  std::array<bool, kJoints> continuous_{};
  int arm_size_ = 7;
  int free_joint_ = 3;
  Iso3<double> X_GT_right_ = Iso3<double>::Identity();
  Mat<double, 3, 3> R_GC_ = Mat<double, 3, 3>::Identity();
};

}  // namespace toorad
