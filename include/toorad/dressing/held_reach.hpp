#pragma once
/// @file
/// Where the robot holds the sleeve out and how the person reaches into it (the model and its
/// reasons: dressing/held_sleeve.hpp): the held pose by the elbow and the reach whose fist starts
/// just short of the held opening.

#include <algorithm>
#include <cmath>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/arm_reach.hpp"
#include "toorad/body/human_model.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dressing/trajectory_policy.hpp"

namespace toorad {

/// How the person reaches into a held sleeve.
template <class Scalar>
struct HoldOutOptions {
  Scalar lead = Scalar(0.02);  ///< the fist's tip starts this far short of the opening's plane [m]
  /// Where the sleeve is held along the forearm from the elbow [m] (positive: towards the hand),
  /// the tool the trajectory policy's height above the forearm.
  Scalar held_offset = Scalar(0.03);
  Scalar mean_speed = Scalar(0.15);  ///< of the fist along its line [m/s] (the peak is 1.875 × this)
  int samples = 25;                  ///< poses checked along the reach, both ends included
};

/// @throws InvalidArgument naming the field unless lead ≥ 0, |held_offset| ≤ 0.5 m,
///         0 < mean_speed ≤ 2 m/s (all finite) and 2 ≤ samples ≤ 1000.
template <class Scalar>
void validate_hold_out_options(const HoldOutOptions<Scalar>& o) {
  TOORAD_CHECK(std::isfinite(o.lead) && o.lead >= 0, "HoldOutOptions.lead = ", o.lead, ": must be finite and >= 0");
  TOORAD_CHECK(std::isfinite(o.held_offset) && std::abs(o.held_offset) <= Scalar(0.5),
               "HoldOutOptions.held_offset = ", o.held_offset, ": must be finite and within 0.5 m of the elbow");
  TOORAD_CHECK(std::isfinite(o.mean_speed) && o.mean_speed > 0 && o.mean_speed <= 2,
               "HoldOutOptions.mean_speed = ", o.mean_speed, ": must be in (0, 2] m/s");
  TOORAD_CHECK(o.samples >= 2 && o.samples <= 1000, "HoldOutOptions.samples = ", o.samples, ": must be in [2, 1000]");
}

/// Where the robot holds the sleeve for an arm posed at `target`: the end of the forearm
/// subtask's path (see the file comment). Tool frame T as in trajectory_policy.hpp.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Iso3<Scalar> held_sleeve_pose(const ArmPose<Scalar>& target, const TrajectoryPolicy<Scalar>& policy,
                              const HoldOutOptions<Scalar>& options = {}) noexcept {
  TrajectoryPolicy<Scalar> held = policy;
  held.forearm_end_offset = options.held_offset;
  return subtask_path(target, SubtaskKind::Forearm, held).waypoints[1];
}

namespace detail {
/// held_sleeve_reach without its checks (valid inputs).
template <class Scalar>
ArmReach<Scalar> held_sleeve_reach(const HumanModel<Scalar>& human, Side side, const ArmAngles<Scalar>& target,
                                   const Iso3<Scalar>& X_WT, const HoldOutOptions<Scalar>& options) noexcept {
  ArmPose<Scalar> pose;
  arm_forward_kinematics(human, pose, side, target, ArmPoseContent::Collision);
  const Scalar fist_radius = human.arm(side).fist_radius_m;
  const Scalar plane = (X_WT.translation() - pose.fist).dot(pose.forearm_direction);  // < 0: behind the fist
  const Scalar travel = std::max(Scalar(0), fist_radius + options.lead - plane);
  return arm_reach(human, side, target, travel, std::max(travel, Scalar(1e-3)) / options.mean_speed);
}
}  // namespace detail

/// The person's reach into the sleeve held at X_WT by the arm of `side`, ending in `target`: the
/// fist's tip starts options.lead short of the opening's plane (through X_WT's origin, normal to
/// its x) and the fist moves at options.mean_speed on average.
/// @throws InvalidArgument from validate_hold_out_options, or if X_WT or target is not finite.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
ArmReach<Scalar> held_sleeve_reach(const HumanModel<Scalar>& human, Side side, const ArmAngles<Scalar>& target,
                                   const Iso3<Scalar>& X_WT, const HoldOutOptions<Scalar>& options = {}) {
  validate_hold_out_options(options);
  TOORAD_CHECK(X_WT.matrix().allFinite(), "held_sleeve_reach: the held pose is not finite");
  TOORAD_CHECK(target.allFinite(), "held_sleeve_reach: target (", target[0], ", ", target[1], ", ", target[2], ", ",
               target[3], "): must be finite");
  return detail::held_sleeve_reach(human, side, target, X_WT, options);
}

/// The person's reach into a held sleeve (dressing/held_sleeve.hpp), as planned.
struct PlannedReach {
  ArmAngles<double> start = ArmAngles<double>();  ///< the arm where the reach starts [rad]
  double travel_m = 0;                            ///< the fist's straight travel
  double duration_s = 0;
  double effort = 0;  ///< the time-mean torque cost along it (the objective's C_t)
};

}  // namespace toorad
