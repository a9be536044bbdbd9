#pragma once
/// @file
/// The obstacles the robot works among while dressing one arm: the person (every body part, the
/// dressed arm as posed, the other arm at rest) and the wheelchair; the gown's proxy box is tested
/// against the wheelchair only (robot_reach_score.hpp).

#include <optional>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/human_model.hpp"
#include "toorad/body/wheelchair.hpp"
#include "toorad/dressing/robot_reach_score.hpp"
#include "toorad/geometry/collision_world.hpp"

namespace toorad {

/// The collision worlds of a dressing scene. Built once (allocates); pose_arm() moves the dressed
/// arm without allocating. Copy it for each thread that poses arms concurrently.
template <class Scalar>
class DressingScene {
 public:
  explicit DressingScene(const HumanModel<Scalar>& human, const std::optional<Wheelchair<Scalar>>& wheelchair) {
    for (int i = 0; i < kBodyPartCount; ++i) {
      const auto part = static_cast<BodyPart>(i);
      obstacles_.add(CollisionShape<Scalar>::of(human.rest_capsule(part)), to_string(part));
    }
    if (wheelchair) {
      for (int i = 0; i < Wheelchair<Scalar>::kBoxCount; ++i) {
        obstacles_.add(CollisionShape<Scalar>::of(wheelchair->box(i)), "wheelchair box");
        gown_obstacles_.add(CollisionShape<Scalar>::of(wheelchair->box(i)), "wheelchair box");
      }
      for (int i = 0; i < 2; ++i) {
        obstacles_.add(CollisionShape<Scalar>::of(wheelchair->wheel(i)), "wheelchair wheel");
        gown_obstacles_.add(CollisionShape<Scalar>::of(wheelchair->wheel(i)), "wheelchair wheel");
      }
    }
  }

  /// Puts one arm's three capsules (upper arm, forearm, hand) where `pose` has them.
  /// Allocation: none. Complexity: O(1).
  void pose_arm(const ArmPose<Scalar>& pose) noexcept {
    const auto parts = arm_parts(pose.side);
    const TaperedCapsule<Scalar>* capsules[3] = {&pose.upper_arm, &pose.forearm, &pose.hand};
    for (int k = 0; k < 3; ++k)
      obstacles_.set(static_cast<int>(parts[static_cast<std::size_t>(k)]), CollisionShape<Scalar>::of(*capsules[k]));
  }

  const CollisionWorld<Scalar>& obstacles() const noexcept { return obstacles_; }
  const CollisionWorld<Scalar>& gown_obstacles() const noexcept { return gown_obstacles_; }
  /// The robot score's view (pointers into this scene).
  RobotEnvironment<Scalar> environment() const noexcept {
    return RobotEnvironment<Scalar>{&obstacles_, gown_obstacles_.size() > 0 ? &gown_obstacles_ : nullptr};
  }

 private:
  CollisionWorld<Scalar> obstacles_;
  CollisionWorld<Scalar> gown_obstacles_;
};

}  // namespace toorad
