#pragma once
/// @file
/// toorad's collision shapes as FCL objects, for tests against geometry that only FCL handles
/// (a robot's meshes): a capsule, a box, a cylinder. FCL has no tapered capsule: a tapered one
/// becomes the capsule of its larger radius, which encloses it (conservative: it may report a
/// contact the exact shapes do not have, never miss one).

#include <algorithm>
#include <memory>
#include <vector>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>
#include <Eigen/Geometry>

#include "toorad/core/types.hpp"
#include "toorad/geometry/axis_frame.hpp"
#include "toorad/geometry/collision_world.hpp"

namespace toorad {

namespace detail {
/// The frame FCL's geometry of `shape` sits in (FCL's capsules and cylinders lie along their z).
inline Iso3<double> fcl_shape_pose(const CollisionShape<double>& shape) noexcept {
  Iso3<double> X = Iso3<double>::Identity();
  switch (shape.kind) {
    case CollisionShape<double>::Kind::Capsule: {
      const TaperedCapsule<double>& c = shape.capsule;
      const Vec<double, 3> axis = c.p1 - c.p0;
      X.translation() = 0.5 * (c.p0 + c.p1);
      X.linear() = rotation_z_to(axis);
      break;
    }
    case CollisionShape<double>::Kind::Box:
      X = shape.box.X_WB;
      break;
    case CollisionShape<double>::Kind::Cylinder:
      X.translation() = shape.cylinder.center;
      X.linear() = rotation_z_to(shape.cylinder.axis);
      break;
  }
  return X;
}
}  // namespace detail

/// The FCL object of a shape (its AABB computed), in the shape's own frame of reference (W).
/// Allocation: the FCL geometry. Complexity: O(1).
inline fcl::CollisionObjectd fcl_object(const CollisionShape<double>& shape) {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  switch (shape.kind) {
    case CollisionShape<double>::Kind::Capsule: {
      const TaperedCapsule<double>& c = shape.capsule;
      const double radius = std::max(c.r0, c.r1), length = (c.p1 - c.p0).norm();
      if (length > 0) geometry = std::make_shared<fcl::Capsuled>(radius, length);
      else geometry = std::make_shared<fcl::Sphered>(radius);
      break;
    }
    case CollisionShape<double>::Kind::Box:
      geometry = std::make_shared<fcl::Boxd>(2 * shape.box.half_size.x(), 2 * shape.box.half_size.y(),
                                             2 * shape.box.half_size.z());
      break;
    case CollisionShape<double>::Kind::Cylinder:
      geometry = std::make_shared<fcl::Cylinderd>(shape.cylinder.radius, shape.cylinder.length);
      break;
  }
  fcl::CollisionObjectd object(geometry, detail::fcl_shape_pose(shape));
  object.computeAABB();
  return object;
}

/// Every shape of a collision world as FCL objects, in the world's order.
/// Allocation: the objects. Complexity: O(world size).
inline std::vector<fcl::CollisionObjectd> fcl_objects(const CollisionWorld<double>& world) {
  std::vector<fcl::CollisionObjectd> out;
  out.reserve(static_cast<std::size_t>(world.size()));
  for (int i = 0; i < world.size(); ++i) out.push_back(fcl_object(world.shape(i)));
  return out;
}

/// Moves each of `objects` (made by fcl_objects from a world of the same shapes) to where its shape
/// of `world` is now, e.g. after a dressing scene posed an arm: the shapes may move, not change
/// kind or size.
/// Allocation: none. Complexity: O(world size).
inline void update_fcl_objects(const CollisionWorld<double>& world,
                               std::vector<fcl::CollisionObjectd>& objects) noexcept {
  const std::size_t n = std::min(objects.size(), static_cast<std::size_t>(world.size()));
  for (std::size_t i = 0; i < n; ++i) {
    objects[i].setTransform(detail::fcl_shape_pose(world.shape(static_cast<int>(i))));
    objects[i].computeAABB();
  }
}

}  // namespace toorad
