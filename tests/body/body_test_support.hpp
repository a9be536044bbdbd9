#pragma once
// Helpers shared by the body tests.

#include <cmath>

#include <toorad/body/arm_kinematics.hpp>

namespace toorad::test {

inline double deg(double d) { return d * M_PI / 180.0; }

/// The pose of one arm of `model` (the 50th-percentile default if omitted).
inline ArmPose<double> pose_of(Side side, const ArmConfig<double>& a,
                               const HumanModel<double>& model = HumanModel<double>{}) {
  ArmPose<double> pose;
  arm_forward_kinematics(model, side, a, pose);
  return pose;
}

}  // namespace toorad::test
