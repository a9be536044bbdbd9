#pragma once
/// @file
/// The capsule model of a seated person, built (and validated) from BodyMeasurements.

#include <array>
#include <cmath>
#include <optional>
#include <string_view>
#include <utility>

#include "toorad/body/measurements.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/types.hpp"
#include "toorad/geometry/capsule.hpp"

namespace toorad {

/// Which arm: the person's left (+y) or right (−y).
enum class Side { Left, Right };

/// "left" / "right".
constexpr const char* to_string(Side side) noexcept { return side == Side::Left ? "left" : "right"; }

/// The side named "left" or "right"; nullopt for any other text.
constexpr std::optional<Side> parse_side(std::string_view name) noexcept {
  if (name == "left") return Side::Left;
  if (name == "right") return Side::Right;
  return std::nullopt;
}

/// +1 for the left side, −1 for the right (the sign of the side's y in W).
constexpr int side_sign(Side side) noexcept { return side == Side::Left ? 1 : -1; }

/// The model's body parts (tapered capsules). The fist sphere is the distal end of the hand capsule.
enum class BodyPart : int {
  Pelvis,
  Abdomen,
  Chest,
  Head,
  LeftGirdle,
  RightGirdle,  ///< chest root → shoulder joint
  LeftUpperArm,
  LeftForearm,
  LeftHand,
  RightUpperArm,
  RightForearm,
  RightHand,
  LeftThigh,
  LeftShin,
  RightThigh,
  RightShin,
  Count
};

/// Number of body parts.
inline constexpr int kBodyPartCount = static_cast<int>(BodyPart::Count);

/// Snake-case name of a body part ("left_upper_arm", …).
constexpr const char* to_string(BodyPart part) noexcept {
  constexpr const char* kNames[] = {"pelvis",      "abdomen",         "chest",          "head",
                                    "left_girdle", "right_girdle",    "left_upper_arm", "left_forearm",
                                    "left_hand",   "right_upper_arm", "right_forearm",  "right_hand",
                                    "left_thigh",  "left_shin",       "right_thigh",    "right_shin"};
  const int i = static_cast<int>(part);
  return i >= 0 && i < kBodyPartCount ? kNames[i] : "unknown";
}

/// The upper arm, forearm and hand of a side.
constexpr std::array<BodyPart, 3> arm_parts(Side side) noexcept {
  return side == Side::Left
             ? std::array<BodyPart, 3>{BodyPart::LeftUpperArm, BodyPart::LeftForearm, BodyPart::LeftHand}
             : std::array<BodyPart, 3>{BodyPart::RightUpperArm, BodyPart::RightForearm, BodyPart::RightHand};
}

/// Immutable capsule model of a seated person in W (docs/conventions.md), built from measurements.
///
/// The rest pose has both arms hanging along −z (arm configuration a = 0). Torso capsules follow
/// the midline up from the pelvis origin (shoulder_above_pelvis_m below the shoulder joints); the
/// legs are seated (thighs horizontal and forward, shins down, tilted 10° back).
template <class Scalar>
class HumanModel {
 public:
  using Vec3 = Vec<Scalar, 3>;
  using Capsule = TaperedCapsule<Scalar>;

