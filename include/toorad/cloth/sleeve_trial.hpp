#pragma once
/// @file
/// One sleeve trial: the gripped sleeve settles under the tool, the tool pulls it along a path of
/// straight segments at a constant speed past a static arm of tapered capsules, every frame is
/// read (sleeve_outcome.hpp), and the run is classified Success, Caught or Missed, with the
/// tool–arm collision flag reported separately. The held trial is the other way round: the tool
/// holds the sleeve still and the arm moves into it.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "toorad/cloth/sleeve.hpp"
#include "toorad/cloth/sleeve_outcome.hpp"
#include "toorad/cloth/xpbd_cloth.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/geometry/capsule.hpp"

namespace toorad {

/// The most limbs a sleeve's arm may have.
inline constexpr std::size_t kMaxSleeveArmLimbs = 8;

/// The arm a sleeve is pulled onto: its capsules (the colliders) and its axis from the fist's tip.
template <class Scalar>
struct SleeveArm {
  std::vector<TaperedCapsule<Scalar>> capsules;
  ArmAxis<Scalar> axis;
  Scalar pass_progress = 0;  ///< arc length of the wrist (the back of the hand) on the axis [m]
  Scalar goal_progress = 0;  ///< arc length of the most proximal joint [m]
};

namespace detail {
/// The axis of limbs[0..n) (see make_sleeve_arm) into points[0..n + 2): the fist's tip, then the
/// limbs' distal joints from the hand back, then the first limb's proximal joint.
template <class Scalar>
void sleeve_axis_points(const TaperedCapsule<Scalar>* limbs, std::size_t n, Vec<Scalar, 3>* points) noexcept {
  const TaperedCapsule<Scalar>& hand = limbs[n - 1];
  points[0] = hand.p1 + hand.r1 * (hand.p1 - hand.p0).normalized();
  for (std::size_t k = 0; k < n; ++k) points[k + 1] = limbs[n - 1 - k].p1;
  points[n + 1] = limbs[0].p0;
}
}  // namespace detail

/// The arm from its limbs in order from the most proximal (upper arm or forearm) to the hand, each
/// capsule running from its proximal joint (p0) to its distal one (p1), consecutive limbs joined
/// (limb[i].p1 = limb[i + 1].p0), as body/ poses them. The axis starts at the fist's tip (the last
/// capsule's p1 pushed out by its radius r1) and runs back through the joints; the hand is passed
/// at the last limb's p0 (the wrist), the goal is the first limb's p0 (elbow or shoulder).
/// @throws InvalidArgument if there are no limbs or more than kMaxSleeveArmLimbs, a capsule is invalid or consecutive
/// limbs are
///         more than 1 mm apart at their joint.
/// Allocation: the arm. Complexity: O(limbs).
template <class Scalar>
SleeveArm<Scalar> make_sleeve_arm(const std::vector<TaperedCapsule<Scalar>>& limbs) {
  TOORAD_CHECK(!limbs.empty() && limbs.size() <= kMaxSleeveArmLimbs, "make_sleeve_arm: ", limbs.size(),
               " limbs: needs 1 to ", kMaxSleeveArmLimbs);
  for (std::size_t i = 0; i < limbs.size(); ++i) {
    make_tapered_capsule(limbs[i].p0, limbs[i].p1, limbs[i].r0, limbs[i].r1, "make_sleeve_arm: limb");
    TOORAD_CHECK((limbs[i].p1 - limbs[i].p0).norm() > 0, "make_sleeve_arm: limb ", i, " has zero length");
    if (i > 0) {
      TOORAD_CHECK((limbs[i - 1].p1 - limbs[i].p0).norm() <= Scalar(1e-3), "make_sleeve_arm: limbs ", i - 1, " and ", i,
                   " are not joined");
    }
  }
  std::vector<Vec<Scalar, 3>> points(limbs.size() + 2);
  detail::sleeve_axis_points(limbs.data(), limbs.size(), points.data());
  SleeveArm<Scalar> arm;
  arm.capsules = limbs;
  arm.axis = ArmAxis<Scalar>(std::move(points));
  arm.pass_progress = arm.axis.arc_length(2);
  arm.goal_progress = arm.axis.length();
  return arm;
}

/// Puts `arm` (from make_sleeve_arm) on `limbs` — as many as it has, posed as make_sleeve_arm
/// requires, e.g. the same arm in another configuration: its capsules and axis follow; pass and
/// goal progress stay (they are arc lengths, which the limbs' lengths fix). For an arm that moves
/// during a trial. Unchecked: give valid, joined limbs (body/ poses them so).
/// Allocation: none. Complexity: O(limbs).
template <class Scalar>
void repose_sleeve_arm(SleeveArm<Scalar>& arm, const TaperedCapsule<Scalar>* limbs) {
  const std::size_t n = arm.capsules.size();
  Vec<Scalar, 3> points[kMaxSleeveArmLimbs + 2];
  for (std::size_t i = 0; i < n; ++i) arm.capsules[i] = limbs[i];
  detail::sleeve_axis_points(limbs, n, points);
  arm.axis.assign(points, n + 2);
}

/// The straight pull of the paper's Fig. 3: the tool starts `lead` beyond the fist's tip on the
/// line of the axis' first segment (the hand's direction), offset by (offset_y, offset_z), and
/// moves parallel to that line to the offset of the arm's proximal end. Tool frame: x along the
/// travel (towards the arm), y = normalize(up × x) (horizontal), z = x × y (upwards); the offsets
/// are along y and z. `up` is the simulation frame's vertical.
/// @throws InvalidArgument if the hand's direction is parallel to `up` or an input is not finite.
/// Allocation: the two waypoints. Complexity: O(1).
template <class Scalar>
std::vector<Iso3<Scalar>> straight_pull_path(const SleeveArm<Scalar>& arm, Scalar offset_y, Scalar offset_z,
                                             Scalar lead = Scalar(0.3),
                                             const Vec<Scalar, 3>& up = Vec<Scalar, 3>::UnitZ()) {
  TOORAD_CHECK(std::isfinite(offset_y) && std::isfinite(offset_z) && std::isfinite(lead) && up.allFinite(),
               "straight_pull_path: offsets (", offset_y, ", ", offset_z, "), lead ", lead, ": must be finite");
  const auto& points = arm.axis.points();
  const Vec<Scalar, 3> x = (points[1] - points[0]).normalized();
  const Vec<Scalar, 3> side = up.cross(x);
  TOORAD_CHECK(side.norm() > Scalar(1e-6) * up.norm(), "straight_pull_path: the hand points along `up`");
  const Vec<Scalar, 3> y = side.normalized();
  const Vec<Scalar, 3> z = x.cross(y);
  Iso3<Scalar> start = Iso3<Scalar>::Identity();
  start.linear() << x, y, z;
  Iso3<Scalar> end = start;
  const Vec<Scalar, 3> offset = offset_y * y + offset_z * z;
  start.translation() = points.front() - lead * x + offset;
  end.translation() = points.front() + x.dot(points.back() - points.front()) * x + offset;
  return {start, end};
}

/// How a trial runs and what counts as what.
template <class Scalar>
struct SleeveTrialOptions {
  Scalar speed = Scalar(0.15);            ///< tool speed along the path [m/s] (real rig 0.10–0.15)
  Scalar settle_time = Scalar(1.0);       ///< the sleeve hangs under the still tool first [s]
  Scalar hold_time = Scalar(0.25);        ///< the tool rests at the end before the verdict [s]
  Scalar tool_clearance = Scalar(0.015);  ///< tool–arm collision when the tool's origin comes
                                          ///< closer than this to the arm's surface (jaw size) [m]
  SleeveOutcomeRule<Scalar> rule;         ///< pass/goal progress are taken from the arm
  /// End the pull at the first frame whose outcome no later frame can change
  /// (SleeveVerdictAccumulator::decided): the same outcome, sooner; the frames, forces, strain
  /// and tool distance then cover the pull up to that frame only.
  bool stop_when_decided = false;
};

/// A trial's verdict, its frames and the tool–arm collision flag.
template <class Scalar>
struct SleeveTrialResult {
  SleeveVerdict<Scalar> verdict;
  bool tool_arm_collision = false;
  Scalar min_tool_distance = std::numeric_limits<Scalar>::infinity();  ///< to the arm's surface [m]
  Scalar max_strain = 0;                    ///< the largest edge strain at any frame of the pull (a health check)
  std::vector<SleeveFrame<Scalar>> frames;  ///< the pull's frames, one per step()
  SleeveOutcome outcome() const noexcept { return verdict.outcome; }
};

/// @throws InvalidArgument naming the field unless speed > 0, the times and thresholds ≥ 0, all
///         finite.
template <class Scalar>
void validate_sleeve_trial_options(const SleeveTrialOptions<Scalar>& options) {
  TOORAD_CHECK(std::isfinite(options.speed) && options.speed > 0, "SleeveTrialOptions.speed = ", options.speed,
               ": must be finite and > 0");
  TOORAD_CHECK(std::isfinite(options.settle_time) && options.settle_time >= 0,
               "SleeveTrialOptions.settle_time = ", options.settle_time, ": must be finite and >= 0");
  TOORAD_CHECK(std::isfinite(options.hold_time) && options.hold_time >= 0,
               "SleeveTrialOptions.hold_time = ", options.hold_time, ": must be finite and >= 0");
  auto non_negative = [](Scalar value, const char* field) {
    TOORAD_CHECK(std::isfinite(value) && value >= 0, "SleeveTrialOptions.", field, " = ", value,
                 ": must be finite and >= 0");
  };
  non_negative(options.tool_clearance, "tool_clearance");
  non_negative(options.rule.goal_margin, "rule.goal_margin");
  non_negative(options.rule.stall_distance, "rule.stall_distance");
  non_negative(options.rule.caught_force, "rule.caught_force");
}

/// `rule` with the pass and goal progress of `arm` (what a trial on `arm` is judged by).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
SleeveOutcomeRule<Scalar> arm_outcome_rule(const SleeveArm<Scalar>& arm, SleeveOutcomeRule<Scalar> rule) noexcept {
  rule.pass_progress = arm.pass_progress;
  rule.goal_progress = arm.goal_progress;
  return rule;
}

/// The tool pose at path length l along straight segments between waypoints (position linear,
/// orientation by slerp within each segment); clamped to the ends.
/// Allocation: none. Complexity: O(waypoints).
template <class Scalar>
Iso3<Scalar> tool_pose_along(const std::vector<Iso3<Scalar>>& waypoints, Scalar l) noexcept {
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    const Vec<Scalar, 3> a = waypoints[i].translation(), b = waypoints[i + 1].translation();
    const Scalar segment = (b - a).norm();
    if (l > segment && i + 2 < waypoints.size()) {
      l -= segment;
      continue;
    }
    const Scalar t = segment > 0 ? std::clamp(l / segment, Scalar(0), Scalar(1)) : Scalar(1);
    Iso3<Scalar> X = Iso3<Scalar>::Identity();
    X.linear() = Eigen::Quaternion<Scalar>(waypoints[i].rotation())
                     .slerp(t, Eigen::Quaternion<Scalar>(waypoints[i + 1].rotation()))
                     .toRotationMatrix();
    X.translation() = a + t * (b - a);
    return X;
  }
  return waypoints.front();
}

