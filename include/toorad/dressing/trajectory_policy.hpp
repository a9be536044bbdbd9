#pragma once
/// @file
/// TOORAD's trajectory policy: for an arm posed by body/ and a subtask, the tool's waypoints in
/// limb frames, the straight segments between them sampled into goal poses, and the goals of the
/// PR2 gripper that holds the sleeve.
///
/// Tool frame T (the sleeve's, see cloth/sleeve.hpp): x along the travel (proximally along the
/// limb), y horizontal = normalize(z_W × x), z = x × y (about up). Waypoints, each `height` above
/// the limb axis along the limb frame's z (limb frames: body/arm_kinematics.hpp; a waypoint is the
/// limb frame · [Rz(180°) | (dx, 0, height)]):
///  - start: the fist's tip (fist centre + fist radius along the hand) + start_beyond_fist_tip;
///  - forearm end: forearm_end_offset along the forearm from the elbow (−0.03 m: just past it);
///  - upper-arm end: upper_arm_end_offset along the upper arm from the shoulder (−0.05 m);
///  - shoulder top: shoulder_top_height straight above the shoulder joint, z = up, x = the
///    horizontal part of the upper-arm end's x (of its z when that x is vertical).
/// Whole arm: all four; forearm: start → forearm end; upper arm: forearm end → shoulder top.
/// Between waypoints the tool moves on straight segments, position linear and orientation by
/// slerp, the same path the cloth trial pulls along (cloth/sleeve_trial.hpp, tool_pose_along). The
/// authors' goals instead kept each segment's start orientation and jumped from the forearm end to
/// the upper-arm line when the elbow is bent; toorad does not.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dressing/robot_goal.hpp"
#include "toorad/geometry/capsule.hpp"

