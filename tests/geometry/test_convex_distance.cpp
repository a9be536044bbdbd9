#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/distance.h>

#include <toorad/core/random.hpp>
#include <toorad/geometry/capsule.hpp>
#include <toorad/geometry/capsule_convex_distance.hpp>
#include <toorad/geometry/convex_distance.hpp>

#include "geometry/geometry_test_support.hpp"
#include "support/alloc_guard.hpp"

using namespace toorad;
using V3 = Vec<double, 3>;
using toorad::test::fcl_pose;
using toorad::test::random_box;
using toorad::test::random_cylinder;
using toorad::test::random_point;

namespace {
std::array<V3, 8> corners(const OrientedBox<double>& b) {
  std::array<V3, 8> c;
  for (int i = 0; i < 8; ++i)
    c[static_cast<std::size_t>(i)] =
        b.X_WB * V3(b.half_size.cwiseProduct(V3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1)));
  return c;
}
// Exact box–box distance from features: the closest points of two separated boxes lie on an edge of
// at least one of them, so the distance is the least segment-to-box distance over all 24 edges
// (each an exact convex line search on the other box's signed distance; ≤ 0 when they overlap).
double box_box_reference(const OrientedBox<double>& a, const OrientedBox<double>& b) {
  double best = 1e300;
  for (const auto* pair : {&a, &b}) {
    const OrientedBox<double>& from = *pair;
    const OrientedBox<double>& to = pair == &a ? b : a;
    const auto c = corners(from);
    for (int i = 0; i < 8; ++i)
      for (int bit = 1; bit < 8; bit <<= 1) {
        if (i & bit) continue;
        const TaperedCapsule<double> edge{c[static_cast<std::size_t>(i)], c[static_cast<std::size_t>(i | bit)], 0, 0};
        best = std::min(
            best, capsule_convex_distance(edge, [&](const V3& p, V3* g) { return box_signed_distance(to, p, g); }));
      }
  }
  return best;
}
}  // namespace

TEST_CASE("geometry: GJK box–box distance equals the exact feature distance", "[geometry][gjk]") {
  Rng rng(41);
  int separated = 0, overlapping = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const OrientedBox<double> a = random_box(rng, 0.6), b = random_box(rng, 0.6);
    const double reference = box_box_reference(a, b);
    const ConvexDistance<double> d = convex_distance(a, b);
    INFO("trial " << trial << " reference " << reference << " gjk " << d.distance);
    if (reference > 1e-7) {
      ++separated;
      CHECK_FALSE(d.overlapping);
      CHECK(d.distance >= reference - 1e-12);  // an upper bound …
      CHECK(d.distance <= reference + 1e-9);   // … within the tolerance
    } else if (reference < -1e-7) {
      ++overlapping;
      CHECK(d.distance == 0);
      CHECK(d.overlapping);
    }
    CHECK(d.iterations < 128);
    // Symmetric in its arguments.
    CHECK(convex_distance(b, a).distance == Approx(d.distance).margin(2e-9));
  }
  CHECK(separated > 1000);
  CHECK(overlapping > 400);
}

TEST_CASE("geometry: GJK agrees with the closed forms for capsules and boxes and cylinders", "[geometry][gjk]") {
  Rng rng(43);
  int separated = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const V3 p0 = random_point(rng, 0.8);
    const TaperedCapsule<double> cap{p0, V3(p0 + random_point(rng, 0.4)), rng.uniform(0, 0.1), rng.uniform(0, 0.1)};
    const TaperedCapsule<double> other{random_point(rng, 0.8), random_point(rng, 0.8), rng.uniform(0, 0.1),
                                       rng.uniform(0, 0.1)};
    const OrientedBox<double> box = random_box(rng, 0.3);
    const Cylinder<double> cyl = random_cylinder(rng, 0.3, 0.05, 0.3, 0.01, 0.4);
    const double cap_cap = capsule_capsule_distance(cap, other);
    const double cap_box =
        capsule_convex_distance(cap, [&](const V3& p, V3* g) { return box_signed_distance(box, p, g); });
    const double cap_cyl =
        capsule_convex_distance(cap, [&](const V3& p, V3* g) { return cylinder_signed_distance(cyl, p, g); });
    INFO("trial " << trial);
    for (const auto& [exact, gjk] :
         {std::pair{cap_cap, convex_distance(cap, other)}, std::pair{cap_box, convex_distance(cap, box)},
          std::pair{cap_cyl, convex_distance(cap, cyl)}}) {
      if (exact > 1e-6) {
        ++separated;
        CHECK(gjk.distance == Approx(exact).margin(2e-9));
      } else if (exact < -1e-6) {
        CHECK(gjk.overlapping);
      }
    }
  }
  CHECK(separated > 2000);
}

