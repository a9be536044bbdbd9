#pragma once
// Helpers shared by the body tests.

#include <cmath>

#include <toorad/body/arm_kinematics.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>

namespace toorad::test {

inline double deg(double d) { return d * toorad::kPi / 180.0; }

/// The pose of one arm of `model` (the 50th-percentile default if omitted).
inline ArmPose<double> pose_of(Side side, const ArmAngles<double>& a,
                               const HumanModel<double>& model = HumanModel<double>{}) {
  ArmPose<double> pose;
  arm_forward_kinematics(model, pose, side, a);
  return pose;
}

/// The left arm straight out in front of the shoulder, horizontal (elevation 90°, the rest 0).
inline const ArmAngles<double> kArmForward(0, 0, deg(90), 0);

/// A configuration drawn uniformly from slightly more than the default range-of-motion box.
inline ArmAngles<double> random_arm_config(Rng& rng) {
  return ArmAngles<double>{rng.uniform(-0.1, 1.75), rng.uniform(-0.2, 1.75), rng.uniform(-0.2, 1.75),
                           rng.uniform(0, 2.36)};
}

}  // namespace toorad::test