/// What the sleeve in `data` shows with the tool at p_WT on an arm along `axis`, at `time` [s]:
/// the tool's and the armhole centroid's progress along the axis, whether the armhole encircles
/// it, the cloth's force on the tool and the sum of its forces on the capsules (data's last frame).
/// Allocation: none. Complexity: O(armhole + axis points + colliders).
template <class Scalar>
SleeveFrame<Scalar> read_sleeve_frame(const ArmAxis<Scalar>& axis, const SleeveMesh<Scalar>& sleeve,
                                      const ClothData<Scalar>& data, const Vec<Scalar, 3>& p_WT, Scalar time) noexcept {
  SleeveFrame<Scalar> frame;
  frame.time = time;
  frame.tool_progress = axis.project(p_WT);
  Vec<Scalar, 3> rim = Vec<Scalar, 3>::Zero();
  for (int i : sleeve.armhole) rim += data.position(i);
  frame.rim_progress = axis.project(rim / Scalar(sleeve.armhole.size()));
  frame.encircled = rim_encircles(axis, data.x.data(), data.y.data(), data.z.data(), sleeve.armhole);
  frame.tool_force = data.tool_force.norm();
  Vec<Scalar, 3> on_arm = Vec<Scalar, 3>::Zero();
  for (const auto& force : data.contact_forces) on_arm += force;
  frame.arm_force = on_arm.norm();
  return frame;
}

