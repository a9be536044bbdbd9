#pragma once
/// @file
/// The rotation that turns +z onto a given axis: the frame of a shape that lies along its z (FCL's
/// capsules and cylinders, a URDF cylinder), in closed form.

#include <cmath>

#include "toorad/core/types.hpp"

namespace toorad {

/// R with R·ẑ = axis/|axis|: the smallest rotation (about ẑ × axis) when axis has z ≥ 0, else a
/// half-turn about x followed by the smallest rotation onto the mirrored axis, so that 1 + z never
/// cancels. The turn about the axis itself is not defined by the axis; shapes symmetric about it do
/// not depend on it. The identity for a zero or non-finite axis.
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Mat<Scalar, 3, 3> rotation_z_to(const Vec<Scalar, 3>& axis) noexcept {
  const Scalar n = axis.norm();
  if (!std::isfinite(n) || n == 0) return Mat<Scalar, 3, 3>::Identity();
  const Vec<Scalar, 3> v = axis / n;
  const bool flip = v.z() < 0;
  // The smallest rotation taking ẑ to (x, y, z), z ≥ 0: I + [k]× + [k]×²/(1 + z), k = ẑ × v.
  const Scalar x = v.x(), y = flip ? -v.y() : v.y(), z = flip ? -v.z() : v.z();
  const Scalar c = 1 / (1 + z);
  Mat<Scalar, 3, 3> R;
  R << 1 - x * x * c, -x * y * c, x,  //
      -x * y * c, 1 - y * y * c, y,   //
      -x, -y, z;
  if (flip) R.template bottomRows<2>() *= Scalar(-1);  // diag(1, −1, −1)·R: the half-turn about x
  return R;
}

}  // namespace toorad
