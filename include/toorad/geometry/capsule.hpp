#pragma once
/// @file
/// Tapered capsules (the convex hull of two balls, a.k.a. sphere-swept cone or round cone): point
/// signed distance with gradient, capsule–capsule distance, and a fast overlap test.
///
/// Facts used throughout: the hull of the balls (p0, r0) and (p1, r1) is the union over s ∈ [0, 1]
/// of the balls with centre p0 + s (p1 − p0) and radius r0 + s (r1 − r0). Hence the distance
/// between two tapered capsules is min over (s, t) ∈ [0, 1]² of
///   g(s, t) = |A(s) − B(t)| − r_A(s) − r_B(t),
/// a convex function (a norm of an affine map minus linear terms). For equal radii it is the
/// segment–segment distance minus the radii, in closed form.

#include <algorithm>
#include <cmath>
#include <limits>

#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/geometry/convex_line_search.hpp"
#include "toorad/geometry/segment_distance.hpp"

namespace toorad {

/// The convex hull of the balls (p0, r0) and (p1, r1). Equal radii give an ordinary capsule, a zero
/// length a ball. Frame: whatever frame p0 and p1 are expressed in (W in the body model).
template <class Scalar>
struct TaperedCapsule {
  Vec<Scalar, 3> p0 = Vec<Scalar, 3>::Zero();  ///< centre of the first ball [m]
  Vec<Scalar, 3> p1 = Vec<Scalar, 3>::Zero();  ///< centre of the second ball [m]
  Scalar r0 = 0;                               ///< radius at p0 [m], ≥ 0
  Scalar r1 = 0;                               ///< radius at p1 [m], ≥ 0

