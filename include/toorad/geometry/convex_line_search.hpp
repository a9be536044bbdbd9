#pragma once
/// @file
/// Minimizing a convex function of one variable on [0, 1] from its (monotone) derivative.

#include <cmath>

namespace toorad {

/// The s ∈ [0, 1] that minimizes a convex function φ, given `slope(s)` = φ'(s) (any monotone
/// non-decreasing function, possibly discontinuous): 0 if φ'(0) ≥ 0, 1 if φ'(1) ≤ 0, otherwise the
/// root of φ' found by the Illinois method (regula falsi that halves the stale end's value, so it
/// converges superlinearly and never leaves the bracket), stopped when the bracket is narrower than
/// 1e-13 or |φ'| ≤ slope_tolerance.
/// Allocation: none. Complexity: at most 102 calls of slope, typically under 12.
template <class Scalar, class Slope>
Scalar minimize_convex_on_unit_interval(const Slope& slope, Scalar slope_tolerance) noexcept {
  Scalar lo = 0, hi = 1;
  Scalar f_lo = slope(lo);
  if (f_lo >= 0) return 0;
  Scalar f_hi = slope(hi);
  if (f_hi <= 0) return 1;
  Scalar s = Scalar(0.5);
  int side = 0;
  for (int iteration = 0; iteration < 100 && hi - lo > Scalar(1e-13); ++iteration) {
    s = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(s > lo && s < hi)) s = Scalar(0.5) * (lo + hi);
    const Scalar f = slope(s);
    if (std::abs(f) <= slope_tolerance) break;
    if (f < 0) {
      lo = s;
      f_lo = f;
      if (side == -1) f_hi /= 2;
      side = -1;
    } else {
      hi = s;
      f_hi = f;
      if (side == 1) f_lo /= 2;
      side = 1;
    }
  }
  return s;
}

}  // namespace toorad
