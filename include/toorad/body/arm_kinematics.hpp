#pragma once
/// @file
/// Forward kinematics of the person's arms: the planner's 4-DoF arm configuration
/// a = (a0, a1, a2, a3) to joint positions, limb capsules and limb frames.

#include <algorithm>
#include <cmath>

#include "toorad/body/arm_angles.hpp"
#include "toorad/body/human_model.hpp"
#include "toorad/core/types.hpp"
#include "toorad/geometry/capsule.hpp"

namespace toorad {

/// A right-handed limb frame in W: origin at `origin`, x along `x_direction` (unit), y horizontal
/// = normalize(z_W × x), z = x × y. When the limb is within ~8° of vertical (|x_z| > 0.99), y is
/// instead W's +y made orthogonal to x, a fixed and continuous-in-x fallback.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Iso3<Scalar> limb_frame(const Vec<Scalar, 3>& origin, const Vec<Scalar, 3>& x_direction) noexcept {
  const Vec<Scalar, 3> x = x_direction.normalized();
  Vec<Scalar, 3> y;
  if (std::abs(x.z()) <= Scalar(0.99)) {
    y = Vec<Scalar, 3>::UnitZ().cross(x).normalized();
  } else {
    y = (Vec<Scalar, 3>::UnitY() - x.y() * x).normalized();
  }
  Iso3<Scalar> X = Iso3<Scalar>::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = y;
  X.linear().col(2) = x.cross(y);
  X.translation() = origin;
  return X;
}

/// One arm posed by forward kinematics; everything in W.
template <class Scalar>
struct ArmPose {
  Side side = Side::Left;
  Vec<Scalar, 3> shoulder = Vec<Scalar, 3>::Zero();
  Vec<Scalar, 3> elbow = Vec<Scalar, 3>::Zero();
  Vec<Scalar, 3> wrist = Vec<Scalar, 3>::Zero();
  Vec<Scalar, 3> fist = Vec<Scalar, 3>::Zero();                   ///< fist sphere centre
  Vec<Scalar, 3> upper_arm_direction = -Vec<Scalar, 3>::UnitZ();  ///< unit, shoulder → elbow
  Vec<Scalar, 3> forearm_direction = -Vec<Scalar, 3>::UnitZ();    ///< unit, elbow → wrist (= hand)
  Iso3<Scalar> X_WU = Iso3<Scalar>::Identity();                   ///< upper-arm frame, origin at the shoulder joint
  Iso3<Scalar> X_WF = Iso3<Scalar>::Identity();                   ///< forearm frame, origin at the elbow
  Iso3<Scalar> X_WH = Iso3<Scalar>::Identity();                   ///< hand frame, origin at the fist centre (x distal)
  TaperedCapsule<Scalar> upper_arm;
  TaperedCapsule<Scalar> forearm;
  TaperedCapsule<Scalar> hand;  ///< wrist → fist centre; its distal ball is the fist
};

/// Rotation of the upper arm from hanging (along −z) for configuration a on a side:
/// left R = Rx(a0)·Rz(−a1)·Ry(−a2), right R = Rx(−a0)·Rz(a1)·Ry(−a2).
template <class Scalar>
Mat<Scalar, 3, 3> upper_arm_rotation(Side side, const ArmAngles<Scalar>& a) noexcept {
  using Axis = Eigen::AngleAxis<Scalar>;
  const Scalar s = static_cast<Scalar>(side_sign(side));
  return (Axis(s * a[0], Vec<Scalar, 3>::UnitX()) * Axis(-s * a[1], Vec<Scalar, 3>::UnitZ()) *
          Axis(-a[2], Vec<Scalar, 3>::UnitY()))
      .toRotationMatrix();
}

/// Which parts of an ArmPose arm_forward_kinematics fills.
enum class ArmPoseContent {
  Full,       ///< joints, directions, capsules and limb frames
  Collision,  ///< joints, directions and capsules only (X_WU, X_WF, X_WH are left untouched)
};

/// Poses one arm of `model` at configuration a.
/// @param content ArmPoseContent::Collision skips the limb frames (what collision, range-of-motion
///        and torque checks need).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
void arm_forward_kinematics(const HumanModel<Scalar>& model, ArmPose<Scalar>& pose, Side side,
                            const ArmAngles<Scalar>& a, ArmPoseContent content = ArmPoseContent::Full) noexcept {
  const ArmMeasurements<Scalar>& m = model.arm(side);
  const Mat<Scalar, 3, 3> R = upper_arm_rotation(side, a);
  const Vec<Scalar, 3> down = -Vec<Scalar, 3>::UnitZ();
  const Vec<Scalar, 3> elbow_flexed(std::sin(a[3]), 0, -std::cos(a[3]));  // Ry(−a3)·(0, 0, −1)
  pose.side = side;
  pose.upper_arm_direction = R * down;
  pose.forearm_direction = R * elbow_flexed;
  pose.shoulder = model.shoulder(side);
  pose.elbow = pose.shoulder + m.upper_arm_length_m * pose.upper_arm_direction;
  pose.wrist = pose.elbow + m.forearm_length_m * pose.forearm_direction;
  pose.fist = pose.wrist + m.hand_length_m * pose.forearm_direction;
  if (content == ArmPoseContent::Full) {
    pose.X_WU = limb_frame(pose.shoulder, pose.upper_arm_direction);
    pose.X_WF = limb_frame(pose.elbow, pose.forearm_direction);
    pose.X_WH = limb_frame(pose.fist, pose.forearm_direction);
  }
  pose.upper_arm = {pose.shoulder, pose.elbow, m.upper_arm_proximal_radius_m, m.upper_arm_distal_radius_m};
  pose.forearm = {pose.elbow, pose.wrist, m.forearm_proximal_radius_m, m.forearm_distal_radius_m};
  pose.hand = {pose.wrist, pose.fist, m.hand_proximal_radius_m, m.fist_radius_m};
}

/// Elevation of a limb direction above the horizontal [rad], in [−π/2, π/2] (positive = up).
template <class Scalar>
Scalar elevation(const Vec<Scalar, 3>& direction) noexcept {
  return std::asin(std::clamp(direction.normalized().z(), Scalar(-1), Scalar(1)));
}

/// Horizontal heading of a limb direction [rad], measured from straight ahead (+x) toward the
/// side's outside (+y for the left arm, −y for the right), so one window serves both arms.
/// 0 for a vertical limb.
template <class Scalar>
Scalar outward_heading(Side side, const Vec<Scalar, 3>& direction) noexcept {
  const Scalar y = static_cast<Scalar>(side_sign(side)) * direction.y();
  if (direction.x() == 0 && y == 0) return 0;
  return std::atan2(y, direction.x());
}

}  // namespace toorad
