#pragma once
/// @file
/// ArmAngles: how the person holds one arm, the planner's 4-DoF arm configuration.

#include "toorad/core/coordinates.hpp"

namespace toorad {

/// Arm configuration a = (a0, a1, a2, a3) [rad]: a0 abduction, a1 rotation about the vertical after
/// abduction (toward the midline), a2 forward flexion, a3 elbow flexion. Upper-arm roll, wrist and
/// hand are held at 0. The same a gives mirror-image poses of the two arms (docs/conventions.md).
/// Zero by default (the arm hanging straight down). A distinct type: it does not convert to or
/// from an Eigen vector or a RobotBasePose except through `ArmAngles(v)` and `coeffs()`.
template <class Scalar>
class ArmAngles : public Coordinates<Scalar, 4> {
 public:
  ArmAngles() noexcept = default;
  ArmAngles(Scalar a0, Scalar a1, Scalar a2, Scalar a3) noexcept
      : Coordinates<Scalar, 4>(Vec<Scalar, 4>(a0, a1, a2, a3)) {}
  /// From any 4-vector expression (an optimizer's candidate, a row of a dataset) [rad].
  template <class Derived>
  explicit ArmAngles(const Eigen::MatrixBase<Derived>& a) noexcept : Coordinates<Scalar, 4>(a) {}
};

}  // namespace toorad