  /// @throws InvalidArgument naming the first invalid measurement (every length finite and > 0 —
  ///         shoulder_forward_m may be any finite value —, every radius finite and > 0 and smaller
  ///         than 0.5 m, each arm segment longer than its proximal radius, the shoulder at least its
  ///         height above the pelvis above the floor, and the torso heights increasing).
  explicit HumanModel(const BodyMeasurements<Scalar>& m = BodyMeasurements<Scalar>{}) : m_(m) {
    validate(m);
    const Scalar w = m.shoulder_half_width_m;
    const Vec3 pelvis(m.shoulder_forward_m, 0, m.shoulder_height_m - m.shoulder_above_pelvis_m);
    shoulder_[0] = Vec3(m.shoulder_forward_m, w, m.shoulder_height_m);
    shoulder_[1] = Vec3(m.shoulder_forward_m, -w, m.shoulder_height_m);
    const Vec3 waist = pelvis + Vec3(m.waist_forward_m, 0, m.waist_height_m);
    const Vec3 chest = pelvis + Vec3(0, 0, m.chest_height_m);
    const Vec3 neck = pelvis + Vec3(0, 0, m.neck_height_m);
    const Vec3 head = pelvis + Vec3(0, 0, m.head_top_height_m);
    set(BodyPart::Pelvis, pelvis, waist, m.pelvis_radius_m, m.waist_radius_m);
    set(BodyPart::Abdomen, waist, chest, m.waist_radius_m, m.chest_radius_m);
    set(BodyPart::Chest, chest, neck, m.chest_radius_m, m.neck_radius_m);
    set(BodyPart::Head, neck, head, m.neck_radius_m, m.head_radius_m);
    set(BodyPart::LeftGirdle, chest, shoulder_[0], m.chest_radius_m, m.left.upper_arm_proximal_radius_m);
    set(BodyPart::RightGirdle, chest, shoulder_[1], m.chest_radius_m, m.right.upper_arm_proximal_radius_m);
    for (Side side : {Side::Left, Side::Right}) {
      const ArmMeasurements<Scalar>& a = arm(side);
      const auto parts = arm_parts(side);
      const Vec3 s = shoulder(side);
      const Vec3 elbow = s - Vec3(0, 0, a.upper_arm_length_m);
      const Vec3 wrist = elbow - Vec3(0, 0, a.forearm_length_m);
      const Vec3 fist = wrist - Vec3(0, 0, a.hand_length_m);
      set(parts[0], s, elbow, a.upper_arm_proximal_radius_m, a.upper_arm_distal_radius_m);
      set(parts[1], elbow, wrist, a.forearm_proximal_radius_m, a.forearm_distal_radius_m);
      set(parts[2], wrist, fist, a.hand_proximal_radius_m, a.fist_radius_m);
      const Vec3 hip = pelvis + Vec3(0, side_sign(side) * m.hip_half_width_m, 0);
      const Vec3 knee = hip + Vec3(m.thigh_length_m, 0, 0);
      const Scalar tilt = Scalar(10.0 * kPi / 180.0);
      const Vec3 ankle = knee + m.shin_length_m * Vec3(-std::sin(tilt), 0, -std::cos(tilt));
      set(side == Side::Left ? BodyPart::LeftThigh : BodyPart::RightThigh, hip, knee, m.thigh_proximal_radius_m,
          m.thigh_distal_radius_m);
      set(side == Side::Left ? BodyPart::LeftShin : BodyPart::RightShin, knee, ankle, m.thigh_distal_radius_m,
          m.shin_distal_radius_m);
    }
    for (int i = 0; i < kBodyPartCount; ++i)
      bounds_[static_cast<std::size_t>(i)] = bounding_sphere(capsules_[static_cast<std::size_t>(i)]);
    for (Side side : {Side::Left, Side::Right}) {
      const ArmMeasurements<Scalar>& a = arm(side);
      const Scalar ua = a.upper_arm_length_m, fa = a.forearm_length_m, h = a.hand_length_m;
      // |τ| of the arm held straight and horizontal (the largest any pose can reach).
      straight_torque_[index(side)] =
          kGravity * (kUpperArmMass * ua / 2 + kForearmMass * (ua + fa / 2) + kHandMass * (ua + fa + h));
    }
  }

  /// Standard gravity used for the torque cost [m/s²] (the authors' 9.8).
  static constexpr Scalar kGravity = Scalar(9.8);
  /// Segment masses [kg] (NASA MSIS, average male, as the authors used).
  static constexpr Scalar kUpperArmMass = Scalar(2.5);
  static constexpr Scalar kForearmMass = Scalar(1.45);
  static constexpr Scalar kHandMass = Scalar(0.53);

  /// The measurements the model was built from.
  const BodyMeasurements<Scalar>& measurements() const noexcept { return m_; }
  /// Measurements of one arm.
  const ArmMeasurements<Scalar>& arm(Side side) const noexcept { return side == Side::Left ? m_.left : m_.right; }
  /// Shoulder joint centre of a side in W.
  const Vec3& shoulder(Side side) const noexcept { return shoulder_[index(side)]; }
  /// A body part in the rest pose (arms hanging), in W.
  const Capsule& rest_capsule(BodyPart part) const noexcept { return capsules_[static_cast<std::size_t>(part)]; }
  /// Bounding sphere (centre, radius) of a rest-pose body part.
  const BoundingSphere<Scalar>& rest_bound(BodyPart part) const noexcept {
    return bounds_[static_cast<std::size_t>(part)];
  }
  /// |τ| at the shoulder for the straight horizontal arm of a side [N·m], the normalizer of C_t.
  Scalar straight_arm_torque(Side side) const noexcept { return straight_torque_[index(side)]; }

 private:
  static constexpr std::size_t index(Side side) noexcept { return side == Side::Left ? 0 : 1; }

  void set(BodyPart part, const Vec3& p0, const Vec3& p1, Scalar r0, Scalar r1) {
    capsules_[static_cast<std::size_t>(part)] = make_tapered_capsule(p0, p1, r0, r1, to_string(part));
  }

  static void check_positive(Scalar value, const char* name, Scalar max = Scalar(10)) {
    TOORAD_CHECK(std::isfinite(value) && value > 0 && value <= max, "BodyMeasurements.", name, " = ", value,
                 ": must be finite, > 0 and <= ", max);
  }