namespace toorad {

/// The policy's offsets (defaults: the paper's) and the sleeve grasp.
template <class Scalar>
struct TrajectoryPolicy {
  Scalar height = Scalar(0.1);                  ///< waypoints above the limb axis [m]
  Scalar start_beyond_fist_tip = 0;             ///< start this far past the fist's tip [m]
  Scalar forearm_end_offset = Scalar(-0.03);    ///< along the forearm from the elbow [m]
  Scalar upper_arm_end_offset = Scalar(-0.05);  ///< along the upper arm from the shoulder [m]
  Scalar shoulder_top_height = Scalar(0.1);     ///< final waypoint above the shoulder joint [m]
  /// The tool frame's origin in the PR2's r_gripper_tool_frame G [m]; T is G turned by +90° about
  /// G's z for the person's right arm (tool x = gripper y) and by −90° for the left (the authors'
  /// gripper_B_tool).
  Vec<Scalar, 3> p_GT = Vec<Scalar, 3>(Scalar(0.0303), 0, Scalar(-0.03875));
};

/// How many goals the segments are sampled into (the first waypoint is a goal too).
struct GoalSampling {
  int per_limb_segment = 3;      ///< goals on a segment that ends at the forearm or upper-arm end
  int per_shoulder_segment = 1;  ///< goals on the segment that ends at the shoulder top
  /// The optimization's sampling: 8 goals for the whole arm (4 forearm, 5 upper arm).
  static constexpr GoalSampling optimizing() noexcept { return {3, 1}; }
  /// The final refinement's: 20 goals for the whole arm (10 forearm, 11 upper arm).
  static constexpr GoalSampling refinement() noexcept { return {9, 1}; }
};

/// The waypoints of one subtask, tool poses in W (2 to 4 of them, see the file comment).
template <class Scalar>
struct SubtaskPath {
  SubtaskKind kind = SubtaskKind::WholeArm;
  Side side = Side::Left;
  std::array<Iso3<Scalar>, 4> waypoints{};
  int count = 0;
  /// Number of straight segments.
  int segments() const noexcept { return count - 1; }
  /// True for the segment that ends at the shoulder top (the last of a whole-arm or upper-arm path).
  bool shoulder_segment(int k) const noexcept { return kind != SubtaskKind::Forearm && k == count - 2; }
  /// The waypoints as a vector (what run_sleeve_trial takes). Allocation: the vector.
  std::vector<Iso3<Scalar>> to_vector() const {
    return std::vector<Iso3<Scalar>>(waypoints.begin(), waypoints.begin() + count);
  }
};

/// @throws InvalidArgument naming the first non-finite offset.
template <class Scalar>
void validate_trajectory_policy(const TrajectoryPolicy<Scalar>& p) {
  TOORAD_CHECK(std::isfinite(p.height), "TrajectoryPolicy.height = ", p.height, ": must be finite");
  TOORAD_CHECK(std::isfinite(p.start_beyond_fist_tip),
               "TrajectoryPolicy.start_beyond_fist_tip = ", p.start_beyond_fist_tip, ": must be finite");
  TOORAD_CHECK(std::isfinite(p.forearm_end_offset), "TrajectoryPolicy.forearm_end_offset = ", p.forearm_end_offset,
               ": must be finite");
  TOORAD_CHECK(std::isfinite(p.upper_arm_end_offset),
               "TrajectoryPolicy.upper_arm_end_offset = ", p.upper_arm_end_offset, ": must be finite");
  TOORAD_CHECK(std::isfinite(p.shoulder_top_height), "TrajectoryPolicy.shoulder_top_height = ", p.shoulder_top_height,
               ": must be finite");
  TOORAD_CHECK(p.p_GT.allFinite(), "TrajectoryPolicy.p_GT = (", p.p_GT.x(), ", ", p.p_GT.y(), ", ", p.p_GT.z(),
               "): must be finite");
}

/// @throws InvalidArgument if a count is below 1 or above 100.
inline void validate_goal_sampling(const GoalSampling& s) {
  TOORAD_CHECK(s.per_limb_segment >= 1 && s.per_limb_segment <= 100,
               "GoalSampling.per_limb_segment = ", s.per_limb_segment, ": must be in [1, 100]");
  TOORAD_CHECK(s.per_shoulder_segment >= 1 && s.per_shoulder_segment <= 100,
               "GoalSampling.per_shoulder_segment = ", s.per_shoulder_segment, ": must be in [1, 100]");
}

namespace detail {
/// limb frame · [Rz(180°) | (dx, 0, height)].
template <class Scalar>
Iso3<Scalar> limb_waypoint(const Iso3<Scalar>& X_WL, Scalar dx, Scalar height) noexcept {
  Iso3<Scalar> X = Iso3<Scalar>::Identity();
  X.linear().col(0) = -X_WL.linear().col(0);
  X.linear().col(1) = -X_WL.linear().col(1);
  X.linear().col(2) = X_WL.linear().col(2);
  X.translation() = X_WL * Vec<Scalar, 3>(dx, 0, height);
  return X;
}

/// Upright tool pose at p whose x is the horizontal part of `toward` (of `fallback` if `toward` is
/// within 1e-6 of vertical).
template <class Scalar>
Iso3<Scalar> upright_pose(const Vec<Scalar, 3>& p, const Vec<Scalar, 3>& toward,
                          const Vec<Scalar, 3>& fallback) noexcept {
  Vec<Scalar, 3> x(toward.x(), toward.y(), 0);
  if (x.norm() < Scalar(1e-6)) x = Vec<Scalar, 3>(fallback.x(), fallback.y(), 0);
  x.normalize();
  Iso3<Scalar> X = Iso3<Scalar>::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = Vec<Scalar, 3>::UnitZ().cross(x);
  X.linear().col(2) = Vec<Scalar, 3>::UnitZ();
  X.translation() = p;
  return X;
}
}  // namespace detail

/// The waypoints of `kind` for an arm posed by arm_forward_kinematics (see the file comment); the
/// fist radius is the hand capsule's distal radius. `policy` must be valid
/// (validate_trajectory_policy).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
SubtaskPath<Scalar> subtask_path(const ArmPose<Scalar>& pose, SubtaskKind kind,
                                 const TrajectoryPolicy<Scalar>& policy = TrajectoryPolicy<Scalar>{}) noexcept {
  const Iso3<Scalar> start =
      detail::limb_waypoint(pose.X_WH, pose.hand.r1 + policy.start_beyond_fist_tip, policy.height);
  const Iso3<Scalar> forearm_end = detail::limb_waypoint(pose.X_WF, policy.forearm_end_offset, policy.height);
  const Iso3<Scalar> upper_end = detail::limb_waypoint(pose.X_WU, policy.upper_arm_end_offset, policy.height);
  const Iso3<Scalar> top =
      detail::upright_pose(Vec<Scalar, 3>(pose.shoulder + policy.shoulder_top_height * Vec<Scalar, 3>::UnitZ()),
                           Vec<Scalar, 3>(upper_end.linear().col(0)), Vec<Scalar, 3>(upper_end.linear().col(2)));
  SubtaskPath<Scalar> path;
  path.kind = kind;
  path.side = pose.side;
  auto add = [&](const Iso3<Scalar>& X) { path.waypoints[static_cast<std::size_t>(path.count++)] = X; };
  if (kind != SubtaskKind::UpperArm) add(start);
  add(forearm_end);
  if (kind != SubtaskKind::Forearm) {
    add(upper_end);
    add(top);
  }
  return path;
}

/// The shoulder-top waypoint's position for an arm of `human` (independent of the arm's pose): the
/// stretch constraint's anchor once that arm is dressed.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Vec<Scalar, 3> shoulder_top(const HumanModel<Scalar>& human, Side side,
                            const TrajectoryPolicy<Scalar>& policy = TrajectoryPolicy<Scalar>{}) noexcept {
  return human.shoulder(side) + policy.shoulder_top_height * Vec<Scalar, 3>::UnitZ();
}

