#pragma once
/// @file
/// Adds a robot to an SvgScene: the PR2 (its coarse collision primitives, posed), or any robot's
/// collision geometry (RobotCollisionModel, posed).

#include <string>
#include <vector>

#include "toorad/robot/pr2_collision.hpp"
#include "toorad/robot/pr2_model.hpp"
#include "toorad/robot/robot_base_pose.hpp"
#include "toorad/robot/robot_collision.hpp"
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

/// Adds every shape of a posed robot (pose_robot_collision), named `prefix` + its link and index:
/// boxes, cylinders and capsules as themselves, a mesh as the outline of its vertices in each view
/// (the convex hull of their projections: exact for the convex collision meshes robots ship).
/// `label` is the callout of the first shape ("" for none).
/// @throws InvalidArgument when a posed shape is not finite.
inline void add_robot_shapes(SvgScene& scene, const RobotCollisionModel& model, const RobotCollisionData& data,
                             const std::string& prefix, const std::string& label = "",
                             const SvgStyle& style = {"#b9c7e8", "#2c3e73", 1.0, 0.55}) {
  for (int k = 0; k < model.size(); ++k) {
    const RobotShape& shape = model.shape(k);
    const Iso3<double> X_WS = data.objects[static_cast<std::size_t>(k)].getTransform();
    const std::string name = prefix + shape.link + "_" + std::to_string(k);
    const std::string callout = k == 0 ? label : "";
    const Vec<double, 3> z = X_WS.linear().col(2), o = X_WS.translation();
    switch (shape.kind) {
      case RobotShape::Kind::Box:
        scene.add_box(OrientedBox<double>{X_WS, 0.5 * shape.size}, name, callout, style);
        break;
      case RobotShape::Kind::Sphere:
        scene.add_capsule(TaperedCapsule<double>{o, o, shape.size.x(), shape.size.x()}, name, callout, style);
        break;
      case RobotShape::Kind::Capsule: {
        const Vec<double, 3> half = 0.5 * shape.size.y() * z;
        scene.add_capsule(TaperedCapsule<double>{o - half, o + half, shape.size.x(), shape.size.x()}, name, callout,
                          style);
        break;
      }
      case RobotShape::Kind::Cylinder:
        scene.add_cylinder(Cylinder<double>{o, z, shape.size.x(), shape.size.y()}, name, callout, style);
        break;
      case RobotShape::Kind::Mesh: {
        std::vector<Vec<double, 3>> points;
        points.reserve(shape.mesh->vertices.size());
        for (const Vec<double, 3>& v : shape.mesh->vertices) points.push_back(X_WS * v);
        scene.add_polygon(points, name, callout, style);
        break;
      }
    }
  }
}

}  // namespace toorad