namespace detail {
/// One frame of a trial into `verdict` and `result`: the frame, the tool's distance to the arm's
/// surface, the largest strain.
template <class Scalar>
void record_trial_frame(const ClothModel<Scalar>& model, const ClothData<Scalar>& data,
                        const SleeveFrame<Scalar>& frame, const Vec<Scalar, 3>& p_tool,
                        SleeveVerdictAccumulator<Scalar>& verdict, SleeveTrialResult<Scalar>& result) {
  result.frames.push_back(frame);
  verdict.add(frame);
  for (const auto& c : data.capsules())
    result.min_tool_distance = std::min(result.min_tool_distance, c.signed_distance(p_tool));
  result.max_strain = std::max(result.max_strain, max_edge_strain(model, data));
}
}  // namespace detail

/// Runs one trial: resets `data` with the sleeve under the tool at waypoints[0], settles for
/// settle_time, pulls along the waypoints at `speed`, holds for hold_time (or, with
/// stop_when_decided, stops once the outcome is decided), and classifies.
/// `model` must have been built from `sleeve.mesh`. Deterministic: the same inputs give the same
/// result bit for bit; run trials in parallel with one ClothData each.
/// @throws InvalidArgument for fewer than 2 waypoints, non-finite waypoints, speed ≤ 0, negative or
///         non-finite times and thresholds, an empty arm, a model not built from `sleeve`, or data
///         that does not fit the model or the arm (set_colliders' rules).
/// Allocation: the frames (O(frames)); none inside step(). Complexity: O(frames · step).
template <class Scalar>
SleeveTrialResult<Scalar> run_sleeve_trial(const ClothModel<Scalar>& model, ClothData<Scalar>& data,
                                           const SleeveMesh<Scalar>& sleeve, const SleeveArm<Scalar>& arm,
                                           const std::vector<Iso3<Scalar>>& waypoints,
                                           const SleeveTrialOptions<Scalar>& options = {}) {
  TOORAD_CHECK(waypoints.size() >= 2, "run_sleeve_trial: ", waypoints.size(), " waypoints: needs at least 2");
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    TOORAD_CHECK(waypoints[i].matrix().allFinite(), "run_sleeve_trial: waypoints[", i, "] is not finite");
  }
  validate_sleeve_trial_options(options);
  TOORAD_CHECK(model.particle_count() == sleeve.mesh.positions.cols(), "run_sleeve_trial: the model has ",
               model.particle_count(), " particles, the sleeve ", sleeve.mesh.positions.cols());
  TOORAD_CHECK(arm.axis.points().size() >= 2 && !arm.capsules.empty(),
               "run_sleeve_trial: the arm has no axis or no capsules (build it with make_sleeve_arm)");
  set_colliders(model, data, arm.capsules);

  Scalar path_length = 0;
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    path_length += (waypoints[i + 1].translation() - waypoints[i].translation()).norm();
  }
  const Scalar dt = model.parameters().frame_dt;
  const auto settle_frames = static_cast<long>(std::ceil(options.settle_time / dt));
  const auto pull_frames = static_cast<long>(std::ceil(path_length / (options.speed * dt)));
  const auto hold_frames = static_cast<long>(std::ceil(options.hold_time / dt));

  SleeveTrialResult<Scalar> result;
  result.frames.reserve(static_cast<std::size_t>(pull_frames + hold_frames));
  SleeveVerdictAccumulator<Scalar> verdict(arm_outcome_rule(arm, options.rule));  // classify_sleeve's rule, per frame
  reset(model, data, waypoints.front());
  for (long f = 0; f < settle_frames; ++f) step(model, data, waypoints.front());
  for (long f = 1; f <= pull_frames + hold_frames && !(options.stop_when_decided && verdict.decided()); ++f) {
    const Scalar travelled = std::min(path_length, Scalar(f) * dt * options.speed);
    const Iso3<Scalar> X_WT = tool_pose_along(waypoints, travelled);
    step(model, data, X_WT);
    const Vec<Scalar, 3> p_tool = X_WT.translation();
    detail::record_trial_frame(model, data, read_sleeve_frame(arm.axis, sleeve, data, p_tool, Scalar(f) * dt), p_tool,
                               verdict, result);
  }
  result.tool_arm_collision = result.min_tool_distance < options.tool_clearance;
  result.verdict = verdict.verdict();
  return result;
}

