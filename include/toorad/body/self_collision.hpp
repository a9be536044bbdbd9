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
    return {BodyPart::Pelvis,   BodyPart::Abdomen,       BodyPart::Chest,        BodyPart::Head,
            BodyPart::RightGirdle, BodyPart::RightUpperArm, BodyPart::RightForearm, BodyPart::RightHand,
            BodyPart::LeftThigh, BodyPart::LeftShin,     BodyPart::RightThigh,   BodyPart::RightShin};
  return {BodyPart::Pelvis,   BodyPart::Abdomen,      BodyPart::Chest,       BodyPart::Head,
          BodyPart::LeftGirdle, BodyPart::LeftUpperArm, BodyPart::LeftForearm, BodyPart::LeftHand,
          BodyPart::LeftThigh, BodyPart::LeftShin,     BodyPart::RightThigh,  BodyPart::RightShin};
}

/// Checks the posed arm (upper arm, forearm, hand with fist) against self_collision_obstacles().
/// A pair collides when its capsule distance is below `margin` (0: overlap). Bounding spheres
/// reject far pairs before the capsule test.
/// Allocation: none. Complexity: 36 bounding-sphere tests plus a capsule test per near pair.
template <class Scalar>
SelfCollision<Scalar> check_self_collision(const HumanModel<Scalar>& model, const ArmPose<Scalar>& pose,
                                           Scalar margin = 0) noexcept {
  SelfCollision<Scalar> out;
  const std::array<const TaperedCapsule<Scalar>*, 3> arm = {&pose.upper_arm, &pose.forearm, &pose.hand};
  const auto arm_ids = arm_parts(pose.side);
  auto bound = [](const TaperedCapsule<Scalar>& c, Vec<Scalar, 3>& centre) {
    centre = (c.p0 + c.p1) / 2;
    return (c.p1 - c.p0).norm() / 2 + std::max(c.r0, c.r1);
  };
  for (BodyPart obstacle_id : self_collision_obstacles(pose.side)) {
    const TaperedCapsule<Scalar>& obstacle = model.rest_capsule(obstacle_id);
    Vec<Scalar, 3> oc;
    const Scalar orad = bound(obstacle, oc);
    for (std::size_t k = 0; k < arm.size(); ++k) {
      Vec<Scalar, 3> ac;
      const Scalar arad = bound(*arm[k], ac);
      const Scalar reach = orad + arad + margin;
      if ((oc - ac).squaredNorm() >= reach * reach) continue;
      if (!capsules_within(*arm[k], obstacle, margin)) continue;
      const Scalar depth = margin - capsule_capsule_distance(*arm[k], obstacle);
      if (!out.colliding || depth > out.penetration) {
        out.penetration = depth > 0 ? depth : Scalar(0);
        out.arm_part = arm_ids[k];
        out.obstacle = obstacle_id;
      }
      out.colliding = true;
    }
  }
  return out;
}

}  // namespace toorad
