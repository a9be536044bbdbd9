#pragma once
/// @file
/// Hold the sleeve out (TOORAD §6.2: participants with good control of their larger arm movements
/// preferred to put the arm through a sleeve the robot holds): the robot holds the sleeve still
/// and the person reaches into it, the hand leading, to a planned arm configuration.
///
/// What is modelled, and why:
///  - It dresses the forearm. The held pose is where a pull of the forearm subtask would end (the
///    trajectory policy's forearm-end waypoint: just past the elbow, the tool height above the
///    forearm), so the opening ends where the forearm pull leaves it, and the robot then pulls
///    the upper arm as TOORAD does. A held opening cannot reach the shoulder: the seated person's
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

#include <cmath>
#include <limits>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/arm_reach.hpp"
#include "toorad/body/gravity_torque.hpp"
#include "toorad/body/range_of_motion.hpp"
#include "toorad/body/self_collision.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/body/wheelchair.hpp"
#include "toorad/cloth/sleeve.hpp"
#include "toorad/cloth/sleeve_trial.hpp"
#include "toorad/cloth/xpbd_cloth.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dressing/arm_feasibility.hpp"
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

/// @throws InvalidArgument naming the field unless lead ≥ 0, 0 < mean_speed ≤ 2 m/s (all finite)
///         and 2 ≤ samples ≤ 1000.
template <class Scalar>
void validate_hold_out_options(const HoldOutOptions<Scalar>& o) {
  TOORAD_CHECK(std::isfinite(o.lead) && o.lead >= 0, "HoldOutOptions.lead = ", o.lead, ": must be finite and >= 0");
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

/// The person's reach into the sleeve held at X_WT by the arm of `side`, ending in `target`: the
/// fist's tip starts options.lead short of the opening's plane (through X_WT's origin, normal to
/// its x) and the fist moves at options.mean_speed on average.
/// @throws InvalidArgument from validate_hold_out_options or make_arm_reach, or if X_WT is not
///         finite.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
ArmReach<Scalar> held_sleeve_reach(const HumanModel<Scalar>& human, Side side, const ArmAngles<Scalar>& target,
                                   const Iso3<Scalar>& X_WT, const HoldOutOptions<Scalar>& options = {}) {
  validate_hold_out_options(options);
  TOORAD_CHECK(X_WT.matrix().allFinite(), "held_sleeve_reach: the held pose is not finite");
  ArmPose<Scalar> pose;
  arm_forward_kinematics(human, pose, side, target, ArmPoseContent::Collision);
  const Scalar fist_radius = human.arm(side).fist_radius_m;
  const Scalar plane = (X_WT.translation() - pose.fist).dot(pose.forearm_direction);  // < 0: behind the fist
  const Scalar travel = std::max(Scalar(0), fist_radius + options.lead - plane);
  return make_arm_reach(human, side, target, travel, std::max(travel, Scalar(1e-3)) / options.mean_speed);
}

/// The verdict on a reach: the first check that failed along it, and the person's effort.
template <class Scalar>
struct HeldReachCheck {
  bool feasible = false;
  ArmCheck failed = ArmCheck::None;  ///< RangeOfMotion also when the arm cannot reach the fist's place
  Scalar violation = 0;              ///< of the failed check (arm_feasibility.hpp's units)
  Scalar failed_at = 0;              ///< time of the failing pose [s]
  Scalar effort = 0;                 ///< the time-mean of C_t over the reach (set when feasible)
  Scalar final_torque_cost = 0;      ///< C_t in the target pose (set when feasible)
};

/// Checks `reach` into the sleeve held at X_WT (see the file comment) against the person in `ctx`
/// (human, rom, wheelchair; the map and the anchor are not used) with checks.tool_clearance, in
/// time order; the first failing pose decides.
/// Allocation: none. Complexity: options.samples × (forward kinematics + the person's checks).
template <class Scalar>
HeldReachCheck<Scalar> check_held_reach(const ArmFeasibilityContext<Scalar>& ctx, const ArmReach<Scalar>& reach,
                                        const Iso3<Scalar>& X_WT, const HoldOutOptions<Scalar>& options,
                                        const ArmFeasibilityOptions<Scalar>& checks = {}) noexcept {
  HeldReachCheck<Scalar> out;
  const Vec<Scalar, 3> p_tool = X_WT.translation();
  Scalar weighted = 0;
  for (int k = 0; k < options.samples; ++k) {
    const Scalar t = reach.duration * Scalar(k) / Scalar(options.samples - 1);
    auto fail = [&](ArmCheck check, Scalar violation) {
      out.failed = check;
      out.violation = violation;
      out.failed_at = t;
      return out;
    };
    ArmPose<Scalar> pose;
    ArmAngles<Scalar> a;
    if (!arm_reach_pose(*ctx.human, reach, t, pose, a)) return fail(ArmCheck::RangeOfMotion, Scalar(1));
    const RomCheck<Scalar> rom = check_range_of_motion(*ctx.rom, a, pose);
    // The forearm-elevation window is the dressing pose's (the pull needs a forearm near the
    // horizontal), not a limit of the joints: it holds at the target only.
    const Scalar window = rom.violations[static_cast<std::size_t>(RomConstraint::ForearmElevation)];
    const Scalar violation = k + 1 == options.samples ? rom.violation : rom.violation - window;
    if (violation > 0) return fail(ArmCheck::RangeOfMotion, violation);
    const SelfCollision<Scalar> self = check_self_collision(*ctx.human, pose);
    if (self.colliding) return fail(ArmCheck::SelfCollision, self.penetration);
    if (ctx.wheelchair) {
      const WheelchairCollision<Scalar> chair = check_wheelchair_collision(*ctx.wheelchair, pose);
      if (chair.colliding) return fail(ArmCheck::Wheelchair, chair.penetration);
    }
    Scalar clearance = std::numeric_limits<Scalar>::infinity();
    for (const TaperedCapsule<Scalar>* limb : {&pose.upper_arm, &pose.forearm, &pose.hand})
      clearance = std::min(clearance, PreparedCapsule<Scalar>(*limb).signed_distance(p_tool));
    if (clearance < checks.tool_clearance) return fail(ArmCheck::ToolPath, checks.tool_clearance - clearance);
    const Scalar cost = torque_cost(*ctx.human, pose);
    weighted += (k == 0 || k == options.samples - 1 ? Scalar(0.5) : Scalar(1)) * cost;
    out.final_torque_cost = cost;
  }
  out.feasible = true;
  out.effort = weighted / Scalar(options.samples - 1);
  return out;
}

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
