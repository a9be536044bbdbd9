#pragma once
/// @file
/// Convex collision shapes (tapered capsules, boxes, cylinders) with bounding spheres, their
/// pairwise proximity test, and a world of named obstacles to test shapes against.
///
/// Pair tests use the exact method each pair has: capsule–capsule in closed form or by convex
/// search (capsules_within), capsule–box and capsule–cylinder by a convex line search on the
/// shape's signed distance (capsule_convex_within, stopped once decided), box–box and
/// box–cylinder by GJK (convex_distance). Every test first rejects on bounding spheres.

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "toorad/core/types.hpp"
#include "toorad/geometry/box.hpp"
#include "toorad/geometry/capsule.hpp"
#include "toorad/geometry/capsule_convex_distance.hpp"
#include "toorad/geometry/convex_distance.hpp"
#include "toorad/geometry/cylinder.hpp"

namespace toorad {

/// One convex shape (in W unless said otherwise) and its bounding sphere.
template <class Scalar>
struct CollisionShape {
  enum class Kind : std::uint8_t { Capsule, Box, Cylinder };
  Kind kind = Kind::Capsule;
  TaperedCapsule<Scalar> capsule;  ///< when kind == Capsule
  OrientedBox<Scalar> box;         ///< when kind == Box
  Cylinder<Scalar> cylinder;       ///< when kind == Cylinder
  BoundingSphere<Scalar> bound;