  /// Centre of the ball at parameter s ∈ [0, 1].
  Vec<Scalar, 3> center(Scalar s) const noexcept { return p0 + s * (p1 - p0); }
  /// Radius of the ball at parameter s ∈ [0, 1].
  Scalar radius(Scalar s) const noexcept { return r0 + s * (r1 - r0); }
};

/// A sphere that contains a shape: for broad-phase rejection.
template <class Scalar>
struct BoundingSphere {
  Vec<Scalar, 3> center = Vec<Scalar, 3>::Zero();
  Scalar radius = 0;
};

/// The sphere around a capsule's midpoint that contains it (radius = half length + largest radius).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
BoundingSphere<Scalar> bounding_sphere(const TaperedCapsule<Scalar>& c) noexcept {
  return {(c.p0 + c.p1) / 2, (c.p1 - c.p0).norm() / 2 + std::max(c.r0, c.r1)};
}

/// True when two bounding spheres are at least `margin` apart (so their contents are too).
template <class Scalar>
bool spheres_apart(const BoundingSphere<Scalar>& a, const BoundingSphere<Scalar>& b, Scalar margin) noexcept {
  const Scalar reach = a.radius + b.radius + margin;
  return (a.center - b.center).squaredNorm() >= reach * reach;
}

/// A validated tapered capsule.
/// @throws InvalidArgument (naming `what`) if a coordinate is not finite or a radius is negative or
///         not finite.
template <class Scalar>
TaperedCapsule<Scalar> make_tapered_capsule(const Vec<Scalar, 3>& p0, const Vec<Scalar, 3>& p1, Scalar r0, Scalar r1,
                                            const char* what = "capsule") {
  TOORAD_CHECK(p0.allFinite(), what, ".p0 = (", p0.x(), ", ", p0.y(), ", ", p0.z(), "): must be finite");
  TOORAD_CHECK(p1.allFinite(), what, ".p1 = (", p1.x(), ", ", p1.y(), ", ", p1.z(), "): must be finite");
  TOORAD_CHECK(std::isfinite(r0) && r0 >= 0, what, ".r0 = ", r0, ": must be finite and >= 0");
  TOORAD_CHECK(std::isfinite(r1) && r1 >= 0, what, ".r1 = ", r1, ": must be finite and >= 0");
  return TaperedCapsule<Scalar>{p0, p1, r0, r1};
}

namespace detail {

/// A unit vector perpendicular to the unit vector u (deterministic choice).
template <class Scalar>
Vec<Scalar, 3> any_perpendicular(const Vec<Scalar, 3>& u) noexcept {
  const Vec<Scalar, 3> helper = std::abs(u.x()) < Scalar(0.9) ? Vec<Scalar, 3>::UnitX() : Vec<Scalar, 3>::UnitY();
  return u.cross(helper).normalized();
}

template <class Scalar>
Scalar ball_signed_distance(const Vec<Scalar, 3>& c, Scalar r, const Vec<Scalar, 3>& p,
                            Vec<Scalar, 3>* gradient) noexcept {
  const Vec<Scalar, 3> w = p - c;
  const Scalar d = w.norm();
  if (gradient) *gradient = d > 0 ? Vec<Scalar, 3>(w / d) : Vec<Scalar, 3>::UnitZ();
  return d - r;
}

/// argmin over t ∈ [0, 1] of |p − B(t)| − r_B(t) for the capsule b (closed form; the function is
/// convex in t).
template <class Scalar>
Scalar best_capsule_parameter(const TaperedCapsule<Scalar>& b, const Vec<Scalar, 3>& p) noexcept {
  const Vec<Scalar, 3> e = b.p1 - b.p0;
  const Scalar e2 = e.squaredNorm();
  if (!(e2 > 0)) return 0;
  const Vec<Scalar, 3> w = p - b.p0;
  const Scalar c = w.dot(e);
  const Scalar delta = b.r1 - b.r0;
  // |w − t e| − r0 − δ t = sqrt(e2 τ² + h2) − δ τ + const, τ = t − c/e2, h2 = perpendicular distance².
  if (delta * delta >= e2) return delta > 0 ? Scalar(1) : Scalar(0);  // one ball contains the other
  const Scalar h2 = std::max(w.squaredNorm() - c * c / e2, Scalar(0));
  const Scalar tau = delta * std::sqrt(h2 / (e2 * (e2 - delta * delta)));
  return std::clamp(c / e2 + tau, Scalar(0), Scalar(1));
}

}  // namespace detail

/// A tapered capsule with the quantities its signed distance needs precomputed (axis, length, the
/// slope of the cone), for shapes queried many times (cloth colliders). Same frame as the capsule.
template <class Scalar>
struct PreparedCapsule {
  TaperedCapsule<Scalar> capsule;
  Vec<Scalar, 3> axis_unit = Vec<Scalar, 3>::UnitX();  ///< (p1 − p0)/|p1 − p0| (unused if ball)
  Scalar length = 0;                                   ///< |p1 − p0| [m]
  Scalar sin_a = 0;     ///< (r0 − r1)/length: the tangent line's normal in the meridian section is
  Scalar cos_a = 1;     ///< (sin a, cos a)
  bool is_ball = true;  ///< one ball contains the other (|r0 − r1| ≥ length, incl. zero length)

  PreparedCapsule() = default;
  /// Allocation: none. Complexity: O(1).
  explicit PreparedCapsule(const TaperedCapsule<Scalar>& c) noexcept : capsule(c) {
    const Vec<Scalar, 3> axis = c.p1 - c.p0;
    length = axis.norm();
    const Scalar dr = c.r0 - c.r1;
    is_ball = length <= std::abs(dr);
    if (is_ball) return;
    axis_unit = axis / length;
    sin_a = dr / length;
    cos_a = std::sqrt(std::max(Scalar(0), 1 - sin_a * sin_a));
  }

