#pragma once
/// @file
/// The wheelchair the person sits in, as boxes and cylinders, and its collision check against the
/// dressed arm's forearm and hand (the authors checked neither the upper arm nor the torso).

#include <array>
#include <cmath>
#include <utility>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/self_collision.hpp"
#include "toorad/core/field_bounds.hpp"
#include "toorad/core/types.hpp"
#include "toorad/geometry/box.hpp"
#include "toorad/geometry/capsule_convex_distance.hpp"
#include "toorad/geometry/cylinder.hpp"

namespace toorad {

/// Wheelchair dimensions in W [m] (centres and full sizes; left/right parts mirrored about y = 0).
/// Defaults: the authors' wheelchair model.
template <class Scalar>
struct WheelchairDimensions {
  Vec<Scalar, 3> seat_center_m = Vec<Scalar, 3>(0.10, 0, 0.45);
  Vec<Scalar, 3> seat_size_m = Vec<Scalar, 3>(0.40, 0.46, 0.02);
  Vec<Scalar, 3> backrest_center_m = Vec<Scalar, 3>(-0.13, 0, 0.665);
  Vec<Scalar, 3> backrest_size_m = Vec<Scalar, 3>(0.02, 0.46, 0.44);
  Vec<Scalar, 3> armrest_center_m = Vec<Scalar, 3>(0.10, 0.255, 0.5875);  ///< left one; right at −y
  Vec<Scalar, 3> armrest_size_m = Vec<Scalar, 3>(0.40, 0.05, 0.295);
  Vec<Scalar, 3> caster_center_m = Vec<Scalar, 3>(0.33, 0.26, 0.22);  ///< left front caster block
  Vec<Scalar, 3> caster_size_m = Vec<Scalar, 3>(0.15, 0.06, 0.44);
  Vec<Scalar, 3> wheel_center_m = Vec<Scalar, 3>(-0.10, 0.26, 0.305);  ///< left rear wheel, axis along y
  Scalar wheel_radius_m = Scalar(0.305);
  Scalar wheel_width_m = Scalar(0.06);
};

/// The wheelchair's fields with their file keys and bounds (core/field_bounds.hpp):
/// `visit(key, field, bounds)` for each, in file order; a 3-vector's bounds hold for each entry.
/// `D` is WheelchairDimensions<Scalar> or its const.
template <class D, class Visitor>
void visit_wheelchair_fields(D& d, Visitor&& visit) {
  constexpr FieldBounds kCenter{-3, 3}, kSize{0, 3};
  visit("seat_center_m", d.seat_center_m, kCenter);
  visit("seat_size_m", d.seat_size_m, kSize);
  visit("backrest_center_m", d.backrest_center_m, kCenter);
  visit("backrest_size_m", d.backrest_size_m, kSize);
  visit("armrest_center_m", d.armrest_center_m, kCenter);
  visit("armrest_size_m", d.armrest_size_m, kSize);
  visit("caster_center_m", d.caster_center_m, kCenter);
  visit("caster_size_m", d.caster_size_m, kSize);
  visit("wheel_center_m", d.wheel_center_m, kCenter);
  visit("wheel_radius_m", d.wheel_radius_m, FieldBounds{0, 1.5, true});
  visit("wheel_width_m", d.wheel_width_m, FieldBounds{0, 1, true});
}

/// The wheelchair's parts.
enum class WheelchairPart : int {
  Seat,
  Backrest,
  LeftArmrest,
  RightArmrest,
  LeftCaster,
  RightCaster,
  LeftWheel,
  RightWheel,
  Count
};

/// Snake-case name of a wheelchair part.
constexpr const char* to_string(WheelchairPart part) noexcept {
  constexpr const char* kNames[] = {"seat",        "backrest",     "left_armrest", "right_armrest",
                                    "left_caster", "right_caster", "left_wheel",   "right_wheel"};
  const int i = static_cast<int>(part);
  return i >= 0 && i < static_cast<int>(WheelchairPart::Count) ? kNames[i] : "unknown";
}

/// Immutable wheelchair geometry, built from (validated) dimensions.
template <class Scalar>
class Wheelchair {
 public:
  static constexpr int kBoxCount = 6;

  /// @throws InvalidArgument naming the bad dimension.
  explicit Wheelchair(const WheelchairDimensions<Scalar>& d = WheelchairDimensions<Scalar>{}) : dimensions_(d) {
    const Vec<Scalar, 3> mirror(1, -1, 1);
    boxes_[0] = make_axis_aligned_box(d.seat_center_m, d.seat_size_m, "wheelchair.seat");
    boxes_[1] = make_axis_aligned_box(d.backrest_center_m, d.backrest_size_m, "wheelchair.backrest");
    boxes_[2] = make_axis_aligned_box(d.armrest_center_m, d.armrest_size_m, "wheelchair.armrest");
    boxes_[3] = make_axis_aligned_box(Vec<Scalar, 3>(mirror.cwiseProduct(d.armrest_center_m)), d.armrest_size_m,
                                      "wheelchair.armrest");
    boxes_[4] = make_axis_aligned_box(d.caster_center_m, d.caster_size_m, "wheelchair.caster");
    boxes_[5] = make_axis_aligned_box(Vec<Scalar, 3>(mirror.cwiseProduct(d.caster_center_m)), d.caster_size_m,
                                      "wheelchair.caster");
    wheels_[0] = make_cylinder(d.wheel_center_m, Vec<Scalar, 3>::UnitY().eval(), d.wheel_radius_m, d.wheel_width_m,
                               "wheelchair.wheel");
    wheels_[1] = make_cylinder(Vec<Scalar, 3>(mirror.cwiseProduct(d.wheel_center_m)), Vec<Scalar, 3>::UnitY().eval(),
                               d.wheel_radius_m, d.wheel_width_m, "wheelchair.wheel");
  }

