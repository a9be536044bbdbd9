#pragma once
/// @file
/// RobotBasePose: where the robot stands and how high its spine is, c_r = (x, y, θ, z); it places
/// base_footprint at X_WB = [Rz(θ) | (x, y, 0)].

#include <cmath>

#include "toorad/core/coordinates.hpp"

namespace toorad {

/// Robot base configuration c_r = (x [m], y [m], θ [rad], z [m]): base_footprint position and
/// heading in W (an SE(2) pose) and torso lift (spine) height. Zero by default. A distinct type:
/// it does not convert to or from an Eigen vector or ArmAngles except through
/// `RobotBasePose(v)` and `coeffs()`.
template <class Scalar>
class RobotBasePose : public Coordinates<Scalar, 4> {
 public:
  RobotBasePose() noexcept = default;
  RobotBasePose(Scalar x, Scalar y, Scalar theta, Scalar spine) noexcept
      : Coordinates<Scalar, 4>(Vec<Scalar, 4>(x, y, theta, spine)) {}
  /// From any 4-vector expression (x, y, θ, z), e.g. an optimizer's candidate.
  template <class Derived>
  explicit RobotBasePose(const Eigen::MatrixBase<Derived>& c) noexcept : Coordinates<Scalar, 4>(c) {}

  Scalar x() const noexcept { return (*this)[0]; }      ///< base_footprint x in W [m]
  Scalar y() const noexcept { return (*this)[1]; }      ///< base_footprint y in W [m]
  Scalar theta() const noexcept { return (*this)[2]; }  ///< heading about W's z [rad]
  Scalar spine() const noexcept { return (*this)[3]; }  ///< torso lift height [m]
};

/// X_WB, the pose of base_footprint in W for base configuration c (the spine is not part of it).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Iso3<Scalar> base_footprint_pose(const RobotBasePose<Scalar>& c) noexcept {
  Iso3<Scalar> X = Iso3<Scalar>::Identity();
  const Scalar cos_t = std::cos(c.theta()), sin_t = std::sin(c.theta());
  X.linear() << cos_t, -sin_t, 0, sin_t, cos_t, 0, 0, 0, 1;
  X.translation() = Vec<Scalar, 3>(c.x(), c.y(), 0);
  return X;
}

}  // namespace toorad