  /// Signed distance from p to the surface (negative inside) and, if requested, its gradient (the
  /// outward unit normal of the nearest surface point). See capsule_signed_distance.
  /// Allocation: none. Complexity: O(1).
  Scalar signed_distance(const Vec<Scalar, 3>& p, Vec<Scalar, 3>* gradient = nullptr) const noexcept {
    const TaperedCapsule<Scalar>& c = capsule;
    if (is_ball) {
      return c.r0 >= c.r1 ? detail::ball_signed_distance(c.p0, c.r0, p, gradient)
                          : detail::ball_signed_distance(c.p1, c.r1, p, gradient);
    }
    const Vec<Scalar, 3> w = p - c.p0;
    const Scalar x = w.dot(axis_unit);
    const Vec<Scalar, 3> radial = w - x * axis_unit;
    const Scalar y = radial.norm();
    const Scalar along = x * cos_a - y * sin_a;  // coordinate along the tangent line
    if (along < 0) return detail::ball_signed_distance(c.p0, c.r0, p, gradient);
    if (along > length * cos_a) return detail::ball_signed_distance(c.p1, c.r1, p, gradient);
    if (gradient) {
      const Vec<Scalar, 3> radial_unit = y > 0 ? Vec<Scalar, 3>(radial / y) : detail::any_perpendicular(axis_unit);
      *gradient = sin_a * axis_unit + cos_a * radial_unit;
    }
    return x * sin_a + y * cos_a - c.r0;
  }
};

/// Signed distance from p to the surface of the tapered capsule c (negative inside) and, if
/// requested, its gradient (the outward unit normal of the nearest surface point).
///
/// Exact, from the capsule's meridian section: the boundary is an arc of each end ball joined by
/// the common tangent line; the region of p along that line picks the piece. Degenerate cases: a
/// capsule with one ball inside the other (|r0 − r1| ≥ length) is that larger ball; on the axis of
/// the cone part (where the gradient is not unique) the normal in a fixed perpendicular direction
/// is returned. For many queries against one capsule, build a PreparedCapsule once.
/// @param p point, same frame as c.
/// @param gradient optional output (unit vector, same frame).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Scalar capsule_signed_distance(const TaperedCapsule<Scalar>& c, const Vec<Scalar, 3>& p,
                               Vec<Scalar, 3>* gradient = nullptr) noexcept {
  return PreparedCapsule<Scalar>(c).signed_distance(p, gradient);
}

/// Closest pair of two tapered capsules.
template <class Scalar>
struct CapsulePair {
  Scalar distance = 0;  ///< signed: > 0 apart; < 0 overlapping (then min g, see capsule_capsule_distance)
  Scalar s = 0;         ///< parameter of the ball of the first capsule that realizes it
  Scalar t = 0;         ///< parameter on the second capsule
  Vec<Scalar, 3> point_a = Vec<Scalar, 3>::Zero();  ///< witness on the first surface
  Vec<Scalar, 3> point_b = Vec<Scalar, 3>::Zero();  ///< witness on the second surface
};

namespace detail {
/// φ(s) = min_t |A(s) − B(t)| − r_A(s) − r_B(t) of two tapered capsules (convex in s) at s, with
/// φ'(s) written to `slope` (= ∂/∂s at the best t, by the envelope theorem). Always inlined: the
/// searches call it once per probe, and GCC kept it out of line (~5 % of the arm checks).
template <class Scalar>
TOORAD_ALWAYS_INLINE Scalar capsule_pair_value_slope(const TaperedCapsule<Scalar>& a, const TaperedCapsule<Scalar>& b,
                                                     Scalar s, Scalar& slope) noexcept {
  const Vec<Scalar, 3> pa = a.center(s);
  const Scalar t = best_capsule_parameter(b, pa);
  const Vec<Scalar, 3> diff = pa - b.center(t);
  const Scalar norm = diff.norm();
  slope = (norm > 0 ? diff.dot(a.p1 - a.p0) / norm : Scalar(0)) - (a.r1 - a.r0);
  return norm - a.radius(s) - b.radius(t);
}
}  // namespace detail

