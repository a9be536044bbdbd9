#pragma once
/// @file
/// Closest points between a point and a segment, and between two segments, in closed form.

#include <algorithm>

#include "toorad/core/types.hpp"

namespace toorad {

/// Closest points of two segments P(s) = p0 + s (p1 − p0), Q(t) = q0 + t (q1 − q0), s, t ∈ [0, 1].
template <class Scalar>
struct SegmentClosestPoints {
  Scalar s = 0;            ///< parameter on the first segment
  Scalar t = 0;            ///< parameter on the second segment
  Scalar distance_sq = 0;  ///< |P(s) − Q(t)|²
};

/// Parameter t ∈ [0, 1] of the point of segment [a, b] closest to p (0 for a zero-length segment).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Scalar closest_segment_parameter(const Vec<Scalar, 3>& p, const Vec<Scalar, 3>& a, const Vec<Scalar, 3>& b) noexcept {
  const Vec<Scalar, 3> ab = b - a;
  const Scalar len_sq = ab.squaredNorm();
  if (!(len_sq > 0)) return 0;
  return std::clamp((p - a).dot(ab) / len_sq, Scalar(0), Scalar(1));
}

/// Closest points between segments [p0, p1] and [q0, q1].
///
/// Degenerate cases: a zero-length segment is treated as its point; for parallel (or nearly
/// parallel, |d1 × d2|² ≤ 1e-14 |d1|² |d2|²) segments one of the closest pairs is returned (the
/// distance is exact, the points are not unique).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
SegmentClosestPoints<Scalar> closest_points_segment_segment(const Vec<Scalar, 3>& p0, const Vec<Scalar, 3>& p1,
                                                            const Vec<Scalar, 3>& q0,
                                                            const Vec<Scalar, 3>& q1) noexcept {
  const Vec<Scalar, 3> d1 = p1 - p0;
  const Vec<Scalar, 3> d2 = q1 - q0;
  const Vec<Scalar, 3> r = p0 - q0;
  const Scalar a = d1.squaredNorm();
  const Scalar e = d2.squaredNorm();
  const Scalar f = d2.dot(r);
  SegmentClosestPoints<Scalar> out;
  if (!(a > 0) && !(e > 0)) {
    out.s = out.t = 0;
  } else if (!(a > 0)) {
    out.s = 0;
    out.t = std::clamp(f / e, Scalar(0), Scalar(1));
  } else {
    const Scalar c = d1.dot(r);
    if (!(e > 0)) {
      out.t = 0;
      out.s = std::clamp(-c / a, Scalar(0), Scalar(1));
    } else {
      // Minimize |r + s d1 − t d2|²: the unconstrained s, clamped, then the best t for it, clamped,
      // then s again for a clamped t (the objective is convex, so this reaches the box minimum).
      const Scalar b = d1.dot(d2);
      const Scalar denom = a * e - b * b;
      const Scalar parallel_tolerance = Scalar(1e-14) * a * e;
      out.s = denom > parallel_tolerance ? std::clamp((b * f - c * e) / denom, Scalar(0), Scalar(1)) : Scalar(0);
      out.t = (b * out.s + f) / e;
      if (out.t < 0) {
        out.t = 0;
        out.s = std::clamp(-c / a, Scalar(0), Scalar(1));
      } else if (out.t > 1) {
        out.t = 1;
        out.s = std::clamp((b - c) / a, Scalar(0), Scalar(1));
      }
    }
  }
  out.distance_sq = (r + out.s * d1 - out.t * d2).squaredNorm();
  return out;
}

}  // namespace toorad
