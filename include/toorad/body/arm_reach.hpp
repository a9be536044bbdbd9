#pragma once
/// @file
/// The person's own arm motion: a reach in which the fist moves on a straight line to its place in
/// a target configuration, with a minimum-jerk time course, the elbow following. Used when the
/// robot holds a sleeve still and the person puts the arm through it (dressing/held_sleeve.hpp).
///
/// The model: point-to-point reaches of the human arm have nearly straight hand paths and
/// bell-shaped speed profiles that the minimum-jerk trajectory fits (Flash & Hogan, "The
/// coordination of arm movements", J. Neuroscience 5(7), 1985). Here the line is the target
/// forearm's axis, so the hand leads into an opening held across it and the forearm slides along
/// its own axis at the end. The arm is the planner's two-link arm (body/arm_kinematics.hpp) with
/// the shoulder joint fixed: for a fist at P the elbow lies on the circle of points at upper-arm
/// length from the shoulder and forearm-plus-hand length from P; it is taken in the target arm's
/// plane (which holds the whole line), bent the way the target elbow bends, so the motion keeps the
/// target's swivel throughout and ends exactly in the target pose. The arm angles of each pose follow from its
/// limb directions (arm_angles_from_directions), for the range-of-motion check along the way.

#include <algorithm>
#include <cmath>

#include "toorad/body/arm_angles.hpp"
#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/human_model.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

/// The minimum-jerk time course s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ of a rest-to-rest motion, τ ∈ [0, 1]
/// (clamped): s(0) = 0, s(1) = 1, zero velocity and acceleration at both ends.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Scalar minimum_jerk(Scalar tau) noexcept {
  const Scalar t = std::clamp(tau, Scalar(0), Scalar(1));
  return t * t * t * (10 + t * (-15 + 6 * t));
}

namespace detail {
/// x + 2πk for the k that puts it within π of `near`.
template <class Scalar>
Scalar wrap_near(Scalar x, Scalar near) noexcept {
  const Scalar two_pi = Scalar(2 * kPi);
  return x - two_pi * std::round((x - near) / two_pi);
}
}  // namespace detail

/// The arm angles a (upper_arm_rotation's convention) of the arm of `side` whose upper arm points
/// along `upper` and whose forearm points along `forearm` (unit vectors, W), of the two equivalent
/// angle sets the one nearest to `reference` (each angle within π of it). For a straight arm
/// (a3 = 0) the rotation about the limb is taken from `reference`.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
ArmAngles<Scalar> arm_angles_from_directions(Side side, const Vec<Scalar, 3>& upper, const Vec<Scalar, 3>& forearm,
                                             const ArmAngles<Scalar>& reference) noexcept {
  using V3 = Vec<Scalar, 3>;
  const Scalar s = static_cast<Scalar>(side_sign(side));
  const Scalar cos_elbow = std::clamp(upper.dot(forearm), Scalar(-1), Scalar(1));
  const Scalar a3 = std::acos(cos_elbow);
  // R maps −z to the upper arm and (sin a3, 0, −cos a3) to the forearm.
  V3 rx = forearm - cos_elbow * upper;
  if (rx.norm() < Scalar(1e-9)) {
    const Mat<Scalar, 3, 3> R_ref = upper_arm_rotation(side, reference);
    rx = R_ref.col(0) - R_ref.col(0).dot(upper) * upper;
  }
  rx.normalize();
  const V3 rz = -upper;
  Mat<Scalar, 3, 3> R;
  R.col(0) = rx;
  R.col(1) = rz.cross(rx);
  R.col(2) = rz;
  // R = Rx(α) Rz(β) Ry(γ) with α = s a0, β = −s a1, γ = −a2.
  const Scalar beta = std::asin(std::clamp(-R(0, 1), Scalar(-1), Scalar(1)));
  const Scalar gamma = std::atan2(R(0, 2), R(0, 0));
  const Scalar alpha = std::atan2(R(2, 1), R(1, 1));
  auto angles = [&](Scalar al, Scalar be, Scalar ga) {
    return ArmAngles<Scalar>(detail::wrap_near(s * al, reference[0]), detail::wrap_near(-s * be, reference[1]),
                             detail::wrap_near(-ga, reference[2]), a3);
  };
  const Scalar pi = Scalar(kPi);
  const ArmAngles<Scalar> first = angles(alpha, beta, gamma);
  const ArmAngles<Scalar> second = angles(alpha + pi, pi - beta, gamma + pi);
  const Scalar d_first = (first.coeffs() - reference.coeffs()).squaredNorm();
  const Scalar d_second = (second.coeffs() - reference.coeffs()).squaredNorm();
  return d_second < d_first ? second : first;
}

