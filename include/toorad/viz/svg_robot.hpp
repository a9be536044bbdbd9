#pragma once
/// @file
/// Adds the PR2 (its coarse collision primitives, posed) to an SvgScene.

#include <string>

#include "toorad/robot/pr2_collision.hpp"
#include "toorad/robot/pr2_model.hpp"
#include "toorad/robot/robot_base_pose.hpp"
#include "toorad/viz/svg.hpp"

namespace toorad {

/// Adds every collision primitive of `model` at robot configuration c (x, y, θ, spine) and arm
/// joints `arm` (7, rad), named "pr2_" + the primitive's name; the base plinth and the gripper get
/// callout labels.
/// @throws InvalidArgument when c or arm is not finite.
template <class Scalar>
void add_pr2(SvgScene& scene, const Pr2Model<Scalar>& model, const RobotBasePose<Scalar>& c, const Vec<Scalar, 7>& arm,
             const SvgStyle& style = {"#b9c7e8", "#2c3e73", 1.0, 0.55}) {
  TOORAD_CHECK(c.allFinite(), "add_pr2: robot configuration (", c[0], ", ", c[1], ", ", c[2], ", ", c[3],
               ") must be finite");
  TOORAD_CHECK(arm.allFinite(), "add_pr2: arm joints must be finite");
  Vec<Scalar, 8> q;
  q << c[3], arm;
  SerialChainData<Scalar, 8> data;
  forward_kinematics(model.chain(), data, q);
  Pr2Shapes<Scalar> posed;
  pose_pr2_primitives(model, base_footprint_pose(c), data, posed);
  for (int i = 0; i < Pr2Model<Scalar>::kPrimitives; ++i) {
    const std::string name = model.primitives()[static_cast<std::size_t>(i)].name;
    const std::string label = name == "base_plinth" ? "PR2 base" : name == "gripper" ? "PR2 gripper" : "";
    const CollisionShape<Scalar>& s = posed.shapes[static_cast<std::size_t>(i)];
    if (s.kind == CollisionShape<Scalar>::Kind::Box) {
      scene.add_box(detail::svg_double(s.box), "pr2_" + name, label, style);
    } else {
      scene.add_capsule(detail::svg_double(s.capsule), "pr2_" + name, label, style);
    }
  }
}

}  // namespace toorad