/// Goals on segment k of `path` under `sampling` (not counting the first waypoint).
template <class Scalar>
int segment_goal_count(const SubtaskPath<Scalar>& path, int k, const GoalSampling& sampling) noexcept {
  return path.shoulder_segment(k) ? sampling.per_shoulder_segment : sampling.per_limb_segment;
}

/// Number of goals sample_goals writes: 1 + Σ segment_goal_count.
template <class Scalar>
int goal_count(const SubtaskPath<Scalar>& path, const GoalSampling& sampling) noexcept {
  int n = 1;
  for (int k = 0; k < path.segments(); ++k) n += segment_goal_count(path, k, sampling);
  return n;
}

/// The tool's pose at fraction t ∈ [0, 1] of the straight segment a → b (position linear,
/// orientation slerp).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Iso3<Scalar> interpolate_pose(const Iso3<Scalar>& a, const Iso3<Scalar>& b, Scalar t) noexcept {
  Iso3<Scalar> X = Iso3<Scalar>::Identity();
  const Eigen::Quaternion<Scalar> qa(a.linear()), qb(b.linear());
  X.linear() = qa.slerp(t, qb).toRotationMatrix();
  X.translation() = (1 - t) * a.translation() + t * b.translation();
  return X;
}

/// The tool goals of `path`: the first waypoint, then segment_goal_count(k) evenly spaced poses on
/// each segment k, the last at its end waypoint. Writes goal_count(path, sampling) poses into
/// `out` (resized; `sampling` must be valid).
/// Allocation: none when out has the capacity. Complexity: O(goals).
template <class Scalar>
void sample_goals(const SubtaskPath<Scalar>& path, const GoalSampling& sampling, std::vector<Iso3<Scalar>>& out) {
  out.resize(static_cast<std::size_t>(goal_count(path, sampling)));
  std::size_t g = 0;
  out[g++] = path.waypoints[0];
  for (int k = 0; k < path.segments(); ++k) {
    const int n = segment_goal_count(path, k, sampling);
    const Iso3<Scalar>& a = path.waypoints[static_cast<std::size_t>(k)];
    const Iso3<Scalar>& b = path.waypoints[static_cast<std::size_t>(k) + 1];
    for (int j = 1; j <= n; ++j)
      out[g++] = j == n ? b : interpolate_pose(a, b, static_cast<Scalar>(j) / static_cast<Scalar>(n));
  }
}

