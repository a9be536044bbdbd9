#pragma once
/// @file
/// Oriented boxes and their exact signed distance with gradient.

#include <algorithm>
#include <cmath>

#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

/// A box with half-extents `half_size` along the axes of X_WB (pose of the box frame B in W,
/// origin at the box centre).
template <class Scalar>
struct OrientedBox {
  Iso3<Scalar> X_WB = Iso3<Scalar>::Identity();
  Vec<Scalar, 3> half_size = Vec<Scalar, 3>::Zero();  ///< [m], each ≥ 0
};

/// A validated box from its centre and full size, axis-aligned in W.
/// @throws InvalidArgument (naming `what`) for a non-finite centre or a size that is not finite
///         and ≥ 0.
template <class Scalar>
OrientedBox<Scalar> make_axis_aligned_box(const Vec<Scalar, 3>& center, const Vec<Scalar, 3>& size,
                                          const char* what = "box") {
  TOORAD_CHECK(center.allFinite(), what, ".center = (", center.x(), ", ", center.y(), ", ", center.z(),
               "): must be finite");
  TOORAD_CHECK(size.allFinite() && (size.array() >= 0).all(), what, ".size = (", size.x(), ", ", size.y(), ", ",
               size.z(), "): must be finite and >= 0");
  OrientedBox<Scalar> box;
  box.X_WB.translation() = center;
  box.half_size = size / 2;
  return box;
}

/// Signed distance from p (in W) to the box surface, negative inside, and optionally its gradient
/// (unit, in W). Inside, the gradient is the normal of the nearest face (ties: the lowest axis).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Scalar box_signed_distance(const OrientedBox<Scalar>& box, const Vec<Scalar, 3>& p_W,
                           Vec<Scalar, 3>* gradient_W = nullptr) noexcept {
  const Mat<Scalar, 3, 3>& R = box.X_WB.linear();
  const Vec<Scalar, 3> p_B = R.transpose() * (p_W - box.X_WB.translation());
  const Vec<Scalar, 3> q = p_B.cwiseAbs() - box.half_size;
  const Vec<Scalar, 3> outside = q.cwiseMax(Scalar(0));
  const Scalar outside_norm = outside.norm();
  if (outside_norm > 0) {
    if (gradient_W) *gradient_W = R * (outside.cwiseProduct(p_B.cwiseSign()) / outside_norm);
    return outside_norm;
  }
  int axis = 0;
  const Scalar depth = q.maxCoeff(&axis);  // ≤ 0
  if (gradient_W) *gradient_W = R.col(axis) * (p_B[axis] >= 0 ? Scalar(1) : Scalar(-1));
  return depth;
}

}  // namespace toorad
