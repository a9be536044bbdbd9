#pragma once
/// @file
/// Is an arm configuration a usable one for a subtask? The person's checks of TOORAD, each graded
/// (how far from passing) so that an optimizer can be steered back, never a random penalty. The
/// grid search over them is arm_grid.hpp; the CMA-ES seeds from its feasible set, arm_seeds.hpp.
///
/// Checks, in evaluation order (cheap first; the first failure decides):
///  1. range of motion (the box and the profile's predicates) — violation in rad;
///  2. self-collision of the dressed arm — penetration [m];
///  3. arm–wheelchair collision — penetration [m];
///  4. the tool's path against the arm: clearance below `tool_clearance` — deficit [m];
///  5. the stretch constraint, when an arm is already dressed — excess beyond the soft band [m]
///     (exact on the waypoints: the distance to the anchor is convex along each straight segment,
///     so no sampled goal is farther than the farthest waypoint);
///  6. the sleeve map (a fixed-radius classifier over cloth trials, TOORAD's veto rule: any
///     non-success neighbor rejects) — the fraction of non-success neighbors in the ball.
/// The costs of a feasible configuration: C_t (torque_cost) and C_s (stretch excess ≤ soft band);
/// coarse cost = C_t + 5·C_s (the authors' grid objective).
///
/// A held sleeve (ArmFeasibilityContext::assistance = HoldOut, the forearm subtask: the robot holds
/// the sleeve out and the person reaches in, dressing/held_sleeve.hpp): a is the reach's target;
/// checks 1–3 at the target, then the reach along its way (check_held_reach: the same checks and
/// the held tool's clearance from the moving arm, whose failures count as checks 1–4), the stretch
/// at the held pose (the sleeve stays there), and the held sleeve's map. C_t is then the person's
/// effort: the time-mean of the torque cost over the reach. The path is the held pose alone.

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/gravity_torque.hpp"
#include "toorad/body/human_model.hpp"
#include "toorad/body/range_of_motion.hpp"
#include "toorad/body/self_collision.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/body/wheelchair.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dressing/held_reach.hpp"
#include "toorad/dressing/stretch.hpp"
#include "toorad/dressing/trajectory_policy.hpp"
#include "toorad/neighbors/radius_classifier.hpp"

