#pragma once
/// @file
/// Collision of the dressed arm with the rest of the person's body.

#include <array>
#include <cstddef>
#include <limits>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/human_model.hpp"
#include "toorad/geometry/capsule.hpp"

namespace toorad {

/// Outcome of a self-collision check.
template <class Scalar>
struct SelfCollision {
  bool colliding = false;
  /// Deepest overlap among colliding pairs [m] (≥ 0; 0 when not colliding): a graded violation.
  Scalar penetration = 0;
  BodyPart arm_part = BodyPart::Count;  ///< the arm part of the deepest pair (Count if none)
  BodyPart obstacle = BodyPart::Count;  ///< the body part it overlaps
};

/// The body parts the dressed arm of `side` is checked against: everything but that arm itself and
/// its own shoulder girdle (the upper arm always touches it), with the other arm hanging at rest.
constexpr std::array<BodyPart, 12> self_collision_obstacles(Side side) noexcept {
  if (side == Side::Left)
    return {BodyPart::Pelvis,      BodyPart::Abdomen,       BodyPart::Chest,        BodyPart::Head,
            BodyPart::RightGirdle, BodyPart::RightUpperArm, BodyPart::RightForearm, BodyPart::RightHand,
            BodyPart::LeftThigh,   BodyPart::LeftShin,      BodyPart::RightThigh,   BodyPart::RightShin};
  return {BodyPart::Pelvis,     BodyPart::Abdomen,      BodyPart::Chest,       BodyPart::Head,
          BodyPart::LeftGirdle, BodyPart::LeftUpperArm, BodyPart::LeftForearm, BodyPart::LeftHand,
          BodyPart::LeftThigh,  BodyPart::LeftShin,     BodyPart::RightThigh,  BodyPart::RightShin};
}

/// How much a collision check reports.
enum class ContactDetail {
  DeepestOverlap,  ///< every pair is examined; penetration, arm_part and obstacle of the deepest
  FirstContact,    ///< stops at the first colliding pair (penetration then stays 0): feasibility only
};

/// Checks the posed arm (upper arm, forearm, hand with fist) against self_collision_obstacles().
/// A pair collides when its capsule distance is below `margin` (0: overlap). Bounding spheres
/// reject far pairs before the capsule test.
/// Allocation: none. Complexity: 36 bounding-sphere tests plus a capsule test per near pair.
template <class Scalar>
SelfCollision<Scalar> check_self_collision(const HumanModel<Scalar>& model, const ArmPose<Scalar>& pose,
                                           Scalar margin = 0,
                                           ContactDetail detail = ContactDetail::DeepestOverlap) noexcept {
  SelfCollision<Scalar> out;
  const std::array<const TaperedCapsule<Scalar>*, 3> arm = {&pose.upper_arm, &pose.forearm, &pose.hand};
  const std::array<BoundingSphere<Scalar>, 3> arm_bounds = {bounding_sphere(pose.upper_arm),
                                                            bounding_sphere(pose.forearm), bounding_sphere(pose.hand)};
  const auto arm_ids = arm_parts(pose.side);
  for (BodyPart obstacle_id : self_collision_obstacles(pose.side)) {
    const TaperedCapsule<Scalar>& obstacle = model.rest_capsule(obstacle_id);
    const BoundingSphere<Scalar>& obstacle_bound = model.rest_bound(obstacle_id);
    for (std::size_t k = 0; k < arm.size(); ++k) {
      if (spheres_apart(arm_bounds[k], obstacle_bound, margin)) continue;
      if (detail == ContactDetail::FirstContact) {
        if (!capsules_within(*arm[k], obstacle, margin)) continue;
        out.colliding = true;
        out.arm_part = arm_ids[k];
        out.obstacle = obstacle_id;
        return out;
      }
      if (capsule_distance_bounds(*arm[k], obstacle).lower >= margin) continue;
      const Scalar depth = margin - capsule_capsule_distance(*arm[k], obstacle);
      if (!(depth > 0)) continue;
      if (!out.colliding || depth > out.penetration) {
        out.penetration = depth;
        out.arm_part = arm_ids[k];
        out.obstacle = obstacle_id;
      }
      out.colliding = true;
    }
  }
  return out;
}

}  // namespace toorad
