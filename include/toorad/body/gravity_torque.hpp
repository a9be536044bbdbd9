#pragma once
/// @file
/// TOORAD's shoulder-torque comfort cost C_t.

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/human_model.hpp"

namespace toorad {

/// Gravity torque about the shoulder joint of a posed arm [N·m, in W]: masses 2.5 / 1.45 / 0.53 kg
/// at the upper-arm midpoint, the forearm midpoint and the fist centre, g = 9.8 m/s² along −z.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Vec<Scalar, 3> shoulder_gravity_torque(const ArmPose<Scalar>& pose) noexcept {
  using Model = HumanModel<Scalar>;
  const Vec<Scalar, 3> gravity(0, 0, -Model::kGravity);
  const Vec<Scalar, 3> r_upper = (pose.elbow - pose.shoulder) / 2;
  const Vec<Scalar, 3> r_forearm = (pose.elbow + pose.wrist) / 2 - pose.shoulder;
  const Vec<Scalar, 3> r_fist = pose.fist - pose.shoulder;
  return (Model::kUpperArmMass * r_upper + Model::kForearmMass * r_forearm + Model::kHandMass * r_fist).cross(gravity);
}

/// C_t = |τ| / |τ of the same arm held straight and horizontal| ∈ [0, 1]: 1 for the straight
/// horizontal arm, 0 for the arm hanging. (The authors' normalizer mixed a configuration-dependent
/// hand distance with the upper-arm length and could exceed 1; this one cannot, since every
/// lever arm is at most its straight-arm value.)
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Scalar torque_cost(const HumanModel<Scalar>& model, const ArmPose<Scalar>& pose) noexcept {
  return shoulder_gravity_torque(pose).norm() / model.straight_arm_torque(pose.side);
}

}  // namespace toorad
