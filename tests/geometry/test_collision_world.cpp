#include <catch2/catch.hpp>

#include <cmath>

#include <toorad/core/random.hpp>
#include <toorad/geometry/collision_world.hpp>

#include "geometry/geometry_test_support.hpp"

using namespace toorad;
using V3 = Vec<double, 3>;

TEST_CASE("geometry: shapes_within agrees with the exact distances for every pair kind", "[geometry]") {
  Rng rng(67);
  auto point = [&](double s) { return V3{rng.uniform(-s, s), rng.uniform(-s, s), rng.uniform(-s, s)}; };
  auto random_shape = [&](int kind) {
    if (kind == 0) {
      const V3 p = point(0.35);
      return CollisionShape<double>::of(
          TaperedCapsule<double>{p, V3(p + point(0.3)), rng.uniform(0, 0.1), rng.uniform(0, 0.1)});
    }
    if (kind == 1) {
      OrientedBox<double> b;
      b.X_WB.linear() = Eigen::AngleAxisd{rng.uniform(0, 3), V3(point(1).normalized())}.toRotationMatrix();
      b.X_WB.translation() = point(0.35);
      b.half_size = V3{rng.uniform(0.01, 0.2), rng.uniform(0.01, 0.2), rng.uniform(0.01, 0.2)};
      return CollisionShape<double>::of(b);
    }
    return CollisionShape<double>::of(test::random_cylinder(rng, 0.35, 0.02, 0.2, 0, 0.3));
  };
  auto distance = [](const CollisionShape<double>& a, const CollisionShape<double>& b) {
    using K = CollisionShape<double>::Kind;
    if (a.kind == K::Capsule && b.kind == K::Capsule) return capsule_capsule_distance(a.capsule, b.capsule);
    if (a.kind == K::Capsule && b.kind == K::Box)
      return capsule_convex_distance(a.capsule, [&](const V3& p, V3* g) { return box_signed_distance(b.box, p, g); });
    if (a.kind == K::Capsule && b.kind == K::Cylinder)
      return capsule_convex_distance(a.capsule,
                                     [&](const V3& p, V3* g) { return cylinder_signed_distance(b.cylinder, p, g); });
    // GJK pairs: an overlap is distance 0; count it as −1 so that `d < margin` holds for margin 0.
    auto gjk = [](const ConvexDistance<double>& r) { return r.overlapping ? -1.0 : r.distance; };
    if (a.kind == K::Box && b.kind == K::Box) return gjk(convex_distance(a.box, b.box));
    if (a.kind == K::Box) return gjk(convex_distance(a.box, b.cylinder));
    return gjk(convex_distance(a.cylinder, b.cylinder));
  };
  int near = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int ka = static_cast<int>(rng.uniform_int(3)),
              kb = ka + static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(3 - ka)));
    const CollisionShape<double> a = random_shape(ka), b = random_shape(kb);
    const double margin = trial % 3 == 0 ? 0.0 : rng.uniform(0, 0.05);
    const double d = distance(a, b);
    if (std::abs(d - margin) < 1e-7) continue;  // too close to call
    INFO("trial " << trial << " kinds " << ka << kb << " d " << d);
    CHECK(shapes_within(a, b, margin) == (d < margin));
    CHECK(shapes_within(b, a, margin) == (d < margin));
    near += d < margin;
  }
  CHECK(near > 300);
  CollisionWorld<double> world;
  world.add(CollisionShape<double>::of(TaperedCapsule<double>{V3(5, 0, 0), V3(5, 0, 1), 0.1, 0.1}), "far");
  world.add(CollisionShape<double>::of(make_axis_aligned_box(V3(0, 0, 0), V3(1, 1, 1))), "box");
  world.add(CollisionShape<double>::of(TaperedCapsule<double>{V3(0, 0, 0), V3(0, 0, 0), 0.2, 0.2}), "ball");
  const auto probe = CollisionShape<double>::of(TaperedCapsule<double>{V3(0.2, 0, 0), V3(0.2, 0, 0), 0.1, 0.1});
  CHECK(first_collision(world, probe) == 1);
  // Overlapping boxes at margin 0 (GJK reports distance 0 for an overlap).
  const auto box_probe = CollisionShape<double>::of(make_axis_aligned_box(V3(0.4, 0, 0), V3(0.3, 0.3, 0.3)));
  CHECK(shapes_within(world.shape(1), box_probe, 0.0));
  CHECK(world.name(1) == "box");
  CHECK(first_collision(world,
                        CollisionShape<double>::of(TaperedCapsule<double>{V3(3, 3, 3), V3(3, 3, 3), 0.1, 0.1})) == -1);
}

TEST_CASE("geometry: shape_signed_distance is each kind's own signed distance", "[geometry]") {
  Rng rng(68);
  const auto capsule = CollisionShape<double>::of(TaperedCapsule<double>{V3(0, 0, 0), V3(0, 0, 0.4), 0.1, 0.05});
  const auto box = CollisionShape<double>::of(make_axis_aligned_box(V3(1, 0, 0), V3(0.2, 0.4, 0.6)));
  const auto cylinder = CollisionShape<double>::of(make_cylinder(V3(0, 1, 0), V3(0, 1, 0), 0.3, 0.05));
  for (int trial = 0; trial < 200; ++trial) {
    const V3 p(rng.uniform(-1, 2), rng.uniform(-1, 2), rng.uniform(-1, 1));
    V3 g, g_own;
    CHECK(shape_signed_distance(capsule, p, &g) == capsule_signed_distance(capsule.capsule, p, &g_own));
    CHECK(g == g_own);
    CHECK(shape_signed_distance(box, p, &g) == box_signed_distance(box.box, p, &g_own));
    CHECK(g == g_own);
    CHECK(shape_signed_distance(cylinder, p, &g) == cylinder_signed_distance(cylinder.cylinder, p, &g_own));
    CHECK(g == g_own);
  }
  // Inside is negative: the box's centre is half its smallest size deep.
  CHECK(shape_signed_distance(box, V3(1, 0, 0)) == Approx(-0.1));
}