TEST_CASE("geometry: GJK box–cylinder distance agrees with FCL", "[geometry][gjk]") {
  Rng rng(47);
  fcl::DistanceRequestd request;
  request.distance_tolerance = 1e-9;
  int separated = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const OrientedBox<double> box = random_box(rng, 0.5);
    const Cylinder<double> cyl = random_cylinder(rng, 0.5, 0.05, 0.3, 0.01, 0.4);
    const fcl::Boxd fbox(2 * box.half_size);
    const fcl::Cylinderd fcyl(cyl.radius, cyl.length);
    fcl::DistanceResultd result;
    result.clear();
    const double reference = fcl::distance(&fbox, fcl::Transform3d(box.X_WB), &fcyl, fcl_pose(cyl), request, result);
    const ConvexDistance<double> d = convex_distance(box, cyl);
    INFO("trial " << trial << " fcl " << reference << " gjk " << d.distance);
    if (reference > 1e-4) {
      ++separated;
      CHECK(d.distance == Approx(reference).margin(1e-5));  // FCL 0.7's own GJK accuracy
    } else if (reference < -1e-4) {
      CHECK(d.distance < 1e-4);
    }
  }
  CHECK(separated > 300);
}

TEST_CASE("geometry: support points lie on their shape also for directions along a cylinder axis", "[geometry][gjk]") {
  // Found by the FCL comparison: for d anti-parallel to the axis up to rounding, the radial part is
  // noise with an axial component, which once normalized moved the support point off the cylinder.
  Rng rng(59);
  for (int trial = 0; trial < 2000; ++trial) {
    const Cylinder<double> cyl = random_cylinder(rng, 0.5, 0.05, 0.3, 0.0, 0.4);
    const double scale = rng.uniform(0.1, 2);
    for (const V3& d :
         {V3(scale * cyl.axis), V3(-scale * cyl.axis), V3(scale * cyl.axis + 1e-17 * random_point(rng, 1)),
          V3(-scale * cyl.axis + 1e-12 * random_point(rng, 1)), random_point(rng, 1)}) {
      INFO("trial " << trial);
      CHECK(std::abs(cylinder_signed_distance(cyl, support_point(cyl, d))) < 1e-12);
    }
    const OrientedBox<double> box = random_box(rng, 0.5);
    CHECK(std::abs(box_signed_distance(box, support_point(box, random_point(rng, 1)))) < 1e-12);
  }
}

TEST_CASE("geometry: GJK on touching and degenerate shapes", "[geometry][gjk]") {
  const OrientedBox<double> unit = make_axis_aligned_box(V3(0, 0, 0), V3(1, 1, 1));
  // Face to face at 0.25, edge to edge, and exactly touching.
  CHECK(convex_distance(unit, make_axis_aligned_box(V3(1.25, 0, 0), V3(1, 1, 1))).distance ==
        Approx(0.25).margin(1e-12));
  CHECK(convex_distance(unit, make_axis_aligned_box(V3(1.1, 1.1, 0), V3(1, 1, 1))).distance ==
        Approx(0.1 * std::sqrt(2.0)).margin(1e-12));
  const ConvexDistance<double> touching = convex_distance(unit, make_axis_aligned_box(V3(1, 0.3, 0.2), V3(1, 1, 1)));
  CHECK(touching.distance <= 1e-9);
  // Flat box (zero thickness) and a zero-length cylinder (a disc).
  const OrientedBox<double> sheet = make_axis_aligned_box(V3(0, 0, 2), V3(1, 1, 0));
  CHECK(convex_distance(unit, sheet).distance == Approx(1.5).margin(1e-12));
  const Cylinder<double> disc = make_cylinder(V3(0, 0, -1.5), V3(0, 0, 1), 0.3, 0.0);
  CHECK(convex_distance(unit, disc).distance == Approx(1.0).margin(1e-9));
  // A ball inside a box.
  CHECK(convex_distance(unit, TaperedCapsule<double>{V3(0.1, 0, 0), V3(0.1, 0, 0), 0.1, 0.1}).overlapping);
}

TEST_CASE("geometry: GJK allocates nothing", "[geometry][gjk][alloc]") {
  Rng rng(53);
  const OrientedBox<double> a = random_box(rng, 0.6), b = random_box(rng, 0.6);
  const Cylinder<double> cyl = make_cylinder(V3(1, 0, 0), V3(0, 1, 0), 0.3, 0.06);
  double sink = 0;
  long count = 0;
  {
    test::AllocScope scope;
    for (int i = 0; i < 100; ++i) sink += convex_distance(a, b).distance + convex_distance(a, cyl).distance;
    count = scope.count();
  }
  REQUIRE(count == 0);
  REQUIRE(std::isfinite(sink));
}
