#pragma once
/// @file
/// Hold the sleeve out (TOORAD §6.2: participants with good control of their larger arm movements
/// preferred to put the arm through a sleeve the robot holds): the robot holds the sleeve still
/// and the person reaches into it, the hand leading, to a planned arm configuration.
///
/// What is modelled, and why:
///  - It dresses the forearm. The held pose is the trajectory policy's forearm-end waypoint (the
///    tool height above the forearm) moved to HoldOutOptions::held_offset, 3 cm from the elbow
///    towards the hand — the fist can start behind it without the arm folding past its range, and
///    the outcome rule's 6 cm goal margin still counts the opening at the elbow — and the robot
///    then pulls the upper arm as TOORAD does. A held opening cannot reach the shoulder: the seated person's
///    shoulder joint does not move (trunk lean is not modelled), so the fist could only enter an
///    opening near the shoulder from a pose the arm cannot fold into.
///  - The person's motion is a reach (body/arm_reach.hpp): the fist moves on the target forearm's
///    line, minimum-jerk in time, from `lead` short of the opening's plane to its target place.
///    Range of motion, self-collision, the wheelchair and the held tool's clearance from the arm
///    are checked at `samples` poses along it, both ends included; the range of motion's
///    forearm-elevation window (a choice about the dressing pose, the authors' ±30°, not a joint
///    limit) only at the target.
///  - The person's effort is the torque cost C_t averaged over the motion's time (uniform in time,
///    trapezoidal), not only its value at the end.
///  - The cloth trial is run_held_sleeve_trial: the sleeve settles under the still tool around
///    the arm in its starting pose, then the arm moves and carries the cloth it touches; judged by
///    the pull's rule with the goal at the elbow.

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/arm_reach.hpp"
#include "toorad/body/human_model.hpp"
#include "toorad/cloth/sleeve.hpp"
#include "toorad/cloth/sleeve_trial.hpp"
#include "toorad/cloth/xpbd_cloth.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dressing/held_reach.hpp"

namespace toorad {

/// The sleeve trial of a reach (see the file comment): the whole arm as colliders, the goal at the
/// elbow, the sleeve held at X_WT while the arm follows `reach`. `reach` must have passed
/// check_held_reach (every pose along it exists).
/// @throws InvalidArgument from run_held_sleeve_trial or make_sleeve_arm.
/// Allocation: the trial's frames and arm. Complexity: one cloth trial.
template <class Scalar>
SleeveTrialResult<Scalar> run_held_reach_trial(const ClothModel<Scalar>& model, ClothData<Scalar>& data,
                                               const SleeveMesh<Scalar>& sleeve, const HumanModel<Scalar>& human,
                                               const ArmReach<Scalar>& reach, const Iso3<Scalar>& X_WT,
                                               const SleeveTrialOptions<Scalar>& options = {}) {
  ArmPose<Scalar> pose;
  ArmAngles<Scalar> a;
  TOORAD_CHECK(arm_reach_pose(human, reach, Scalar(0), pose, a),
               "run_held_reach_trial: the reach's starting pose is out of the arm's reach");
  SleeveArm<Scalar> arm = make_sleeve_arm<Scalar>({pose.upper_arm, pose.forearm, pose.hand});
  arm.goal_progress = arm.axis.arc_length(3);  // the elbow
  auto arm_at = [&](Scalar t, SleeveArm<Scalar>& moving) {
    ArmPose<Scalar> now;
    ArmAngles<Scalar> angles;
    if (!arm_reach_pose(human, reach, t, now, angles)) return;  // checked beforehand: never here
    const TaperedCapsule<Scalar> limbs[3] = {now.upper_arm, now.forearm, now.hand};
    repose_sleeve_arm(moving, limbs);
  };
  return run_held_sleeve_trial(model, data, sleeve, arm, X_WT, reach.duration, arm_at, options);
}

}  // namespace toorad
