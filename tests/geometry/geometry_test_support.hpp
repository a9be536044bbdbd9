#pragma once
// Shared helpers of the geometry tests: random shapes and FCL poses of toorad shapes.
#include <fcl/common/types.h>
#include <Eigen/Geometry>

#include <toorad/core/random.hpp>
#include <toorad/geometry/box.hpp>
#include <toorad/geometry/capsule.hpp>
#include <toorad/geometry/cylinder.hpp>

namespace toorad::test {

/// A point uniform in the cube [−scale, scale]³.
inline Vec<double, 3> random_point(Rng& rng, double scale) {
  return Vec<double, 3>(rng.uniform(-scale, scale), rng.uniform(-scale, scale), rng.uniform(-scale, scale));
}

/// A randomly rotated box centred in [−spread, spread]³ with half sizes in [min_half, 0.3].
inline OrientedBox<double> random_box(Rng& rng, double spread, double min_half = 0.01) {
  OrientedBox<double> box;
  box.X_WB.linear() =
      Eigen::AngleAxisd(rng.uniform(0, M_PI), Vec<double, 3>(rng.normal(), rng.normal(), rng.normal()).normalized())
          .toRotationMatrix();
  box.X_WB.translation() = random_point(rng, spread);
  box.half_size = Vec<double, 3>(rng.uniform(min_half, 0.3), rng.uniform(min_half, 0.3), rng.uniform(min_half, 0.3));
  return box;
}

/// FCL's pose of a shape whose axis is its local z, centred on its origin (capsules, cylinders).
inline fcl::Transform3d fcl_axis_pose(const Vec<double, 3>& center, const Vec<double, 3>& axis) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.translation() = center;
  X.linear() = Eigen::Quaterniond::FromTwoVectors(Vec<double, 3>::UnitZ(), axis).toRotationMatrix();
  return X;
}
inline fcl::Transform3d fcl_pose(const TaperedCapsule<double>& c) {
  return fcl_axis_pose(0.5 * (c.p0 + c.p1), c.p1 - c.p0);
}
inline fcl::Transform3d fcl_pose(const Cylinder<double>& c) { return fcl_axis_pose(c.center, c.axis); }

}  // namespace toorad::test
