#pragma once
/// @file
/// The robot in the world: a configuration c_r = (x, y, θ, z) — base position and heading in W and
/// spine (torso lift) height — places base_footprint at X_WB = [Rz(θ) | (x, y, 0)].

#include <cmath>

#include "toorad/core/types.hpp"

namespace toorad {

/// Robot configuration (x [m], y [m], θ [rad], z [m]): base_footprint position and heading in W,
/// torso lift height.
template <class Scalar>
using RobotConfig = Vec<Scalar, 4>;

/// X_WB, the pose of base_footprint in W for configuration c (z is not part of it).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Iso3<Scalar> robot_base_pose(const RobotConfig<Scalar>& c) noexcept {
  Iso3<Scalar> X = Iso3<Scalar>::Identity();
  const Scalar cos_t = std::cos(c[2]), sin_t = std::sin(c[2]);
  X.linear() << cos_t, -sin_t, 0, sin_t, cos_t, 0, 0, 0, 1;
  X.translation() = Vec<Scalar, 3>(c[0], c[1], 0);
  return X;
}

}  // namespace toorad
