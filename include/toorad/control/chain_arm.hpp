#pragma once
/// @file
/// A robot of a robot file as a RobotArm (robot/chain_robot.hpp): its lift (if any) and its arm of 6
/// or 7 joints, forward kinematics of the chain and the generic IK (robot/chain_ik.hpp).

#include <limits>
#include <memory>
#include <string>

#include "toorad/control/robot_arm.hpp"
#include "toorad/core/check.hpp"
#include "toorad/dressing/trajectory_policy.hpp"
#include "toorad/geometry/axis_frame.hpp"
#include "toorad/robot/chain_ik.hpp"
#include "toorad/robot/chain_robot.hpp"
#include "toorad/robot/robot_chain.hpp"

namespace toorad {

/// A ChainRobot (see the file comment). The chain must be the lift (if the robot has one) and the
/// arm: the 8 joints without a lift are (0, the chain's joints), a 6-joint arm's then 0. The
/// executor's IK and the mock keep
/// within the robot's hard limits (its URDF's <limit>): the plan kept within the robot file's
/// limits (soft ones where the file asks for them, as the PR2's safety controllers), and the servo
/// corrects around the plan inside the margin between the two, as the built-in PR2's executor does
/// within its hard limits.
class ChainArm final : public RobotArm {
 public:
  /// `free_step`: a 7-joint arm's free-joint sweep step of ik_all [rad].
  /// @throws InvalidArgument naming the robot unless nothing but a lift comes before its arm, or
  ///         from ChainIk for the step.
  explicit ChainArm(const ChainRobot& robot, double free_step = 0.1)
      : chain_(robot.chain()),
        mount_(robot.mount()),
        ik_(robot.chain(), robot.chain().limits(JointLimitSet::Hard), with_step(robot.ik(), free_step)),
        data_(ik_),
        offset_(robot.lift_joint() >= 0 ? 0 : 1) {
    const std::string what = "ChainArm of robot '" + robot.chain().name() + "'";
    TOORAD_CHECK(robot.first_arm_joint() == 1 - offset_, what, ": its ", robot.arm_joints(), "-joint arm comes after ",
                 robot.first_arm_joint(), " held joints; the executor drives a lift (or none) and the arm");
    name_ = robot.chain().name();
    has_lift_ = offset_ == 0;
    arm_size_ = robot.arm_joints();
    for (int i = 0; i < chain_.size(); ++i) {
      const std::size_t k = static_cast<std::size_t>(i + offset_);
      const RobotJointDescription<double>& d = chain_.description(i);
      joint_names_[k] = d.name;
      continuous_[k] = d.continuous;
      lower_[i + offset_] = hard_lower_[i + offset_] = ik_.limits().lower[i];
      upper_[i + offset_] = hard_upper_[i + offset_] = ik_.limits().upper[i];
      velocity_limit_[i + offset_] = d.max_velocity > 0 ? d.max_velocity : std::numeric_limits<double>::infinity();
    }
    free_joint_ = ik_.free_joint() >= 0 ? ik_.free_joint() + offset_ : -1;
    X_GT_right_ = robot.X_GT_right();
    R_GC_ = rotation_z_to(Vec<double, 3>(X_GT_right_.linear().col(2)));
  }

  std::unique_ptr<RobotArm> clone() const override { return std::make_unique<ChainArm>(*this); }
  Iso3<double> X_GT(Side side) const noexcept override { return tool_link_in_tool(side, X_GT_right_).inverse(); }
  Iso3<double> base_pose(const RobotBasePose<double>& c) const noexcept override { return mount_.base_pose(c); }
  Iso3<double> tool_pose(const Joints& q) const noexcept override { return tip_pose(chain_, chain_config(q)); }
  void ik_at(const Iso3<double>& X_BG, const Joints& q, double free_value, ArmSolutions& out) noexcept override {
    out.clear();
    solve_chain_ik_at(ik_, data_, X_BG, chain_config(q), free_value);
    copy_solutions(out);
  }
  void ik_all(const Iso3<double>& X_BG, const Joints& q, ArmSolutions& out) noexcept override {
    out.clear();
    solve_chain_ik(ik_, data_, X_BG, chain_config(q), ArmSolutions::kCapacity);
    copy_solutions(out);
  }

 private:
  static ChainIkOptions with_step(const ChainIk& ik, double free_step) {
    ChainIkOptions o = ik.options();
    o.held_joints = ik.held_joints();
    o.free_step_rad = free_step;
    return o;
  }
  /// The chain's joints of the 8 (the lift's entry dropped when the robot has none).
  ChainConfig<double> chain_config(const Joints& q) const noexcept {
    return ChainConfig<double>(q.segment(offset_, chain_.size()));
  }
  void copy_solutions(ArmSolutions& out) const noexcept {
    const int held = 1 - offset_;  // the lift's place in the chain (0 or 1 entries)
    for (int k = 0; k < data_.count && out.count < ArmSolutions::kCapacity; ++k) {
      Vec<double, 7>& q = out.q[static_cast<std::size_t>(out.count++)];
      q.setZero();
      q.head(arm_size_) = data_[k].segment(held, arm_size_);
    }
  }

  RobotChain<double> chain_;
  RobotMounting mount_;
  ChainIk ik_;
  ChainIkData data_;
  int offset_;
};

}  // namespace toorad
