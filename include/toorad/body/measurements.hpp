#pragma once
/// @file
/// Body measurements of a seated person: what a personalized TOORAD model is built from. Lengths
/// in metres. Defaults are the authors' 50th-percentile male model (Kapusta et al. 2019, their
/// fullbody_50percentile_capsule model), except where a field says "estimate".

#include "toorad/core/field_bounds.hpp"

namespace toorad {

/// One arm. Segments are tapered capsules from the proximal joint to the distal one.
template <class Scalar>
struct ArmMeasurements {
  Scalar upper_arm_length_m = Scalar(0.279);           ///< shoulder joint → elbow
  Scalar forearm_length_m = Scalar(0.257);             ///< elbow → wrist
  Scalar hand_length_m = Scalar(0.074);                ///< wrist → fist centre
  Scalar upper_arm_proximal_radius_m = Scalar(0.053);  ///< at the shoulder joint
  Scalar upper_arm_distal_radius_m = Scalar(0.033);    ///< at the elbow
  Scalar forearm_proximal_radius_m = Scalar(0.033);    ///< at the elbow
  Scalar forearm_distal_radius_m = Scalar(0.0215);     ///< at the wrist
  Scalar hand_proximal_radius_m = Scalar(0.0215);      ///< at the wrist
  Scalar fist_radius_m = Scalar(0.042);                ///< fist sphere, also the hand capsule's distal radius
};

/// The arm's fields with their file keys and bounds (core/field_bounds.hpp): `visit(key, field, bounds)` for each, in
/// file order. `M` is ArmMeasurements<Scalar> or its const.
template <class M, class Visitor>
void visit_arm_fields(M& a, Visitor&& visit) {
  visit("upper_arm_length_m", a.upper_arm_length_m, FieldBounds{0, 2, true});
  visit("forearm_length_m", a.forearm_length_m, FieldBounds{0, 2, true});
  visit("hand_length_m", a.hand_length_m, FieldBounds{0, 2, true});
  visit("upper_arm_proximal_radius_m", a.upper_arm_proximal_radius_m, FieldBounds{0, 0.499, true});
  visit("upper_arm_distal_radius_m", a.upper_arm_distal_radius_m, FieldBounds{0, 0.499, true});
  visit("forearm_proximal_radius_m", a.forearm_proximal_radius_m, FieldBounds{0, 0.499, true});
  visit("forearm_distal_radius_m", a.forearm_distal_radius_m, FieldBounds{0, 0.499, true});
  visit("hand_proximal_radius_m", a.hand_proximal_radius_m, FieldBounds{0, 0.499, true});
  visit("fist_radius_m", a.fist_radius_m, FieldBounds{0, 0.499, true});
}

/// The whole seated person. World frame W (docs/conventions.md): origin on the floor at the wheelchair
/// reference point, +x the way the person faces, +y the person's left, +z up.
template <class Scalar>
struct BodyMeasurements {
  Scalar shoulder_half_width_m = Scalar(0.179);    ///< midline → each shoulder joint centre
  Scalar shoulder_height_m = Scalar(0.95);         ///< seated shoulder joint height above the floor
  Scalar shoulder_forward_m = Scalar(0.0);         ///< x of the shoulder joints in W
  Scalar shoulder_above_pelvis_m = Scalar(0.361);  ///< shoulder joint above the pelvis origin
  // Torso: a chain of tapered capsules up the midline (heights above the pelvis origin).
  Scalar pelvis_radius_m = Scalar(0.1335);   ///< bottom of the pelvis capsule (at the pelvis origin)
  Scalar waist_height_m = Scalar(0.25556);   ///< pelvis → abdomen joint
  Scalar waist_forward_m = Scalar(0.01278);  ///< forward offset of the abdomen joint
  Scalar waist_radius_m = Scalar(0.127);
  Scalar chest_height_m = Scalar(0.414);  ///< abdomen → chest joint (also the shoulder girdles' root)
  Scalar chest_radius_m = Scalar(0.07667);
  Scalar neck_height_m = Scalar(0.544);
  Scalar neck_radius_m = Scalar(0.0585);
  Scalar head_top_height_m = Scalar(0.6515);  ///< centre of the head's top sphere
  Scalar head_radius_m = Scalar(0.0775);
  // Legs, seated: thighs forward and horizontal, shins down tilted back by 10° (hip 90°, knee
  // −100°). The hip offset is an estimate (the thighs inside the pelvis width); the authors' value
  // is not in the reference.
  Scalar hip_half_width_m = Scalar(0.045);  ///< estimate
  Scalar thigh_length_m = Scalar(0.434);
  Scalar thigh_proximal_radius_m = Scalar(0.089);
  Scalar thigh_distal_radius_m = Scalar(0.053);
  Scalar shin_length_m = Scalar(0.422);
  Scalar shin_distal_radius_m = Scalar(0.048);
  ArmMeasurements<Scalar> left;   ///< the person's left arm (+y side)
  ArmMeasurements<Scalar> right;  ///< the person's right arm (−y side)
};

/// The body's own fields (not the arms) with their file keys and bounds (core/field_bounds.hpp): `visit(key, field,
/// bounds)` for each, in file order. `M` is BodyMeasurements<Scalar> or its const.
template <class M, class Visitor>
void visit_body_fields(M& m, Visitor&& visit) {
  visit("shoulder_half_width_m", m.shoulder_half_width_m, FieldBounds{0, 1, true});
  visit("shoulder_height_m", m.shoulder_height_m, FieldBounds{0, 3, true});
  visit("shoulder_forward_m", m.shoulder_forward_m, FieldBounds{-2, 2});
  visit("shoulder_above_pelvis_m", m.shoulder_above_pelvis_m, FieldBounds{0, 2, true});
  visit("pelvis_radius_m", m.pelvis_radius_m, FieldBounds{0, 0.5, true});
  visit("waist_height_m", m.waist_height_m, FieldBounds{0, 2, true});
  visit("waist_forward_m", m.waist_forward_m, FieldBounds{-0.5, 0.5});
  visit("waist_radius_m", m.waist_radius_m, FieldBounds{0, 0.5, true});
  visit("chest_height_m", m.chest_height_m, FieldBounds{0, 2, true});
  visit("chest_radius_m", m.chest_radius_m, FieldBounds{0, 0.5, true});
  visit("neck_height_m", m.neck_height_m, FieldBounds{0, 2, true});
  visit("neck_radius_m", m.neck_radius_m, FieldBounds{0, 0.5, true});
  visit("head_top_height_m", m.head_top_height_m, FieldBounds{0, 2, true});
  visit("head_radius_m", m.head_radius_m, FieldBounds{0, 0.5, true});
  visit("hip_half_width_m", m.hip_half_width_m, FieldBounds{0, 1, true});
  visit("thigh_length_m", m.thigh_length_m, FieldBounds{0, 2, true});
  visit("thigh_proximal_radius_m", m.thigh_proximal_radius_m, FieldBounds{0, 0.5, true});
  visit("thigh_distal_radius_m", m.thigh_distal_radius_m, FieldBounds{0, 0.5, true});
  visit("shin_length_m", m.shin_length_m, FieldBounds{0, 2, true});
  visit("shin_distal_radius_m", m.shin_distal_radius_m, FieldBounds{0, 0.5, true});
}

}  // namespace toorad