/// Runs a trial in which the tool holds the sleeve still at X_WT and the arm moves into it (the
/// person's reach; dressing/held_sleeve.hpp): resets `data` with the sleeve under the tool and
/// settles it for settle_time around `arm` in its starting pose; then for `duration` seconds, each
/// frame, `arm_at(t, arm)` re-poses the arm for time t (repose_sleeve_arm) and the capsules move
/// there through the frame (move_capsules: the moving arm carries the cloth it touches by
/// friction); then holds for hold_time (or stops once the outcome is decided). Every frame is read
/// on the arm's axis where it is (read_sleeve_frame with the still tool) and judged by the rule of
/// a pull, whose signals are relative — the tool's progress along the arm and the opening's — so
/// the same outcome classes mean the same things. `options.speed` is not used (the motion sets the
/// pace).
/// `arm` must come from make_sleeve_arm; its pass and goal progress are the rule's. Deterministic.
/// @throws InvalidArgument for a non-finite tool pose, a duration that is not finite and > 0 or
///         above an hour, the options' and set_colliders' rules, a model not built from `sleeve`.
/// Allocation: the frames (O(frames)) and a copy of the arm; none per frame given an allocation-free
/// `arm_at`. Complexity: O(frames · step).
template <class Scalar, class ArmAt>
SleeveTrialResult<Scalar> run_held_sleeve_trial(const ClothModel<Scalar>& model, ClothData<Scalar>& data,
                                                const SleeveMesh<Scalar>& sleeve, SleeveArm<Scalar> arm,
                                                const Iso3<Scalar>& X_WT, Scalar duration, ArmAt&& arm_at,
                                                const SleeveTrialOptions<Scalar>& options = {}) {
  TOORAD_CHECK(X_WT.matrix().allFinite(), "run_held_sleeve_trial: the tool pose is not finite");
  TOORAD_CHECK(std::isfinite(duration) && duration > 0 && duration <= 3600,
               "run_held_sleeve_trial: duration = ", duration, ": must be finite, > 0 and <= 3600 s");
  validate_sleeve_trial_options(options);
  TOORAD_CHECK(model.particle_count() == sleeve.mesh.positions.cols(), "run_held_sleeve_trial: the model has ",
               model.particle_count(), " particles, the sleeve ", sleeve.mesh.positions.cols());
  TOORAD_CHECK(arm.axis.points().size() == arm.capsules.size() + 2 && !arm.capsules.empty(),
               "run_held_sleeve_trial: the arm has no axis or no capsules (build it with make_sleeve_arm)");
  set_colliders(model, data, arm.capsules);
  const Scalar dt = model.parameters().frame_dt;
  const auto settle_frames = static_cast<long>(std::ceil(options.settle_time / dt));
  const auto motion_frames = static_cast<long>(std::ceil(duration / dt));
  const auto hold_frames = static_cast<long>(std::ceil(options.hold_time / dt));

  SleeveTrialResult<Scalar> result;
  result.frames.reserve(static_cast<std::size_t>(motion_frames + hold_frames));
  SleeveVerdictAccumulator<Scalar> verdict(arm_outcome_rule(arm, options.rule));
  reset(model, data, X_WT);
  for (long f = 0; f < settle_frames; ++f) step(model, data, X_WT);
  const Vec<Scalar, 3> p_tool = X_WT.translation();
  for (long f = 1; f <= motion_frames + hold_frames && !(options.stop_when_decided && verdict.decided()); ++f) {
    const Scalar t = std::min(duration, Scalar(f) * dt);
    arm_at(t, arm);
    move_capsules(model, data, arm.capsules);
    step(model, data, X_WT);
    detail::record_trial_frame(model, data, read_sleeve_frame(arm.axis, sleeve, data, p_tool, Scalar(f) * dt), p_tool,
                               verdict, result);
  }
  result.tool_arm_collision = result.min_tool_distance < options.tool_clearance;
  result.verdict = verdict.verdict();
  return result;
}

}  // namespace toorad