/// One reach (see the file comment): the fist travels `travel` along the target forearm's
/// direction and ends at its target place, in `duration`.
template <class Scalar>
struct ArmReach {
  Side side = Side::Left;
  ArmAngles<Scalar> target = ArmAngles<Scalar>();
  Vec<Scalar, 3> shoulder = Vec<Scalar, 3>::Zero();      ///< W [m]
  Vec<Scalar, 3> elbow_target = Vec<Scalar, 3>::Zero();  ///< W [m]
  Vec<Scalar, 3> fist_target = Vec<Scalar, 3>::Zero();   ///< fist centre, W [m]
  Vec<Scalar, 3> direction = Vec<Scalar, 3>::UnitX();    ///< of the fist's travel (the target forearm's), unit
  /// The target arm's flexion direction: the unit vector, normal to the target upper arm in the
  /// arm's plane, that the forearm turns towards as the elbow flexes (upper_arm_rotation · x).
  Vec<Scalar, 3> flexion = Vec<Scalar, 3>::UnitX();
  Scalar travel = 0;            ///< [m]
  Scalar duration = 0;          ///< [s]
  Scalar upper_arm_length = 0;  ///< shoulder → elbow [m]
  Scalar lower_arm_length = 0;  ///< elbow → fist centre [m]

  /// The fist centre at time t ∈ [0, duration] (clamped), W [m].
  Vec<Scalar, 3> fist_at(Scalar t) const noexcept {
    const Scalar remaining = travel * (1 - minimum_jerk(duration > 0 ? t / duration : Scalar(1)));
    return fist_target - remaining * direction;
  }
};

namespace detail {
/// make_arm_reach without its checks (valid inputs).
template <class Scalar>
ArmReach<Scalar> arm_reach(const HumanModel<Scalar>& model, Side side, const ArmAngles<Scalar>& target, Scalar travel,
                           Scalar duration) noexcept {
  ArmPose<Scalar> pose;
  arm_forward_kinematics(model, pose, side, target, ArmPoseContent::Collision);
  ArmReach<Scalar> r;
  r.side = side;
  r.target = target;
  r.shoulder = pose.shoulder;
  r.elbow_target = pose.elbow;
  r.fist_target = pose.fist;
  r.direction = pose.forearm_direction;
  r.flexion = upper_arm_rotation(side, target).col(0);
  r.travel = travel;
  r.duration = duration;
  r.upper_arm_length = (pose.elbow - pose.shoulder).norm();
  r.lower_arm_length = (pose.fist - pose.elbow).norm();
  return r;
}
}  // namespace detail

/// The reach of the arm of `side` of `model` into configuration `target`: the fist travels
/// `travel` [m] along the target forearm's direction, in `duration` [s].
/// @throws InvalidArgument unless target is finite, travel ≥ 0 and duration > 0, both finite.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
ArmReach<Scalar> make_arm_reach(const HumanModel<Scalar>& model, Side side, const ArmAngles<Scalar>& target,
                                Scalar travel, Scalar duration) {
  TOORAD_CHECK(target.allFinite(), "make_arm_reach: target (", target[0], ", ", target[1], ", ", target[2], ", ",
               target[3], "): must be finite");
  TOORAD_CHECK(std::isfinite(travel) && travel >= 0, "make_arm_reach: travel = ", travel, ": must be finite and >= 0");
  TOORAD_CHECK(std::isfinite(duration) && duration > 0, "make_arm_reach: duration = ", duration,
               ": must be finite and > 0");
  return detail::arm_reach(model, side, target, travel, duration);
}
/// The arm of `reach` at time t [s] (clamped to [0, duration]): its pose (ArmPoseContent::Full)
/// and angles. False — pose and angles unset — when the fist is out of the arm's reach there
/// (farther from the shoulder than the arm is long, or nearer than the folded arm allows) or the
/// elbow's side is undefined (the fist straight along the flexion direction from the shoulder).
/// At t = duration the pose is the target's and the angles are reach.target.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
bool arm_reach_pose(const HumanModel<Scalar>& model, const ArmReach<Scalar>& reach, Scalar t, ArmPose<Scalar>& pose,
                    ArmAngles<Scalar>& angles) noexcept {
  using V3 = Vec<Scalar, 3>;
  if (!(t < reach.duration)) {
    angles = reach.target;
    arm_forward_kinematics(model, pose, reach.side, angles);
    return true;
  }
  const Scalar lu = reach.upper_arm_length, ll = reach.lower_arm_length;
  const V3 to_fist = reach.fist_at(t) - reach.shoulder;
  const Scalar d = to_fist.norm();
  if (!(d <= lu + ll) || !(d >= std::abs(lu - ll)) || !(d > 0)) return false;
  const V3 along = to_fist / d;
  // In the arm's plane, perpendicular to the shoulder–fist line, away from the flexion side: the
  // forearm turns towards `flexion`, so the elbow lies on the other side of that line.
  V3 side_dir = (reach.flexion.dot(along) * along) - reach.flexion;
  const Scalar side_norm = side_dir.norm();
  if (!(side_norm > Scalar(1e-9))) return false;
  side_dir /= side_norm;
  const Scalar cos_shoulder = std::clamp((lu * lu + d * d - ll * ll) / (2 * lu * d), Scalar(-1), Scalar(1));
  const V3 elbow = reach.shoulder + lu * (cos_shoulder * along + std::sqrt(1 - cos_shoulder * cos_shoulder) * side_dir);
  const V3 upper = (elbow - reach.shoulder).normalized();
  const V3 lower = (reach.fist_at(t) - elbow).normalized();
  angles = arm_angles_from_directions(reach.side, upper, lower, reach.target);
  arm_forward_kinematics(model, pose, reach.side, angles);
  return true;
}

}  // namespace toorad