  static CollisionShape of(const TaperedCapsule<Scalar>& c) noexcept {
    CollisionShape s;
    s.kind = Kind::Capsule;
    s.capsule = c;
    s.bound = bounding_sphere(c);
    return s;
  }
  static CollisionShape of(const OrientedBox<Scalar>& b) noexcept {
    CollisionShape s;
    s.kind = Kind::Box;
    s.box = b;
    s.bound = {b.X_WB.translation(), b.half_size.norm()};
    return s;
  }
  static CollisionShape of(const Cylinder<Scalar>& c) noexcept {
    CollisionShape s;
    s.kind = Kind::Cylinder;
    s.cylinder = c;
    s.bound = {c.center, std::hypot(c.radius, c.length / 2)};
    return s;
  }
};

namespace detail {
template <class Scalar>
bool capsule_within(const TaperedCapsule<Scalar>& c, const OrientedBox<Scalar>& b, Scalar margin) noexcept {
  return capsule_convex_within(
      c, [&](const Vec<Scalar, 3>& p, Vec<Scalar, 3>* g) { return box_signed_distance(b, p, g); }, margin);
}
template <class Scalar>
bool capsule_within(const TaperedCapsule<Scalar>& c, const Cylinder<Scalar>& y, Scalar margin) noexcept {
  return capsule_convex_within(
      c, [&](const Vec<Scalar, 3>& p, Vec<Scalar, 3>* g) { return cylinder_signed_distance(y, p, g); }, margin);
}

/// shapes_within for a pair whose bounding spheres are known to meet.
template <class Scalar>
bool shapes_within_narrow(const CollisionShape<Scalar>& a, const CollisionShape<Scalar>& b, Scalar margin) noexcept {
  using Kind = typename CollisionShape<Scalar>::Kind;
  // Second cheap rejection: a box or cylinder against the other shape's bounding sphere (one SDF
  // evaluation; the sphere's contents are at least SDF(centre) − radius away).
  auto solid_clear_of_sphere = [margin](const CollisionShape<Scalar>& solid, const BoundingSphere<Scalar>& sphere) {
    if (solid.kind == Kind::Box) return box_signed_distance(solid.box, sphere.center) - sphere.radius >= margin;
    if (solid.kind == Kind::Cylinder)
      return cylinder_signed_distance(solid.cylinder, sphere.center) - sphere.radius >= margin;
    return false;
  };
  if (solid_clear_of_sphere(a, b.bound) || solid_clear_of_sphere(b, a.bound)) return false;
  if (a.kind == Kind::Capsule || b.kind == Kind::Capsule) {
    const CollisionShape<Scalar>& cap = a.kind == Kind::Capsule ? a : b;
    const CollisionShape<Scalar>& other = a.kind == Kind::Capsule ? b : a;
    switch (other.kind) {
      case Kind::Capsule:
        return capsules_within(cap.capsule, other.capsule, margin);
      case Kind::Box:
        return detail::capsule_within(cap.capsule, other.box, margin);
      case Kind::Cylinder:
        return detail::capsule_within(cap.capsule, other.cylinder, margin);
    }
  }
  // GJK reports an overlap as distance 0 (not negative): test the flag too.
  auto within = [margin](const ConvexDistance<Scalar>& d) { return d.overlapping || d.distance < margin; };
  if (a.kind == Kind::Box && b.kind == Kind::Box) return within(convex_distance(a.box, b.box));
  if (a.kind == Kind::Cylinder && b.kind == Kind::Cylinder) return within(convex_distance(a.cylinder, b.cylinder));
  const CollisionShape<Scalar>& box = a.kind == Kind::Box ? a : b;
  const CollisionShape<Scalar>& cyl = a.kind == Kind::Box ? b : a;
  return within(convex_distance(box.box, cyl.cylinder));
}
}  // namespace detail

/// True when shapes a and b are closer than `margin` (overlap for margin = 0).
/// Allocation: none. Complexity: O(1) (a GJK run for box–box, box–cylinder and cylinder–cylinder).
template <class Scalar>
bool shapes_within(const CollisionShape<Scalar>& a, const CollisionShape<Scalar>& b, Scalar margin) noexcept {
  return !spheres_apart(a.bound, b.bound, margin) && detail::shapes_within_narrow(a, b, margin);
}

/// Signed distance from p (in W) to the surface of shape s [m], negative inside, and optionally
/// its gradient (the unit outward normal there, in W).
/// Allocation: none. Complexity: O(1).
template <class Scalar>
Scalar shape_signed_distance(const CollisionShape<Scalar>& s, const Vec<Scalar, 3>& p,
                             Vec<Scalar, 3>* gradient = nullptr) noexcept {
  using Kind = typename CollisionShape<Scalar>::Kind;
  switch (s.kind) {
    case Kind::Capsule:
      return capsule_signed_distance(s.capsule, p, gradient);
    case Kind::Box:
      return box_signed_distance(s.box, p, gradient);
    case Kind::Cylinder:
      return cylinder_signed_distance(s.cylinder, p, gradient);
  }
  return std::numeric_limits<Scalar>::quiet_NaN();
}

/// A set of named obstacle shapes, built once (adding allocates), queried without allocation.
template <class Scalar>
class CollisionWorld {
 public:
  /// Adds an obstacle; returns its index.
  int add(const CollisionShape<Scalar>& shape, std::string name) {
    shapes_.push_back(shape);
    names_.push_back(std::move(name));
    centers_.push_back(shape.bound.center);
    radii_.push_back(shape.bound.radius);
    return static_cast<int>(shapes_.size()) - 1;
  }
  /// Replaces obstacle i's shape (a part that moves between queries, e.g. the dressed arm).
  /// Allocation: none. Complexity: O(1).
  void set(int i, const CollisionShape<Scalar>& shape) noexcept {
    const auto k = static_cast<std::size_t>(i);
    shapes_[k] = shape;
    centers_[k] = shape.bound.center;
    radii_[k] = shape.bound.radius;
  }
  /// Bounding-sphere centre and radius of obstacle i (kept contiguous for the broad phase).
  const Vec<Scalar, 3>& bound_center(int i) const noexcept { return centers_[static_cast<std::size_t>(i)]; }
  Scalar bound_radius(int i) const noexcept { return radii_[static_cast<std::size_t>(i)]; }
  int size() const noexcept { return static_cast<int>(shapes_.size()); }
  const CollisionShape<Scalar>& shape(int i) const noexcept { return shapes_[static_cast<std::size_t>(i)]; }
  const std::string& name(int i) const noexcept { return names_[static_cast<std::size_t>(i)]; }
  void clear() noexcept {
    shapes_.clear();
    names_.clear();
    centers_.clear();
    radii_.clear();
  }

 private:
  std::vector<CollisionShape<Scalar>> shapes_;
  std::vector<std::string> names_;
  std::vector<Vec<Scalar, 3>> centers_;
  std::vector<Scalar> radii_;
};

/// Index of the first obstacle of `world` closer than `margin` to `shape`, or −1.
/// Allocation: none. Complexity: O(obstacles), most rejected by bounding spheres.
template <class Scalar>
int first_collision(const CollisionWorld<Scalar>& world, const CollisionShape<Scalar>& shape,
                    Scalar margin = 0) noexcept {
  for (int i = 0; i < world.size(); ++i) {
    const BoundingSphere<Scalar> bound{world.bound_center(i), world.bound_radius(i)};  // contiguous copy: broad phase
    if (!spheres_apart(bound, shape.bound, margin) && detail::shapes_within_narrow(world.shape(i), shape, margin))
      return i;
  }
  return -1;
}

}  // namespace toorad