  const WheelchairDimensions<Scalar>& dimensions() const noexcept { return dimensions_; }
  /// Box part i (Seat … RightCaster, in WheelchairPart order).
  const OrientedBox<Scalar>& box(int i) const noexcept { return boxes_[static_cast<std::size_t>(i)]; }
  /// Rear wheel 0 (left) or 1 (right).
  const Cylinder<Scalar>& wheel(int i) const noexcept { return wheels_[static_cast<std::size_t>(i)]; }

 private:
  WheelchairDimensions<Scalar> dimensions_;
  std::array<OrientedBox<Scalar>, kBoxCount> boxes_{};
  std::array<Cylinder<Scalar>, 2> wheels_{};
};

/// Outcome of the arm–wheelchair check.
template <class Scalar>
struct WheelchairCollision {
  bool colliding = false;
  Scalar penetration = 0;               ///< deepest overlap [m], ≥ 0
  BodyPart arm_part = BodyPart::Count;  ///< forearm or hand of the deepest pair
  WheelchairPart chair_part = WheelchairPart::Count;
};

/// Checks the posed arm's forearm and hand (with the fist) against every wheelchair part; a pair
/// collides when closer than `margin`. With ContactDetail::FirstContact it returns at the first
/// colliding pair (penetration 0), deciding each pair with capsule_convex_within (which stops as
/// soon as the pair is decided) instead of measuring its distance.
/// Allocation: none. Complexity: 16 SDF evaluations, plus a capsule–convex search per near part.
template <class Scalar>
WheelchairCollision<Scalar> check_wheelchair_collision(const Wheelchair<Scalar>& chair, const ArmPose<Scalar>& pose,
                                                       Scalar margin = 0,
                                                       ContactDetail detail = ContactDetail::DeepestOverlap) noexcept {
  WheelchairCollision<Scalar> out;
  const auto ids = arm_parts(pose.side);
  const std::array<std::pair<const TaperedCapsule<Scalar>*, BodyPart>, 2> arm = {std::make_pair(&pose.forearm, ids[1]),
                                                                                 std::make_pair(&pose.hand, ids[2])};
  auto consider = [&](Scalar distance, BodyPart arm_part, WheelchairPart part) {
    if (!(distance < margin)) return;
    const Scalar depth = margin - distance;
    if (!out.colliding || depth > out.penetration) {
      out.penetration = depth;
      out.arm_part = arm_part;
      out.chair_part = part;
    }
    out.colliding = true;
  };
  // The capsule lies inside its bounding sphere, so sdf(centre) − radius ≥ margin proves a part
  // clear with one SDF evaluation; only the others run the search.
  auto test = [&](const TaperedCapsule<Scalar>& capsule, const BoundingSphere<Scalar>& bound, BodyPart arm_part,
                  WheelchairPart part, const auto& sdf) {
    if (sdf(bound.center, static_cast<Vec<Scalar, 3>*>(nullptr)) - bound.radius >= margin) return;
    if (detail == ContactDetail::FirstContact) {
      if (capsule_convex_within(capsule, sdf, margin)) {
        out.colliding = true;
        out.arm_part = arm_part;
        out.chair_part = part;
      }
      return;
    }
    consider(capsule_convex_distance(capsule, sdf), arm_part, part);
  };
  for (const auto& [capsule, arm_part] : arm) {
    if (out.colliding && detail == ContactDetail::FirstContact) break;
    const BoundingSphere<Scalar> bound = bounding_sphere(*capsule);
    for (int i = 0; i < Wheelchair<Scalar>::kBoxCount && !(out.colliding && detail == ContactDetail::FirstContact);
         ++i) {
      const OrientedBox<Scalar>& box = chair.box(i);
      test(*capsule, bound, arm_part, static_cast<WheelchairPart>(i),
           [&](const Vec<Scalar, 3>& p, Vec<Scalar, 3>* g) { return box_signed_distance(box, p, g); });
    }
    for (int i = 0; i < 2 && !(out.colliding && detail == ContactDetail::FirstContact); ++i) {
      const Cylinder<Scalar>& wheel = chair.wheel(i);
      test(*capsule, bound, arm_part, static_cast<WheelchairPart>(static_cast<int>(WheelchairPart::LeftWheel) + i),
           [&](const Vec<Scalar, 3>& p, Vec<Scalar, 3>* g) { return cylinder_signed_distance(wheel, p, g); });
    }
  }
  return out;
}

}  // namespace toorad