  static void validate_arm(const ArmMeasurements<Scalar>& a, const char* side) {
    const std::pair<Scalar, const char*> lengths[] = {{a.upper_arm_length_m, "upper_arm_length_m"},
                                                      {a.forearm_length_m, "forearm_length_m"},
                                                      {a.hand_length_m, "hand_length_m"}};
    const std::pair<Scalar, const char*> radii[] = {{a.upper_arm_proximal_radius_m, "upper_arm_proximal_radius_m"},
                                                    {a.upper_arm_distal_radius_m, "upper_arm_distal_radius_m"},
                                                    {a.forearm_proximal_radius_m, "forearm_proximal_radius_m"},
                                                    {a.forearm_distal_radius_m, "forearm_distal_radius_m"},
                                                    {a.hand_proximal_radius_m, "hand_proximal_radius_m"},
                                                    {a.fist_radius_m, "fist_radius_m"}};
    for (const auto& [value, name] : lengths)
      TOORAD_CHECK(std::isfinite(value) && value > 0 && value <= 2, "BodyMeasurements.", side, ".", name, " = ", value,
                   ": must be finite, > 0 and <= 2");
    for (const auto& [value, name] : radii)
      TOORAD_CHECK(std::isfinite(value) && value > 0 && value < Scalar(0.5), "BodyMeasurements.", side, ".", name,
                   " = ", value, ": must be finite, > 0 and < 0.5");
    TOORAD_CHECK(a.upper_arm_length_m > a.upper_arm_proximal_radius_m, "BodyMeasurements.", side,
                 ".upper_arm_length_m = ", a.upper_arm_length_m,
                 ": must exceed upper_arm_proximal_radius_m = ", a.upper_arm_proximal_radius_m);
    TOORAD_CHECK(a.forearm_length_m > a.forearm_proximal_radius_m, "BodyMeasurements.", side,
                 ".forearm_length_m = ", a.forearm_length_m,
                 ": must exceed forearm_proximal_radius_m = ", a.forearm_proximal_radius_m);
  }

  static void validate(const BodyMeasurements<Scalar>& m) {
    check_positive(m.shoulder_half_width_m, "shoulder_half_width_m", 1);
    check_positive(m.shoulder_height_m, "shoulder_height_m", 3);
    TOORAD_CHECK(std::isfinite(m.shoulder_forward_m) && std::abs(m.shoulder_forward_m) <= 2,
                 "BodyMeasurements.shoulder_forward_m = ", m.shoulder_forward_m, ": must be finite and within ±2");
    check_positive(m.shoulder_above_pelvis_m, "shoulder_above_pelvis_m", 2);
    TOORAD_CHECK(m.shoulder_height_m > m.shoulder_above_pelvis_m,
                 "BodyMeasurements.shoulder_height_m = ", m.shoulder_height_m,
                 ": must exceed shoulder_above_pelvis_m = ", m.shoulder_above_pelvis_m,
                 " (the pelvis would be below the floor)");
    const std::pair<Scalar, const char*> radii[] = {{m.pelvis_radius_m, "pelvis_radius_m"},
                                                    {m.waist_radius_m, "waist_radius_m"},
                                                    {m.chest_radius_m, "chest_radius_m"},
                                                    {m.neck_radius_m, "neck_radius_m"},
                                                    {m.head_radius_m, "head_radius_m"},
                                                    {m.thigh_proximal_radius_m, "thigh_proximal_radius_m"},
                                                    {m.thigh_distal_radius_m, "thigh_distal_radius_m"},
                                                    {m.shin_distal_radius_m, "shin_distal_radius_m"}};
    for (const auto& [value, name] : radii) check_positive(value, name, Scalar(0.5));
    check_positive(m.waist_height_m, "waist_height_m", 2);
    TOORAD_CHECK(std::isfinite(m.waist_forward_m) && std::abs(m.waist_forward_m) <= Scalar(0.5),
                 "BodyMeasurements.waist_forward_m = ", m.waist_forward_m, ": must be finite and within ±0.5");
    TOORAD_CHECK(std::isfinite(m.chest_height_m) && m.chest_height_m > m.waist_height_m,
                 "BodyMeasurements.chest_height_m = ", m.chest_height_m,
                 ": must exceed waist_height_m = ", m.waist_height_m);
    TOORAD_CHECK(std::isfinite(m.neck_height_m) && m.neck_height_m > m.chest_height_m,
                 "BodyMeasurements.neck_height_m = ", m.neck_height_m,
                 ": must exceed chest_height_m = ", m.chest_height_m);
    TOORAD_CHECK(std::isfinite(m.head_top_height_m) && m.head_top_height_m > m.neck_height_m,
                 "BodyMeasurements.head_top_height_m = ", m.head_top_height_m,
                 ": must exceed neck_height_m = ", m.neck_height_m);
    check_positive(m.hip_half_width_m, "hip_half_width_m", 1);
    check_positive(m.thigh_length_m, "thigh_length_m", 2);
    check_positive(m.shin_length_m, "shin_length_m", 2);
    validate_arm(m.left, "left");
    validate_arm(m.right, "right");
  }

  BodyMeasurements<Scalar> m_;
  std::array<Vec3, 2> shoulder_{};
  std::array<Capsule, kBodyPartCount> capsules_{};
  std::array<BoundingSphere<Scalar>, kBodyPartCount> bounds_{};
  std::array<Scalar, 2> straight_torque_{};
};

}  // namespace toorad