namespace toorad {

/// The check that rejected a configuration (None: feasible).
enum class ArmCheck : std::uint8_t { None, RangeOfMotion, SelfCollision, Wheelchair, ToolPath, Stretch, SleeveMap };

/// Number of ArmCheck values.
inline constexpr int kArmCheckCount = 7;

/// Snake-case name of a check.
constexpr const char* to_string(ArmCheck c) noexcept {
  constexpr const char* kNames[] = {"none",      "range_of_motion", "self_collision", "wheelchair",
                                    "tool_path", "stretch",         "sleeve_map"};
  const int i = static_cast<int>(c);
  return i >= 0 && i < kArmCheckCount ? kNames[i] : "unknown";
}

/// What the checks are made against (pointers not owned; null wheelchair / sleeve map / anchor =
/// that check is off).
template <class Scalar>
struct ArmFeasibilityContext {
  const HumanModel<Scalar>* human = nullptr;   ///< required
  const RangeOfMotion<Scalar>* rom = nullptr;  ///< required: the dressed arm's
  const Wheelchair<Scalar>* wheelchair = nullptr;
  const RadiusNeighborsClassifier<Scalar, 4>* sleeve_map = nullptr;  ///< labels: int(SleeveOutcome)
  std::optional<Vec<Scalar, 3>> stretch_anchor;  ///< the other armhole's top, if the other arm is (partly) dressed
  /// HoldOut: a held sleeve (see the file comment), for the forearm subtask only (the code that
  /// builds the context refuses others; the checks do not look).
  Assistance assistance = Assistance::Pull;
};

/// Settings of the checks.
template <class Scalar>
struct ArmFeasibilityOptions {
  Scalar tool_clearance = Scalar(0.015);   ///< the tool path's smallest distance to the arm [m]
  int success_label = 0;                   ///< the sleeve map's success class (int(SleeveOutcome::Success))
  EmptyBall empty_ball = EmptyBall::Pass;  ///< a configuration with no labelled neighbor (the authors: passes)
  StretchLimits<Scalar> stretch;
  TrajectoryPolicy<Scalar> policy;
  HoldOutOptions<Scalar> hold_out;  ///< the held sleeve and the person's reach (HoldOut only)
};

/// Verdict on one configuration.
template <class Scalar>
struct ArmFeasibility {
  bool feasible = false;
  ArmCheck failed = ArmCheck::None;
  Scalar violation = 0;       ///< how far the failed check is from passing (units: see the file comment)
  Scalar torque_cost = 0;     ///< C_t ∈ [0, 1] (set whenever the range-of-motion check passed)
  Scalar stretch_excess = 0;  ///< C_s [m] (0 without an anchor)
  /// C_t + 5·C_s, the grid search's cost (meaningful when feasible).
  Scalar coarse_cost() const noexcept { return torque_cost + 5 * stretch_excess; }
};

/// @throws InvalidArgument naming the field (human or rom missing, a non-finite anchor, a sleeve
///         map that is not fitted, bad thresholds).
template <class Scalar>
void validate_arm_feasibility(const ArmFeasibilityContext<Scalar>& ctx, const ArmFeasibilityOptions<Scalar>& o) {
  TOORAD_CHECK(ctx.human != nullptr, "ArmFeasibilityContext.human is null");
  TOORAD_CHECK(ctx.rom != nullptr, "ArmFeasibilityContext.rom is null");
  validate_range_of_motion(*ctx.rom, "ArmFeasibilityContext.rom");
  TOORAD_CHECK(!ctx.sleeve_map || ctx.sleeve_map->fitted(), "ArmFeasibilityContext.sleeve_map is not fitted");
  TOORAD_CHECK(!ctx.stretch_anchor || ctx.stretch_anchor->allFinite(), "ArmFeasibilityContext.stretch_anchor = (",
               ctx.stretch_anchor ? ctx.stretch_anchor->x() : 0, ", ", ctx.stretch_anchor ? ctx.stretch_anchor->y() : 0,
               ", ", ctx.stretch_anchor ? ctx.stretch_anchor->z() : 0, "): must be finite");
  TOORAD_CHECK(std::isfinite(o.tool_clearance), "ArmFeasibilityOptions.tool_clearance = ", o.tool_clearance,
               ": must be finite");
  validate_stretch_limits(o.stretch);
  validate_trajectory_policy(o.policy);
  validate_hold_out_options(o.hold_out);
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

/// Checks `reach` into the sleeve held at X_WT (dressing/held_sleeve.hpp) against the person in
/// `ctx` (human, rom, wheelchair; the map and the anchor are not used) with checks.tool_clearance,
/// at checks.hold_out.samples poses in time order; the first failing pose decides. The range of motion's
/// forearm-elevation window (the dressing pose's, not a joint limit) holds at the target only.
/// Allocation: none. Complexity: options.samples × (forward kinematics + the person's checks).
template <class Scalar>
HeldReachCheck<Scalar> check_held_reach(const ArmFeasibilityContext<Scalar>& ctx, const ArmReach<Scalar>& reach,
                                        const Iso3<Scalar>& X_WT,
                                        const ArmFeasibilityOptions<Scalar>& checks = {}) noexcept {
  const HoldOutOptions<Scalar>& options = checks.hold_out;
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

/// Runs the checks (see the file comment) on configuration a of `side` for subtask `kind`. The
/// context and options must be valid (validate_arm_feasibility). Optionally returns the pose and
/// the path it computed.
/// Allocation: none. Complexity: O(1) plus one classifier query (O(3^4 + ball size)).
template <class Scalar>
ArmFeasibility<Scalar> check_arm_configuration(const ArmFeasibilityContext<Scalar>& ctx, Side side, SubtaskKind kind,
                                               const ArmAngles<Scalar>& a,
                                               const ArmFeasibilityOptions<Scalar>& options = {},
                                               ArmPose<Scalar>* pose_out = nullptr,
                                               SubtaskPath<Scalar>* path_out = nullptr) noexcept {
  ArmFeasibility<Scalar> out;
  auto fail = [&](ArmCheck check, Scalar violation) {
    out.failed = check;
    out.violation = violation;
    return out;
  };
  ArmPose<Scalar> local_pose;
  ArmPose<Scalar>& pose = pose_out ? *pose_out : local_pose;
  arm_forward_kinematics(*ctx.human, pose, side, a);
  const RomCheck<Scalar> rom = check_range_of_motion(*ctx.rom, a, pose);
  if (!rom.feasible) return fail(ArmCheck::RangeOfMotion, rom.violation);
  out.torque_cost = torque_cost(*ctx.human, pose);
  const SelfCollision<Scalar> self = check_self_collision(*ctx.human, pose);
  if (self.colliding) return fail(ArmCheck::SelfCollision, self.penetration);
  if (ctx.wheelchair) {
    const WheelchairCollision<Scalar> chair = check_wheelchair_collision(*ctx.wheelchair, pose);
    if (chair.colliding) return fail(ArmCheck::Wheelchair, chair.penetration);
  }
  SubtaskPath<Scalar> local_path;
  SubtaskPath<Scalar>& path = path_out ? *path_out : local_path;
  if (ctx.assistance == Assistance::HoldOut) {
    const Iso3<Scalar> X_WT = held_sleeve_pose(pose, options.policy, options.hold_out);
    path = SubtaskPath<Scalar>{};
    path.kind = kind;
    path.side = side;
    path.waypoints[0] = X_WT;
    path.count = 1;
    const HeldReachCheck<Scalar> reach =
        check_held_reach(ctx, detail::held_sleeve_reach(*ctx.human, side, a, X_WT, options.hold_out), X_WT, options);
    if (!reach.feasible) return fail(reach.failed, reach.violation);
    out.torque_cost = reach.effort;
  } else {
    path = subtask_path(pose, kind, options.policy);
    const Scalar clearance = tool_path_clearance(path, pose);
    if (clearance < options.tool_clearance) return fail(ArmCheck::ToolPath, options.tool_clearance - clearance);
  }
  if (ctx.stretch_anchor) {
    const Stretch<Scalar> s = stretch(*ctx.stretch_anchor, path.waypoints.data(), path.count, options.stretch);
    out.stretch_excess = s.excess;
    if (!s.feasible) return fail(ArmCheck::Stretch, s.excess - options.stretch.soft_band);
  }
  if (ctx.sleeve_map) {
    const RadiusNeighborsClassifier<Scalar, 4>& map = *ctx.sleeve_map;
    if (!map.passes_veto(a.coeffs(), options.success_label, options.empty_ball)) {
      const int ball = map.count_neighbors(a.coeffs());
      const int good = map.count_neighbors_with_label(a.coeffs(), options.success_label);
      return fail(ArmCheck::SleeveMap, ball > 0 ? Scalar(ball - good) / Scalar(ball) : Scalar(1));
    }
  }
  out.feasible = true;
  return out;
}

}  // namespace toorad
