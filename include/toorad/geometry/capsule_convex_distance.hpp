#pragma once
/// @file
/// Distance between a tapered capsule and any convex shape given by its signed distance function.

#include <algorithm>
#include <cmath>
#include <limits>

#include "toorad/core/types.hpp"
#include "toorad/geometry/capsule.hpp"
#include "toorad/geometry/convex_line_search.hpp"

namespace toorad {

namespace detail {
/// φ(s) = sdf(c(s)) − r(s) of a tapered capsule against a convex shape's SDF at s, with φ'(s)
/// (sdf's gradient along the axis minus the radius slope) written to `slope`. Always inlined (one
/// call per probe of the searches).
template <class Scalar, class Sdf>
TOORAD_ALWAYS_INLINE Scalar capsule_sdf_value_slope(const TaperedCapsule<Scalar>& capsule, const Sdf& sdf, Scalar s,
                                                    Scalar& slope) noexcept {
  Vec<Scalar, 3> g;
  const Scalar value = sdf(capsule.center(s), &g) - capsule.radius(s);
  slope = g.dot(capsule.p1 - capsule.p0) - (capsule.r1 - capsule.r0);
  return value;
}
}  // namespace detail

/// min over s ∈ [0, 1] of sdf(c(s)) − r(s) for the tapered capsule `capsule` (balls c(s), r(s)) and
/// a convex shape's signed distance function `sdf(p, gradient*)`.
///
/// The signed distance of a convex set is convex, so the objective is convex in s and its
/// derivative (sdf's gradient along the axis minus the radius slope) is monotone:
/// minimize_convex_on_unit_interval finds the minimum. For separated shapes the result is the exact distance
/// between the capsule (the union of its balls) and the shape; for overlapping ones it is negative
/// (the deepest ball). Stops when s is known to 1e-13.
/// @param sdf callable `Scalar(const Vec<Scalar,3>& p, Vec<Scalar,3>* gradient)` (e.g. a lambda
///            around box_signed_distance or cylinder_signed_distance).
/// @param s_out optional: the minimizing s.
/// Allocation: none. Complexity: ≤ 100 sdf evaluations, typically under 10.
template <class Scalar, class Sdf>
Scalar capsule_convex_distance(const TaperedCapsule<Scalar>& capsule, const Sdf& sdf,
                               Scalar* s_out = nullptr) noexcept {
  auto slope = [&](Scalar s) {
    Scalar d = 0;
    static_cast<void>(detail::capsule_sdf_value_slope(capsule, sdf, s, d));
    return d;
  };
  const Scalar tolerance = 16 * std::numeric_limits<Scalar>::epsilon() *
                           ((capsule.p1 - capsule.p0).norm() + std::abs(capsule.r1 - capsule.r0));
  const Scalar s = minimize_convex_on_unit_interval(slope, tolerance);
  if (s_out) *s_out = s;
  return sdf(capsule.center(s), static_cast<Vec<Scalar, 3>*>(nullptr)) - capsule.radius(s);
}

/// Whether the tapered capsule `capsule` comes closer than `margin` to the convex shape of `sdf`
/// (overlap for margin = 0): capsule_convex_distance(capsule, sdf) < margin, decided by
/// convex_minimum_below on the same convex function, so clear cases stop after two or three sdf
/// evaluations instead of locating the minimum.
/// Allocation: none. Complexity: ≤ 102 sdf evaluations, typically 2–4.
template <class Scalar, class Sdf>
bool capsule_convex_within(const TaperedCapsule<Scalar>& capsule, const Sdf& sdf, Scalar margin) noexcept {
  auto value_slope = [&](Scalar s, Scalar& slope) { return detail::capsule_sdf_value_slope(capsule, sdf, s, slope); };
  return convex_minimum_below(value_slope, margin);
}

}  // namespace toorad
