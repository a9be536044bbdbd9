#pragma once
/// @file
/// Distance between any two convex shapes given by support mappings (GJK), for the pairs that have
/// no closed form here: box–box and box–cylinder (robot base and gripper against the wheelchair,
/// the gown proxy box against the wheelchair).
///
/// GJK (Gilbert, Johnson, Keerthi 1988) walks a simplex inside the Minkowski difference A − B
/// toward the origin; the distance is the norm of the difference's point closest to the origin,
/// 0 when the origin is inside (the shapes overlap). The closest point of each simplex is found
/// by Voronoi-region tests on points, segments, triangles and tetrahedra. The loop stops when the
/// gap |v|² − v·w between the current bound |v| and the support plane proves |v| − d ≤ tolerance,
/// so the returned distance is an upper bound within `tolerance` of the true one (or 0 for an
/// overlap). Depth of an overlap is not computed.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "toorad/core/types.hpp"
#include "toorad/geometry/box.hpp"
#include "toorad/geometry/capsule.hpp"
#include "toorad/geometry/cylinder.hpp"

namespace toorad {

/// The point of a box farthest along direction d (any non-zero d).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Vec<Scalar, 3> support_point(const OrientedBox<Scalar>& box, const Vec<Scalar, 3>& d) noexcept {
  const Vec<Scalar, 3> local = box.X_WB.linear().transpose() * d;
  Vec<Scalar, 3> corner;
  for (int i = 0; i < 3; ++i) corner[i] = local[i] >= 0 ? box.half_size[i] : -box.half_size[i];
  return box.X_WB * corner;
}

/// The point of a cylinder farthest along d.
template <class Scalar>
Vec<Scalar, 3> support_point(const Cylinder<Scalar>& c, const Vec<Scalar, 3>& d) noexcept {
  const Scalar along = d.dot(c.axis);
  Vec<Scalar, 3> p = c.center + (along >= 0 ? c.length / 2 : -c.length / 2) * c.axis;
  // For d (nearly) along the axis the radial part is rounding noise with an axial component of
  // its own: project the axis out again, and take a cap centre when nothing radial is left.
  Vec<Scalar, 3> radial = d - along * c.axis;
  radial -= radial.dot(c.axis) * c.axis;
  const Scalar n = radial.norm();
  if (n > 64 * std::numeric_limits<Scalar>::epsilon() * d.norm()) p += (c.radius / n) * radial;
  return p;
}

/// The point of a tapered capsule (hull of two balls) farthest along d.
template <class Scalar>
Vec<Scalar, 3> support_point(const TaperedCapsule<Scalar>& c, const Vec<Scalar, 3>& d) noexcept {
  const Scalar n = d.norm();
  const Vec<Scalar, 3> u = n > 0 ? Vec<Scalar, 3>(d / n) : Vec<Scalar, 3>::UnitX();
  const Vec<Scalar, 3> a = c.p0 + c.r0 * u, b = c.p1 + c.r1 * u;
  return a.dot(u) >= b.dot(u) ? a : b;
}

/// Result of convex_distance.
template <class Scalar>
struct ConvexDistance {
  Scalar distance = 0;       ///< ≥ 0; 0 when the shapes overlap
  bool overlapping = false;  ///< the origin was enclosed (or reached) by the simplex
  int iterations = 0;
};

