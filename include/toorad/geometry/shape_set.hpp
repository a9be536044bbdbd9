#pragma once
/// @file
/// A small set of shapes gathered for many tests against parts that move: e.g. the obstacles near
/// one goal of a robot arm, tested against every IK solution's links. The shapes are referenced,
/// not copied; their bounding spheres are stored as arrays of coordinates, so the sphere
/// rejection of one query runs over all members in vector instructions and only the members whose
/// spheres meet the query's reach the narrow phase.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "toorad/geometry/collision_world.hpp"

namespace toorad {

/// Shapes with an id each, in insertion order (see the file comment).
template <class Scalar>
class ShapeSet {
 public:
  /// Room for `capacity` members: add() allocates only beyond it.
  void reserve(std::size_t capacity) {
    shapes_.reserve(capacity);
    ids_.reserve(capacity);
    x_.reserve(capacity);
    y_.reserve(capacity);
    z_.reserve(capacity);
    r_.reserve(capacity);
  }
  std::size_t capacity() const noexcept { return ids_.capacity(); }
  int size() const noexcept { return static_cast<int>(ids_.size()); }
  void clear() noexcept {
    shapes_.clear();
    ids_.clear();
    x_.clear();
    y_.clear();
    z_.clear();
    r_.clear();
  }
  /// Adds `shape` (by address: it must stay alive and unchanged while the set is used) under `id`.
  /// Allocation: none within the reserved capacity. Complexity: O(1).
  void add(const CollisionShape<Scalar>& shape, int id) {
    shapes_.push_back(&shape);
    ids_.push_back(id);
    x_.push_back(shape.bound.center.x());
    y_.push_back(shape.bound.center.y());
    z_.push_back(shape.bound.center.z());
    r_.push_back(shape.bound.radius);
  }
  /// Adds the obstacles of `world` whose bounding spheres come within `margin` of sphere `s`, with
  /// their world indices as ids (the world must outlive the set's use).
  /// Allocation: none while the members fit the reserved capacity. Complexity: O(world.size()).
  void add_near(const CollisionWorld<Scalar>& world, const BoundingSphere<Scalar>& s, Scalar margin) {
    for (int i = 0; i < world.size(); ++i) {
      const BoundingSphere<Scalar> b{world.bound_center(i), world.bound_radius(i)};
      if (!spheres_apart(b, s, margin)) add(world.shape(i), i);
    }
  }
  /// Id of the first member (in insertion order) closer than `margin` to `shape`, or −1: the same
  /// answer as shapes_within(member, shape, margin) tried member by member.
  /// Allocation: none. Complexity: O(size()) vectorized sphere tests, then narrow tests only for
  /// the members whose spheres meet the shape's.
  int first_within(const CollisionShape<Scalar>& shape, Scalar margin) const noexcept {
    const int n = size();
    const Scalar cx = shape.bound.center.x(), cy = shape.bound.center.y(), cz = shape.bound.center.z();
    const Scalar radius = shape.bound.radius;
    const Scalar *x = x_.data(), *y = y_.data(), *z = z_.data(), *r = r_.data();
    // spheres_apart's arithmetic, term for term, so both forms give the same answer.
    auto meets = [&](int k) {
      const auto i = static_cast<std::size_t>(k);
      const Scalar dx = x[i] - cx, dy = y[i] - cy, dz = z[i] - cz;
      const Scalar reach = r[i] + radius + margin;
      return !((dx * dx + dy * dy) + dz * dz >= reach * reach);
    };
    for (int k0 = 0; k0 < n; k0 += kBlock) {
      const int k1 = std::min(n, k0 + kBlock);
      Scalar meeting = 0;  // a branch-free count over the block in the coordinates' type: vectorizes
      for (int k = k0; k < k1; ++k) meeting += meets(k) ? Scalar(1) : Scalar(0);
      if (meeting == 0) continue;
      for (int k = k0; k < k1; ++k)
        if (meets(k) && detail::shapes_within_narrow(*shapes_[static_cast<std::size_t>(k)], shape, margin))
          return ids_[static_cast<std::size_t>(k)];
    }
    return -1;
  }

 private:
  static constexpr int kBlock = 16;
  std::vector<const CollisionShape<Scalar>*> shapes_;
  std::vector<int> ids_;
  std::vector<Scalar> x_, y_, z_, r_;
};

}  // namespace toorad
