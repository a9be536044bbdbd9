#include <catch2/catch.hpp>

#include <vector>

#include <toorad/core/random.hpp>
#include <toorad/geometry/shape_set.hpp>

#include "geometry/geometry_test_support.hpp"
#include "support/alloc_guard.hpp"

using namespace toorad;
using V3 = Vec<double, 3>;

namespace {
// Capsules (some of them balls), boxes and cylinders scattered in a cube, small enough that a
// query meets a few of them and large enough that some bounding spheres meet without the shapes.
CollisionShape<double> random_set_shape(Rng& rng, double spread) {
  const int kind = static_cast<int>(rng.uniform_int(3));
  const V3 c = test::random_point(rng, spread);
  if (kind == 0) {
    const V3 d = rng.uniform() < 0.3 ? V3::Zero().eval() : test::random_point(rng, 0.2);
    return CollisionShape<double>::of(TaperedCapsule<double>{c, V3(c + d), rng.uniform(0, 0.08), rng.uniform(0, 0.08)});
  }
  if (kind == 1) {
    OrientedBox<double> b = test::random_box(rng, spread, 0.01);
    b.half_size /= 2;
    return CollisionShape<double>::of(b);
  }
  const V3 axis = test::random_point(rng, 1);
  const double radius = rng.uniform(0.01, 0.1);
  return CollisionShape<double>::of(make_cylinder(c, axis, radius, rng.uniform(0, 0.25)));
}
}  // namespace

TEST_CASE("geometry: a shape set answers the first member within the margin as a member-by-member scan does",
          "[geometry][shape_set]") {
  Rng rng(71);
  int hits = 0, misses = 0;
  for (int trial = 0; trial < 400; ++trial) {
    // Sizes from empty to past two of the broad phase's blocks of 16.
    const int n = static_cast<int>(rng.uniform_int(40));
    std::vector<CollisionShape<double>> members;
    members.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) members.push_back(random_set_shape(rng, 0.6));
    ShapeSet<double> set;
    for (int i = 0; i < n; ++i) set.add(members[static_cast<std::size_t>(i)], 100 + 3 * i);
    REQUIRE(set.size() == n);
    for (int query = 0; query < 10; ++query) {
      const CollisionShape<double> probe = random_set_shape(rng, 0.6);
      const double margin = query % 2 == 0 ? 0.0 : rng.uniform(0, 0.05);
      int expected = -1;
      for (int i = 0; i < n && expected < 0; ++i)
        if (shapes_within(members[static_cast<std::size_t>(i)], probe, margin)) expected = 100 + 3 * i;
      INFO("trial " << trial << " query " << query << " members " << n);
      CHECK(set.first_within(probe, margin) == expected);
      (expected >= 0 ? hits : misses) += 1;
    }
  }
  // Both answers are common, and the later blocks are reached.
  CHECK(hits > 500);
  CHECK(misses > 500);
  ShapeSet<double> empty;
  CHECK(empty.first_within(random_set_shape(rng, 0.6), 0.1) == -1);
}

TEST_CASE("geometry: a shape set gathers the world's obstacles near a sphere in world order", "[geometry][shape_set]") {
  Rng rng(72);
  CollisionWorld<double> world;
  for (int i = 0; i < 60; ++i) world.add(random_set_shape(rng, 1.0), "o");
  const BoundingSphere<double> s{V3(0.3, 0, 0), 0.3};
  const double margin = 0.02;
  ShapeSet<double> set;
  set.add(world.shape(0), -5);  // add_near appends
  set.add_near(world, s, margin);
  std::vector<int> expected;
  for (int i = 0; i < world.size(); ++i) {
    const BoundingSphere<double> b{world.bound_center(i), world.bound_radius(i)};
    if (!spheres_apart(b, s, margin)) expected.push_back(i);
  }
  REQUIRE(!expected.empty());
  REQUIRE(static_cast<int>(expected.size()) < world.size());
  REQUIRE(set.size() == 1 + static_cast<int>(expected.size()));
  // Every gathered obstacle is found as itself (ids = world indices); a probe far away finds none.
  for (int i : expected) {
    CollisionShape<double> probe = world.shape(i);
    CHECK(set.first_within(probe, 0.001) >= 0);
  }
  CHECK(set.first_within(CollisionShape<double>::of(TaperedCapsule<double>{V3(9, 9, 9), V3(9, 9, 9), 0.1, 0.1}), 0.1) ==
        -1);
  set.clear();
  CHECK(set.size() == 0);
  set.add_near(world, s, margin);
  const CollisionShape<double>& first = world.shape(expected.front());
  CHECK(set.first_within(first, 0.001) == expected.front());
}

TEST_CASE("geometry: a shape set allocates nothing within its reserved capacity", "[geometry][shape_set][alloc]") {
  Rng rng(73);
  CollisionWorld<double> world;
  for (int i = 0; i < 30; ++i) world.add(random_set_shape(rng, 0.6), "o");
  std::vector<CollisionShape<double>> probes;
  for (int i = 0; i < 20; ++i) probes.push_back(random_set_shape(rng, 0.6));
  ShapeSet<double> set;
  set.reserve(static_cast<std::size_t>(world.size()) + 1);
  REQUIRE(set.capacity() >= 31);
  long found = 0, count = 0;
  {
    test::AllocScope scope;
    for (int round = 0; round < 20; ++round) {
      set.clear();
      set.add_near(world, BoundingSphere<double>{probes[static_cast<std::size_t>(round)].bound.center, 0.5}, 0.0);
      set.add(probes[static_cast<std::size_t>(round)], -2);
      for (const auto& probe : probes) found += set.first_within(probe, 0.01) >= 0;
    }
    count = scope.count();
  }
  REQUIRE(count == 0);
  CHECK(found > 20);  // at least every round's own probe
}