namespace detail {

/// A GJK simplex of 1–4 points of the Minkowski difference.
template <class Scalar>
struct GjkSimplex {
  std::array<Vec<Scalar, 3>, 4> p{};
  int size = 0;
};

/// Closest point to the origin of segment (a, b); reduces the simplex to the feature holding it.
template <class Scalar>
Vec<Scalar, 3> gjk_segment(GjkSimplex<Scalar>& s) noexcept {
  const Vec<Scalar, 3> a = s.p[0], b = s.p[1], ab = b - a;
  const Scalar t = -a.dot(ab), len2 = ab.squaredNorm();
  if (t <= 0 || len2 <= 0) {
    s.size = 1;
    return a;
  }
  if (t >= len2) {
    s.p[0] = b;
    s.size = 1;
    return b;
  }
  return a + (t / len2) * ab;
}

/// Closest point to the origin of triangle (a, b, c) by its Voronoi regions; reduces the simplex.
template <class Scalar>
Vec<Scalar, 3> gjk_triangle(GjkSimplex<Scalar>& s) noexcept {
  const Vec<Scalar, 3> a = s.p[0], b = s.p[1], c = s.p[2];
  const Vec<Scalar, 3> ab = b - a, ac = c - a;
  const Scalar d1 = -ab.dot(a), d2 = -ac.dot(a);
  if (d1 <= 0 && d2 <= 0) {
    s.size = 1;
    return a;
  }
  const Scalar d3 = -ab.dot(b), d4 = -ac.dot(b);
  if (d3 >= 0 && d4 <= d3) {
    s.p[0] = b;
    s.size = 1;
    return b;
  }
  const Scalar vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    s.size = 2;  // edge ab
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Scalar d5 = -ab.dot(c), d6 = -ac.dot(c);
  if (d6 >= 0 && d5 <= d6) {
    s.p[0] = c;
    s.size = 1;
    return c;
  }
  const Scalar vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    s.p[1] = c;  // edge ac
    s.size = 2;
    return a + (d2 / (d2 - d6)) * ac;
  }
  const Scalar va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    s.p[0] = b;  // edge bc
    s.p[1] = c;
    s.size = 2;
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const Scalar denom = 1 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

/// Closest point to the origin of tetrahedron (a, b, c, d); size 4 is kept when the origin is inside.
template <class Scalar>
Vec<Scalar, 3> gjk_tetrahedron(GjkSimplex<Scalar>& s) noexcept {
  const std::array<std::array<int, 4>, 4> faces = {{{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 3, 2, 0}}};
  Scalar best = std::numeric_limits<Scalar>::infinity();
  Vec<Scalar, 3> closest = Vec<Scalar, 3>::Zero();
  GjkSimplex<Scalar> best_simplex;
  bool outside_any = false;
  const Scalar scale =
      (s.p[1] - s.p[0]).squaredNorm() + (s.p[2] - s.p[0]).squaredNorm() + (s.p[3] - s.p[0]).squaredNorm();
  for (const auto& f : faces) {
    const Vec<Scalar, 3>& a = s.p[static_cast<std::size_t>(f[0])];
    const Vec<Scalar, 3> n = (s.p[static_cast<std::size_t>(f[1])] - a).cross(s.p[static_cast<std::size_t>(f[2])] - a);
    const Scalar side_origin = -a.dot(n);
    const Scalar side_other = (s.p[static_cast<std::size_t>(f[3])] - a).dot(n);
    // Outside this face (opposite the fourth vertex), or a flat tetrahedron: try the face.
    const bool flat = std::abs(side_other) <= Scalar(1e-12) * scale * std::sqrt(scale);
    if (!(flat || side_origin * side_other < 0)) continue;
    outside_any = true;
    GjkSimplex<Scalar> face;
    face.p = {s.p[static_cast<std::size_t>(f[0])], s.p[static_cast<std::size_t>(f[1])],
              s.p[static_cast<std::size_t>(f[2])], Vec<Scalar, 3>::Zero()};
    face.size = 3;
    const Vec<Scalar, 3> q = gjk_triangle(face);
    if (q.squaredNorm() < best) {
      best = q.squaredNorm();
      closest = q;
      best_simplex = face;
    }
  }
  if (!outside_any) return Vec<Scalar, 3>::Zero();  // origin inside: size stays 4
  s = best_simplex;
  return closest;
}

}  // namespace detail

/// The scalar type of a shape template instance (OrientedBox<double> → double).
template <class Shape>
struct ShapeScalar;
template <template <class> class Shape, class Scalar>
struct ShapeScalar<Shape<Scalar>> {
  using type = Scalar;
};

/// Distance between convex shapes `a` and `b`, each any type with a support_point(shape, d)
/// overload (OrientedBox, Cylinder, TaperedCapsule), all in the same frame.
/// @param tolerance absolute accuracy of the distance [m] (> 0).
/// Allocation: none. Complexity: typically 5–20 iterations of two support calls; at most 128.
template <class ShapeA, class ShapeB, class Scalar = typename ShapeScalar<ShapeA>::type>
ConvexDistance<Scalar> convex_distance(const ShapeA& a, const ShapeB& b, Scalar tolerance = Scalar(1e-9)) noexcept {
  ConvexDistance<Scalar> out;
  detail::GjkSimplex<Scalar> s;
  // Start from one point of A − B, kept in the simplex so that |v| never increases.
  Vec<Scalar, 3> v =
      support_point(a, Vec<Scalar, 3>::UnitX().eval()) - support_point(b, Vec<Scalar, 3>(-Vec<Scalar, 3>::UnitX()));
  s.p[0] = v;
  s.size = 1;
  const Scalar tiny = std::numeric_limits<Scalar>::epsilon() * std::numeric_limits<Scalar>::epsilon();
  for (int iteration = 0; iteration < 128; ++iteration) {
    out.iterations = iteration + 1;
    const Scalar vv = v.squaredNorm();
    if (vv <= tiny) {
      out.overlapping = true;
      out.distance = 0;
      return out;
    }
    const Vec<Scalar, 3> w = support_point(a, Vec<Scalar, 3>(-v)) - support_point(b, v);
    if (vv - v.dot(w) <= tolerance * std::sqrt(vv)) break;  // |v| − distance ≤ tolerance
    bool repeated = false;
    for (int i = 0; i < s.size; ++i)
      repeated |= (s.p[static_cast<std::size_t>(i)] - w).squaredNorm() <= tiny * (1 + vv);
    if (repeated) break;
    s.p[static_cast<std::size_t>(s.size++)] = w;
    Vec<Scalar, 3> next;
    switch (s.size) {
      case 2:
        next = detail::gjk_segment(s);
        break;
      case 3:
        next = detail::gjk_triangle(s);
        break;
      default:
        next = detail::gjk_tetrahedron(s);
        break;
    }
    if (s.size == 4) {
      out.overlapping = true;
      out.distance = 0;
      return out;
    }
    if (!(next.squaredNorm() < vv)) break;  // no progress: numerically converged
    v = next;
  }
  out.distance = v.norm();
  return out;
}

}  // namespace toorad
