#pragma once
/// @file
/// The built-in PR2 as a RobotArm: its torso and right arm, forward kinematics to
/// r_gripper_tool_frame and the closed-form IK (robot/pr2_ik.hpp).

#include <memory>

#include "toorad/control/robot_arm.hpp"
#include "toorad/core/check.hpp"
#include "toorad/dressing/trajectory_policy.hpp"
#include "toorad/robot/pr2_ik.hpp"
#include "toorad/robot/pr2_model.hpp"
#include "toorad/robot/robot_base_pose.hpp"

namespace toorad {

/// The PR2 (see the file comment). The executor's IK keeps within the model's limit set, the mock
/// stops the joints at the hard limits.
class Pr2Arm final : public RobotArm {
 public:
  /// `free_step`: the upper-arm roll's sweep step of ik_all [rad]; `p_GT`: the sleeve tool frame's
  /// origin in G (TrajectoryPolicy::p_GT).
  /// @throws InvalidArgument unless free_step is finite and > 0 and p_GT is finite.
  explicit Pr2Arm(const Pr2Model<double>& model = Pr2Model<double>(), double free_step = 0.1,
                  const Vec<double, 3>& p_GT = TrajectoryPolicy<double>().p_GT)
      : model_(model), free_step_(free_step) {
    check_positive("Pr2Arm", "free_step", free_step);
    TOORAD_CHECK(p_GT.allFinite(), "Pr2Arm: p_GT must be finite");
    policy_.p_GT = p_GT;
    name_ = "pr2";
    has_lift_ = true;
    for (int i = 0; i < kJoints; ++i) {
      joint_names_[static_cast<std::size_t>(i)] = model.chain().joint(i).name;
      continuous_[static_cast<std::size_t>(i)] = model.continuous()[static_cast<std::size_t>(i)];
    }
    lower_ = model.lower();
    upper_ = model.upper();
    hard_lower_ = model.lower(Pr2LimitSet::Hard);
    hard_upper_ = model.upper(Pr2LimitSet::Hard);
    velocity_limit_ = model.velocity_limit();
    free_joint_ = 3;
    X_GT_right_.linear() << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // Rz(90°), as gripper_in_tool
    X_GT_right_.translation() = p_GT;
  }

  const Pr2Model<double>& model() const noexcept { return model_; }

  std::unique_ptr<RobotArm> clone() const override { return std::make_unique<Pr2Arm>(*this); }
  Iso3<double> X_GT(Side side) const noexcept override { return gripper_in_tool(side, policy_).inverse(); }
  Iso3<double> base_pose(const RobotBasePose<double>& c) const noexcept override { return base_footprint_pose(c); }
  Iso3<double> tool_pose(const Joints& q) const noexcept override { return pr2_tool_pose(model_, q); }
  void ik_at(const Iso3<double>& X_BG, const Joints& q, double free_value, ArmSolutions& out) noexcept override {
    out.clear();
    if (free_value >= lower_[3] && free_value <= upper_[3]) pr2_arm_ik_at(model_, X_BG, q[0], free_value, out);
  }
  void ik_all(const Iso3<double>& X_BG, const Joints& q, ArmSolutions& out) noexcept override {
    out.clear();
    pr2_arm_ik(model_, X_BG, q[0], free_step_, out);
  }

 private:
  Pr2Model<double> model_;
  double free_step_;
  TrajectoryPolicy<double> policy_;
};

}  // namespace toorad