/// Distance between two tapered capsules: min over (s, t) of |A(s) − B(t)| − r_A(s) − r_B(t).
///
/// For separated capsules this is the exact Euclidean distance; for overlapping ones it is negative
/// (the deepest overlap of two of their balls, like FCL's capsule–capsule closed form), and 0 when
/// they touch. Equal-radius capsules use the closed-form segment–segment distance. Tapered ones use
/// the closed-form best t for a given s and minimize_convex_on_unit_interval for the s where
/// dφ/ds = 0 (φ(s) = min_t g is convex), stopped when s is known to 1e-13: the returned distance is then within
/// 1e-12 m of the true minimum for capsules shorter than 10 m (tested against dense sampling).
/// @param pair optional output: parameters and witness points.
/// Allocation: none. Complexity: O(1) (equal radii), ≤ 100 steps of O(1) otherwise.
template <class Scalar>
Scalar capsule_capsule_distance(const TaperedCapsule<Scalar>& a, const TaperedCapsule<Scalar>& b,
                                CapsulePair<Scalar>* pair = nullptr) noexcept {
  Scalar s = 0, t = 0;
  if (a.r0 == a.r1 && b.r0 == b.r1) {
    const SegmentClosestPoints<Scalar> seg = closest_points_segment_segment(a.p0, a.p1, b.p0, b.p1);
    s = seg.s;
    t = seg.t;
  } else {
    auto slope = [&](Scalar si) {
      Scalar d = 0;
      static_cast<void>(detail::capsule_pair_value_slope(a, b, si, d));
      return d;
    };
    const Scalar tolerance =
        16 * std::numeric_limits<Scalar>::epsilon() * ((a.p1 - a.p0).norm() + std::abs(a.r1 - a.r0));
    s = minimize_convex_on_unit_interval(slope, tolerance);
    t = detail::best_capsule_parameter(b, a.center(s));
  }
  const Vec<Scalar, 3> ca = a.center(s);
  const Vec<Scalar, 3> cb = b.center(t);
  const Vec<Scalar, 3> diff = cb - ca;
  const Scalar centre_distance = diff.norm();
  const Scalar ra = a.radius(s);
  const Scalar rb = b.radius(t);
  const Scalar distance = centre_distance - ra - rb;
  if (pair) {
    const Vec<Scalar, 3> n = centre_distance > 0 ? Vec<Scalar, 3>(diff / centre_distance) : Vec<Scalar, 3>::UnitZ();
    pair->distance = distance;
    pair->s = s;
    pair->t = t;
    pair->point_a = ca + ra * n;
    pair->point_b = cb - rb * n;
  }
  return distance;
}

/// Cheap bounds on capsule_capsule_distance from the axes' closest points (s*, t*): no ball is
/// larger than the capsule's largest radius (lower), and g(s*, t*) is one candidate (upper).
template <class Scalar>
struct CapsuleDistanceBounds {
  Scalar lower = 0;
  Scalar upper = 0;
};

/// Bounds on the distance of two tapered capsules (exact, lower = upper, for equal radii).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
CapsuleDistanceBounds<Scalar> capsule_distance_bounds(const TaperedCapsule<Scalar>& a,
                                                      const TaperedCapsule<Scalar>& b) noexcept {
  const SegmentClosestPoints<Scalar> seg = closest_points_segment_segment(a.p0, a.p1, b.p0, b.p1);
  const Scalar axis_distance = std::sqrt(seg.distance_sq);
  return {axis_distance - std::max(a.r0, a.r1) - std::max(b.r0, b.r1),
          axis_distance - a.radius(seg.s) - b.radius(seg.t)};
}

/// True when the capsules are closer than `margin` (overlap for margin = 0). Cheaper than
/// capsule_capsule_distance on clear cases: capsule_distance_bounds decides most pairs; an
/// undecided (tapered) one runs the same convex search, stopped as soon as it is decided
/// (convex_minimum_below).
/// Allocation: none. Complexity: O(1) on clear cases.
template <class Scalar>
bool capsules_within(const TaperedCapsule<Scalar>& a, const TaperedCapsule<Scalar>& b, Scalar margin) noexcept {
  const CapsuleDistanceBounds<Scalar> bounds = capsule_distance_bounds(a, b);
  if (bounds.lower >= margin) return false;
  if (bounds.upper < margin) return true;
  // Tapered (equal radii are decided by the exact bounds): the φ of capsule_capsule_distance,
  // asked only whether its minimum is below the margin.
  auto value_slope = [&](Scalar s, Scalar& slope) { return detail::capsule_pair_value_slope(a, b, s, slope); };
  return convex_minimum_below(value_slope, margin);
}

}  // namespace toorad
