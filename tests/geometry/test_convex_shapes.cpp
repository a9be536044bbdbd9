#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/distance.h>

#include <toorad/core/random.hpp>
#include <toorad/geometry/box.hpp>
#include <toorad/geometry/capsule_convex_distance.hpp>
#include <toorad/geometry/cylinder.hpp>

#include "geometry/geometry_test_support.hpp"
#include "support/alloc_guard.hpp"

using namespace toorad;
using V3 = Vec<double, 3>;
using toorad::test::fcl_pose;
using toorad::test::random_cylinder;
using toorad::test::random_point;

namespace {
// Independent formulas: the closest point of a box is the clamped point (outside); inside, the
// depth is the smallest distance to a face. Likewise for the cylinder in (ρ, z).
double box_reference(const OrientedBox<double>& b, const V3& p) {
  const V3 q = b.X_WB.inverse() * p;
  const V3 clamped = q.cwiseMax(-b.half_size).cwiseMin(b.half_size);
  if (clamped != q) return (q - clamped).norm();
  return -(b.half_size - q.cwiseAbs()).minCoeff();
}
double cylinder_reference(const Cylinder<double>& c, const V3& p) {
  const double z = (p - c.center).dot(c.axis), rho = ((p - c.center) - z * c.axis).norm();
  const double zc = std::clamp(z, -c.length / 2, c.length / 2), rc = std::min(rho, c.radius);
  if (zc != z || rc != rho) return std::hypot(rho - rc, z - zc);
  return -std::min(c.radius - rho, c.length / 2 - std::abs(z));
}
template <class F>
V3 finite_difference(const F& f, const V3& p) {
  V3 g;
  for (int i = 0; i < 3; ++i) {
    V3 e = V3::Zero();
    e[i] = 1e-7;
    g[i] = (f(V3(p + e)) - f(V3(p - e))) / 2e-7;
  }
  return g;
}
}  // namespace

TEST_CASE("geometry: box and cylinder signed distances match reference formulas and gradients",
          "[geometry][property]") {
  Rng rng(11);
  for (int trial = 0; trial < 2000; ++trial) {
    const OrientedBox<double> box = toorad::test::random_box(rng, 0.3, 0.02);
    const Cylinder<double> cyl = random_cylinder(rng, 0.3, 0.02, 0.3, 0.02, 0.5);
    const V3 p = random_point(rng, 0.6);
    V3 gb, gc;
    const double db = box_signed_distance(box, p, &gb), dc = cylinder_signed_distance(cyl, p, &gc);
    REQUIRE(db == Approx(box_reference(box, p)).margin(1e-12));
    REQUIRE(dc == Approx(cylinder_reference(cyl, p)).margin(1e-12));
    REQUIRE(gb.norm() == Approx(1.0));
    REQUIRE(gc.norm() == Approx(1.0));
    const V3 fb = finite_difference([&](const V3& x) { return box_signed_distance(box, x); }, p);
    const V3 fc = finite_difference([&](const V3& x) { return cylinder_signed_distance(cyl, x); }, p);
    if (std::abs(fb.norm() - 1) < 1e-5) REQUIRE((fb - gb).norm() < 1e-5);  // away from edges/medial planes
    if (std::abs(fc.norm() - 1) < 1e-5) REQUIRE((fc - gc).norm() < 1e-5);
  }
}

TEST_CASE("geometry: capsule-convex distance equals the best ball over dense sampling", "[geometry][property]") {
  Rng rng(12);
  for (int trial = 0; trial < 300; ++trial) {
    TaperedCapsule<double> cap{random_point(rng, 0.6), random_point(rng, 0.6), rng.uniform(0.01, 0.1),
                               rng.uniform(0.01, 0.1)};
    const OrientedBox<double> box = toorad::test::random_box(rng, 0.3, 0.02);
    auto sdf = [&](const V3& p, V3* g) { return box_signed_distance(box, p, g); };
    const double ours = capsule_convex_distance(cap, sdf);
    double sampled = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 20000; ++i) {
      const double s = i / 20000.0;
      sampled = std::min(sampled, box_signed_distance(box, cap.center(s)) - cap.radius(s));
    }
    CAPTURE(trial);
    REQUIRE(ours <= sampled + 1e-12);  // never worse than a sampled ball
    REQUIRE(ours >= sampled - 1e-4);   // and within the sampling's resolution
  }
}

