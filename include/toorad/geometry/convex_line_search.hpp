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

/// Whether min over s ∈ [0, 1] of a convex φ lies below `threshold`, from `value_slope(s, slope)`
/// = φ(s) that also writes φ'(s) (or a subgradient) to `slope`. Decides as soon as it can, exactly
/// for a convex φ: yes at the first s with φ(s) < threshold; no once the two tangents at the ends
/// of the bracket [lo, hi] around the minimizer (φ'(lo) < 0 < φ'(hi)) meet at or above the
/// threshold (φ lies above both tangents), or when φ'(s) = 0 at a probe. Each probe is where the
/// tangents meet (the cutting-plane point). A bracket narrower than 1e-13 answers no: φ is then
/// within 1e-13·max|φ'| of its minimum at both ends, which are not below the threshold.
/// Allocation: none. Complexity: at most 102 calls of value_slope; two or three when φ stays well
/// clear of the threshold.
template <class Scalar, class ValueSlope>
bool convex_minimum_below(const ValueSlope& value_slope, Scalar threshold) noexcept {
  Scalar lo = 0, hi = 1, d_lo = 0, d_hi = 0;
  Scalar v_lo = value_slope(lo, d_lo);
  if (v_lo < threshold) return true;
  if (!(d_lo < 0)) return false;  // minimum at 0
  Scalar v_hi = value_slope(hi, d_hi);
  if (v_hi < threshold) return true;
  if (!(d_hi > 0)) return false;  // minimum at 1
  for (int iteration = 0; iteration < 100 && hi - lo > Scalar(1e-13); ++iteration) {
    // Tangents v_lo + d_lo (s − lo) and v_hi + d_hi (s − hi) meet at s; their value bounds φ below.
    // (Rounding may put the meeting point outside the bracket: then probe the middle, no bound.)
    Scalar s = (v_hi - v_lo + d_lo * lo - d_hi * hi) / (d_lo - d_hi);
    if (s > lo && s < hi) {
      if (v_lo + d_lo * (s - lo) >= threshold) return false;
    } else {
      s = Scalar(0.5) * (lo + hi);
    }
    Scalar d = 0;
    const Scalar v = value_slope(s, d);
    if (v < threshold) return true;
    if (d < 0) {
      lo = s;
      v_lo = v;
      d_lo = d;
    } else if (d > 0) {
      hi = s;
      v_hi = v;
      d_hi = d;
    } else {
      return false;  // the minimum, not below the threshold
    }
  }
  return false;
}

}  // namespace toorad
