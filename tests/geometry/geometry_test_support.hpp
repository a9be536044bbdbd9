#pragma once
// Shared helpers of the geometry tests: random shapes and FCL poses of toorad shapes.
#include <fcl/common/types.h>
#include <Eigen/Geometry>

#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/geometry/axis_frame.hpp>
#include <toorad/geometry/box.hpp>
#include <toorad/geometry/capsule.hpp>
#include <toorad/geometry/cylinder.hpp>

namespace toorad::test {

/// A point uniform in the cube [−scale, scale]³.
inline Vec<double, 3> random_point(Rng& rng, double scale) {
  return Vec<double, 3>{rng.uniform(-scale, scale), rng.uniform(-scale, scale), rng.uniform(-scale, scale)};
}

/// A randomly rotated box centred in [−spread, spread]³ with half sizes in [min_half, 0.3].
inline OrientedBox<double> random_box(Rng& rng, double spread, double min_half = 0.01) {
  OrientedBox<double> box;
  box.X_WB.linear() = Eigen::AngleAxisd{rng.uniform(0, toorad::kPi),
                                        Vec<double, 3>{rng.normal(), rng.normal(), rng.normal()}.normalized()}
                          .toRotationMatrix();
  box.X_WB.translation() = random_point(rng, spread);
  box.half_size = Vec<double, 3>{rng.uniform(min_half, 0.3), rng.uniform(min_half, 0.3), rng.uniform(min_half, 0.3)};
  return box;
}

/// A cylinder centred in [−spread, spread]³ with its axis direction from [−1, 1]³, a radius in
/// [r_min, r_max] and a length in [length_min, length_max]. One statement per draw, so the shape is
/// the same whatever order a compiler evaluates a call's arguments in.
inline Cylinder<double> random_cylinder(Rng& rng, double spread, double r_min, double r_max, double length_min,
                                        double length_max) {
  const Vec<double, 3> center = random_point(rng, spread);
  const Vec<double, 3> axis = random_point(rng, 1.0);
  const double radius = rng.uniform(r_min, r_max);
  const double length = rng.uniform(length_min, length_max);
  return make_cylinder(center, axis, radius, length);
}

/// FCL's pose of a shape whose axis is its local z, centred on its origin (capsules, cylinders).
inline fcl::Transform3d fcl_axis_pose(const Vec<double, 3>& center, const Vec<double, 3>& axis) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.translation() = center;
  X.linear() = rotation_z_to(axis);
  return X;
}
inline fcl::Transform3d fcl_pose(const TaperedCapsule<double>& c) {
  return fcl_axis_pose(0.5 * (c.p0 + c.p1), c.p1 - c.p0);
}
inline fcl::Transform3d fcl_pose(const Cylinder<double>& c) { return fcl_axis_pose(c.center, c.axis); }

}  // namespace toorad::test