TEST_CASE("geometry: the convex minimum test decides exactly and stops early on clear cases", "[geometry][property]") {
  Rng rng(15);
  for (int trial = 0; trial < 2000; ++trial) {
    // φ(s) = k·|s − c|^p + m: minimum m at c (inside or outside [0, 1]), smooth (p = 2) or with a
    // kink (p = 1).
    const double c = rng.uniform(-0.3, 1.3), k = rng.uniform(0.01, 2.0), m = rng.uniform(-0.1, 0.1);
    const bool kink = trial % 3 == 0;
    int calls = 0;
    auto value_slope = [&](double s, double& slope) {
      ++calls;
      const double u = s - c;
      slope = kink ? (u > 0 ? k : (u < 0 ? -k : 0.0)) : 2 * k * u;
      return kink ? k * std::abs(u) + m : k * u * u + m;
    };
    const double cc = std::clamp(c, 0.0, 1.0);
    const double minimum = kink ? k * std::abs(cc - c) + m : k * (cc - c) * (cc - c) + m;
    for (const double gap : {1e-9, 1e-6, 0.05}) {
      CAPTURE(trial, c, k, m, gap);
      calls = 0;
      REQUIRE(convex_minimum_below(value_slope, minimum + gap));
      REQUIRE(calls <= 102);
      calls = 0;
      REQUIRE_FALSE(convex_minimum_below(value_slope, minimum - gap));
      REQUIRE(calls <= 102);
    }
    calls = 0;
    REQUIRE_FALSE(convex_minimum_below(value_slope, minimum - 1.0));  // far below: the end tangents decide
    REQUIRE(calls <= 3);
  }
}

TEST_CASE("geometry: capsule-convex proximity test agrees with the distance at and near the margin",
          "[geometry][property]") {
  Rng rng(16);
  int near = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const TaperedCapsule<double> cap{random_point(rng, 0.6), random_point(rng, 0.6), rng.uniform(0.0, 0.1),
                                     rng.uniform(0.0, 0.1)};
    const OrientedBox<double> box = toorad::test::random_box(rng, 0.3, 0.02);
    const Cylinder<double> cyl = random_cylinder(rng, 0.3, 0.02, 0.3, 0.02, 0.5);
    auto box_sdf = [&](const V3& p, V3* g) { return box_signed_distance(box, p, g); };
    auto cyl_sdf = [&](const V3& p, V3* g) { return cylinder_signed_distance(cyl, p, g); };
    const double d_box = capsule_convex_distance(cap, box_sdf), d_cyl = capsule_convex_distance(cap, cyl_sdf);
    const double margin = rng.uniform(0.0, 0.05);
    CAPTURE(trial, d_box, d_cyl, margin);
    REQUIRE(capsule_convex_within(cap, box_sdf, margin) == (d_box < margin));
    REQUIRE(capsule_convex_within(cap, cyl_sdf, margin) == (d_cyl < margin));
    // Thresholds a hair either side of the distance (the search locates it to ~1e-12 m).
    for (const double gap : {1e-9, 1e-6}) {
      REQUIRE(capsule_convex_within(cap, box_sdf, d_box + gap));
      REQUIRE_FALSE(capsule_convex_within(cap, box_sdf, d_box - gap));
      REQUIRE(capsule_convex_within(cap, cyl_sdf, d_cyl + gap));
      REQUIRE_FALSE(capsule_convex_within(cap, cyl_sdf, d_cyl - gap));
    }
    near += std::abs(d_box - margin) < 0.01;
  }
  REQUIRE(near > 100);
}

