#pragma once
/// @file
/// Adds the person (capsule body with posed arms) and the wheelchair to an SvgScene.

#include <string>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/human_model.hpp"
#include "toorad/body/wheelchair.hpp"
#include "toorad/viz/svg.hpp"

namespace toorad {

/// Colours of the person picture.
struct SvgPersonStyle {
  SvgStyle body = {"#f2d0b5", "#8a5a3c", 1.0, 0.9};
  SvgStyle arm = {"#e8a87c", "#7a3e1d", 1.2, 0.9};  ///< the two posed arms
  SvgStyle wheelchair = {"#aab4bf", "#4b5663", 1.0, 0.4};
};

namespace detail {
/// "left_upper_arm" → "left upper arm".
inline std::string svg_label(const char* name) {
  std::string label(name);
  for (char& ch : label)
    if (ch == '_') ch = ' ';
  return label;
}
}  // namespace detail

/// Adds every body part of `model` (data-part = to_string(BodyPart)), the arms as posed in `left`
/// and `right` (from arm_forward_kinematics; a pose's side decides which arm it is), the rest at
/// the rest pose. Every part gets a callout label.
/// @throws InvalidArgument when `left` is not a left-arm pose or `right` not a right-arm pose, or a
///         pose is not finite.
template <class Scalar>
void add_person(SvgScene& scene, const HumanModel<Scalar>& model, const ArmPose<Scalar>& left,
                const ArmPose<Scalar>& right, const SvgPersonStyle& style = {}) {
  TOORAD_CHECK(left.side == Side::Left, "add_person: the `left` pose is a ", to_string(left.side), " arm pose");
  TOORAD_CHECK(right.side == Side::Right, "add_person: the `right` pose is a ", to_string(right.side), " arm pose");
  for (int i = 0; i < kBodyPartCount; ++i) {
    const auto part = static_cast<BodyPart>(i);
    const char* name = to_string(part);
    const TaperedCapsule<Scalar>* capsule = &model.rest_capsule(part);
    bool arm = false;
    for (const ArmPose<Scalar>* pose : {&left, &right}) {
      const auto parts = arm_parts(pose->side);
      const TaperedCapsule<Scalar>* posed[] = {&pose->upper_arm, &pose->forearm, &pose->hand};
      for (std::size_t k = 0; k < parts.size(); ++k)
        if (parts[k] == part) {
          capsule = posed[k];
          arm = true;
        }
    }
    scene.add_capsule(detail::svg_double(*capsule), name, detail::svg_label(name), arm ? style.arm : style.body);
  }
}

/// Adds the person with both arms in configuration `a_left` / `a_right` [rad].
template <class Scalar>
void add_person(SvgScene& scene, const HumanModel<Scalar>& model, const ArmAngles<Scalar>& a_left,
                const ArmAngles<Scalar>& a_right, const SvgPersonStyle& style = {}) {
  ArmPose<Scalar> left, right;
  arm_forward_kinematics(model, left, Side::Left, a_left, ArmPoseContent::Collision);
  arm_forward_kinematics(model, right, Side::Right, a_right, ArmPoseContent::Collision);
  add_person(scene, model, left, right, style);
}

/// Adds the wheelchair's parts (data-part = "wheelchair_" + to_string(WheelchairPart)); the seat,
/// backrest and the left armrest, caster and wheel get callout labels.
template <class Scalar>
void add_wheelchair(SvgScene& scene, const Wheelchair<Scalar>& chair, const SvgPersonStyle& style = {}) {
  for (int i = 0; i < static_cast<int>(WheelchairPart::Count); ++i) {
    const auto part = static_cast<WheelchairPart>(i);
    const std::string name = std::string("wheelchair_") + to_string(part);
    const bool labelled = part == WheelchairPart::Seat || part == WheelchairPart::Backrest ||
                          part == WheelchairPart::LeftArmrest || part == WheelchairPart::LeftCaster ||
                          part == WheelchairPart::LeftWheel;
    const std::string label = labelled ? detail::svg_label(name.c_str()) : std::string();
    if (i < Wheelchair<Scalar>::kBoxCount) {
      scene.add_box(detail::svg_double(chair.box(i)), name, label, style.wheelchair);
    } else {
      scene.add_cylinder(detail::svg_double(chair.wheel(i - Wheelchair<Scalar>::kBoxCount)), name, label,
                         style.wheelchair);
    }
  }
}

}  // namespace toorad