/// X_TG, the PR2 gripper tool frame in the sleeve's tool frame for a dressed arm (see
/// TrajectoryPolicy::p_GT).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Iso3<Scalar> gripper_in_tool(Side side, const TrajectoryPolicy<Scalar>& policy = TrajectoryPolicy<Scalar>{}) noexcept {
  const Scalar s = side == Side::Right ? Scalar(1) : Scalar(-1);
  Iso3<Scalar> X_GT = Iso3<Scalar>::Identity();
  X_GT.linear() << 0, -s, 0, s, 0, 0, 0, 0, 1;  // Rz(±90°)
  X_GT.translation() = policy.p_GT;
  return X_GT.inverse();
}

/// The goals of the frame G that holds the sleeve for the tool goals of `path` (as sample_goals
/// wrote them): X_WG = X_WT · X_TG. The goals of a forearm or whole-arm path's first segment (where
/// the gown hangs near the wheelchair) ask for the gown-box test, as the authors' first three
/// goals did.
/// Allocation: none when out has the capacity. Complexity: O(goals).
template <class Scalar>
void tool_link_goals(const SubtaskPath<Scalar>& path, const GoalSampling& sampling,
                     const std::vector<Iso3<Scalar>>& tool_goals, const Iso3<Scalar>& X_TG,
                     std::vector<RobotGoal<Scalar>>& out) {
  const int gown_goals = path.kind == SubtaskKind::UpperArm ? 0 : 1 + segment_goal_count(path, 0, sampling);
  out.resize(tool_goals.size());
  for (std::size_t g = 0; g < tool_goals.size(); ++g) {
    out[g].X_WG = tool_goals[g] * X_TG;
    out[g].check_gown_box = static_cast<int>(g) < gown_goals;
  }
}

/// The PR2's goals (r_gripper_tool_frame) for the tool goals of `path`: tool_link_goals with
/// gripper_in_tool.
/// Allocation: none when out has the capacity. Complexity: O(goals).
template <class Scalar>
void gripper_goals(const SubtaskPath<Scalar>& path, const GoalSampling& sampling,
                   const std::vector<Iso3<Scalar>>& tool_goals, std::vector<RobotGoal<Scalar>>& out,
                   const TrajectoryPolicy<Scalar>& policy = TrajectoryPolicy<Scalar>{}) {
  tool_link_goals(path, sampling, tool_goals, gripper_in_tool(path.side, policy), out);
}

/// X_TG of a robot whose grasp is X_GT_right (the tool frame in its tool link's frame G for the
/// person's right arm; for the left arm turned half a turn about T's z, as the PR2's ±90°).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Iso3<Scalar> tool_link_in_tool(Side side, const Iso3<Scalar>& X_GT_right) noexcept {
  Iso3<Scalar> X_GT = X_GT_right;
  if (side == Side::Left) X_GT.linear().leftCols(2) *= Scalar(-1);  // · Rz(180°)
  return X_GT.inverse();
}

/// The smallest distance from the tool's straight path to the dressed arm's surface (upper arm,
/// forearm, hand capsules; negative inside) [m]. The tool is a point on the path; compare with a
/// clearance such as the gripper jaw's size (SleeveTrialOptions::tool_clearance).
/// Allocation: none. Complexity: O(segments).
template <class Scalar>
Scalar tool_path_clearance(const SubtaskPath<Scalar>& path, const ArmPose<Scalar>& pose) noexcept {
  Scalar best = std::numeric_limits<Scalar>::infinity();
  for (int k = 0; k < path.segments(); ++k) {
    const TaperedCapsule<Scalar> segment{path.waypoints[static_cast<std::size_t>(k)].translation(),
                                         path.waypoints[static_cast<std::size_t>(k) + 1].translation(), 0, 0};
    for (const TaperedCapsule<Scalar>* limb : {&pose.upper_arm, &pose.forearm, &pose.hand})
      best = std::min(best, capsule_capsule_distance(segment, *limb));
  }
  return best;
}

}  // namespace toorad