TEST_CASE("geometry: capsule-box and capsule-cylinder distances agree with FCL", "[geometry][oracle]") {
  Rng rng(13);
  fcl::DistanceRequestd request;
  request.distance_tolerance = 1e-9;  // GJK pairs: the default 1e-6 is ~1e-3 off in the worst case
  int separated = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const V3 p0 = random_point(rng, 0.7);
    const TaperedCapsule<double> cap{p0, V3(p0 + random_point(rng, 0.3)), 0.05, 0.05};
    const OrientedBox<double> box = toorad::test::random_box(rng, 0.3, 0.02);
    const Cylinder<double> cyl = random_cylinder(rng, 0.3, 0.05, 0.3, 0.05, 0.4);
    const double ours_box =
        capsule_convex_distance(cap, [&](const V3& p, V3* g) { return box_signed_distance(box, p, g); });
    const double ours_cyl =
        capsule_convex_distance(cap, [&](const V3& p, V3* g) { return cylinder_signed_distance(cyl, p, g); });
    const fcl::Capsuled fcap(0.05, (cap.p1 - cap.p0).norm());
    const fcl::Boxd fbox(2 * box.half_size);
    const fcl::Cylinderd fcyl(cyl.radius, cyl.length);
    fcl::DistanceResultd result;
    result.clear();
    const double fcl_box = fcl::distance(&fcap, fcl_pose(cap), &fbox, fcl::Transform3d(box.X_WB), request, result);
    result.clear();
    const double fcl_cyl = fcl::distance(&fcap, fcl_pose(cap), &fcyl, fcl_pose(cyl), request, result);
    if (ours_box > 1e-3) {
      ++separated;
      REQUIRE(ours_box == Approx(fcl_box).margin(1e-5));
    } else {
      REQUIRE(fcl_box <= 1e-3 + 1e-5);  // FCL reports ≤ 0 (or −1) for overlaps: agree on the side
    }
    if (ours_cyl > 1e-3) REQUIRE(ours_cyl == Approx(fcl_cyl).margin(1e-5));
  }
  REQUIRE(separated > 200);
}

TEST_CASE("geometry: box and cylinder constructors validate", "[geometry]") {
  REQUIRE_THROWS_WITH(make_axis_aligned_box<double>(V3::Zero(), V3(0.1, -0.2, 0.3), "seat"),
                      Catch::Contains("seat.size = (0.1, -0.2, 0.3)"));
  REQUIRE_THROWS_WITH(make_cylinder<double>(V3::Zero(), V3::Zero(), 0.3, 0.06, "wheel"), Catch::Contains("wheel.axis"));
  REQUIRE_THROWS_WITH(make_cylinder<double>(V3::Zero(), V3::UnitY(), std::nan(""), 0.06, "wheel"),
                      Catch::Contains("wheel.radius = nan"));
}

TEST_CASE("geometry: convex-shape queries allocate nothing", "[geometry][alloc]") {
  Rng rng(14);
  const OrientedBox<double> box = toorad::test::random_box(rng, 0.3, 0.02);
  const Cylinder<double> cyl = make_cylinder(V3::Zero().eval(), V3::UnitY().eval(), 0.3, 0.06);
  const TaperedCapsule<double> cap{V3(0.5, 0, 0), V3(0.5, 0.3, 0.2), 0.03, 0.02};
  double sink = 0;
  long count = 0;
  {
    test::AllocScope scope;
    for (int i = 0; i < 100; ++i) {
      sink += capsule_convex_distance(cap, [&](const V3& p, V3* g) { return box_signed_distance(box, p, g); });
      sink += capsule_convex_distance(cap, [&](const V3& p, V3* g) { return cylinder_signed_distance(cyl, p, g); });
    }
    count = scope.count();
  }
  REQUIRE(count == 0);
  REQUIRE(std::isfinite(sink));
}
