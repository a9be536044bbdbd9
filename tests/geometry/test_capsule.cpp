#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>

#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/distance.h>

#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/geometry/axis_frame.hpp>
#include <toorad/geometry/capsule.hpp>

#include "geometry/geometry_test_support.hpp"
#include "support/alloc_guard.hpp"

using V3 = toorad::Vec<double, 3>;
using toorad::test::random_point;
using TaperedCapsuleD = toorad::TaperedCapsule<double>;

namespace {

TaperedCapsuleD random_capsule(toorad::Rng& rng, bool tapered) {
  TaperedCapsuleD c;
  c.p0 = random_point(rng, 0.5);
  c.p1 = c.p0 + random_point(rng, 0.3);
  c.r0 = rng.uniform(0.02, 0.15);
  c.r1 = tapered ? rng.uniform(0.01, 0.15) : c.r0;
  return c;
}

// Oracle 1: FCL 0.7's capsule–capsule distance (equal radii only). FCL capsules are centred on their
// origin along local z with full length lz.
double fcl_distance(const TaperedCapsuleD& a, const TaperedCapsuleD& b) {
  auto to_fcl = [](const TaperedCapsuleD& c, fcl::Transform3d& X) {
    const V3 axis = c.p1 - c.p0;
    X = fcl::Transform3d::Identity();
    X.translation() = 0.5 * (c.p0 + c.p1);
    X.linear() = rotation_z_to(axis);
    return fcl::Capsuled(c.r0, axis.norm());
  };
  fcl::Transform3d Xa, Xb;
  const fcl::Capsuled ga = to_fcl(a, Xa), gb = to_fcl(b, Xb);
  fcl::DistanceRequestd request;  // default: closed form, not the signed GJK/EPA path
  fcl::DistanceResultd result;
  result.clear();
  return fcl::distance(&ga, Xa, &gb, Xb, request, result);
}

// Oracle 2 (tapered): nested golden-section search on the convex g(s, t) — a different algorithm
// from the library's closed-form-t + secant search.
double golden_min(const std::function<double(double)>& f) {
  const double r = (std::sqrt(5.0) - 1) / 2;
  double lo = 0, hi = 1, x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo), f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < 80; ++i) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - r * (hi - lo), f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + r * (hi - lo), f2 = f(x2);
    }
  }
  return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))});
}
double nested_golden_distance(const TaperedCapsuleD& a, const TaperedCapsuleD& b) {
  return golden_min([&](double s) {
    return golden_min([&](double t) { return (a.center(s) - b.center(t)).norm() - a.radius(s) - b.radius(t); });
  });
}

// Oracle 3 (point SDF inside): the depth of an interior point of a convex body is the minimum over
// unit directions n of h(n) − n·p, with the hull's support function h(n) = max(n·p0 + r0,
// n·p1 + r1). By symmetry the minimizing n lies in the plane of the axis and p: sample it densely.
double sampled_depth(const TaperedCapsuleD& c, const V3& p) {
  const V3 u = (c.p1 - c.p0).normalized();
  V3 radial = (p - c.p0) - (p - c.p0).dot(u) * u;
  radial = radial.norm() > 1e-12 ? V3(radial.normalized()) : V3(u.unitOrthogonal());
  auto gap = [&](double theta) {
    const V3 dir = std::cos(theta) * u + std::sin(theta) * radial;
    return std::max(dir.dot(c.p0) + c.r0, dir.dot(c.p1) + c.r1) - dir.dot(p);
  };
  // Dense sampling, then a ternary search in the bracketing interval: the minimum may sit at the
  // kink where both balls support the plane, where sampling alone is only first-order accurate.
  const int n = 20000;
  double best = std::numeric_limits<double>::infinity(), best_theta = 0;
  for (int i = 0; i < n; ++i) {
    const double theta = 2 * toorad::kPi * i / n, value = gap(theta);
    if (value < best) best = value, best_theta = theta;
  }
  double lo = best_theta - 2 * toorad::kPi / n, hi = best_theta + 2 * toorad::kPi / n;
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    (gap(m1) < gap(m2) ? hi : lo) = (gap(m1) < gap(m2) ? m2 : m1);
  }
  return std::min(best, gap(0.5 * (lo + hi)));
}

}  // namespace

TEST_CASE("geometry: equal-radius capsule distance agrees with FCL to 1e-12", "[geometry][oracle]") {
  toorad::Rng rng(1);
  int overlapping = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const TaperedCapsuleD a = random_capsule(rng, false), b = random_capsule(rng, false);
    const double ours = toorad::capsule_capsule_distance(a, b);
    const double theirs = fcl_distance(a, b);
    overlapping += ours < 0;
    REQUIRE(ours == Approx(theirs).margin(1e-12));
    REQUIRE(toorad::capsule_capsule_distance(b, a) == Approx(ours).margin(1e-14));
  }
  REQUIRE(overlapping > 50);  // both separated and overlapping pairs were covered
  REQUIRE(overlapping < 1950);
}

TEST_CASE("geometry: tapered capsule distance matches an independent search to 1e-12", "[geometry][property]") {
  toorad::Rng rng(2);
  for (int trial = 0; trial < 300; ++trial) {
    const TaperedCapsuleD a = random_capsule(rng, true), b = random_capsule(rng, true);
    toorad::CapsulePair<double> pair;
    const double ours = toorad::capsule_capsule_distance(a, b, &pair);
    const double oracle = nested_golden_distance(a, b);
    CAPTURE(trial, ours, oracle);
    REQUIRE(ours == Approx(oracle).margin(1e-12));
    REQUIRE(toorad::capsule_capsule_distance(b, a) == Approx(ours).margin(1e-12));
    // the witnesses are on the surfaces and realize the distance when apart
    if (ours > 1e-9) {
      REQUIRE((pair.point_b - pair.point_a).norm() == Approx(ours).epsilon(1e-9));
      REQUIRE(toorad::capsule_signed_distance(a, pair.point_a) == Approx(0.0).margin(1e-9));
      REQUIRE(toorad::capsule_signed_distance(b, pair.point_b) == Approx(0.0).margin(1e-9));
    }
  }
}

TEST_CASE("geometry: capsule distance in special configurations", "[geometry]") {
  // parallel equal capsules side by side
  const TaperedCapsuleD a{V3(0, 0, 0), V3(1, 0, 0), 0.1, 0.1};
  const TaperedCapsuleD b{V3(0, 0.5, 0), V3(1, 0.5, 0), 0.1, 0.1};
  REQUIRE(toorad::capsule_capsule_distance(a, b) == Approx(0.3));
  // a ball (zero length) against a tapered capsule, on the cone side: exact by the section formula
  const TaperedCapsuleD cone{V3(0, 0, 0), V3(1, 0, 0), 0.3, 0.1};
  const TaperedCapsuleD ball{V3(0.5, 1.0, 0), V3(0.5, 1.0, 0), 0.05, 0.05};
  REQUIRE(toorad::capsule_capsule_distance(cone, ball) ==
          Approx(toorad::capsule_signed_distance(cone, V3(0.5, 1.0, 0)) - 0.05).margin(1e-12));
  // one ball inside the other: the capsule is the big ball
  const TaperedCapsuleD nested{V3(0, 0, 0), V3(0.1, 0, 0), 0.5, 0.2};
  REQUIRE(toorad::capsule_capsule_distance(nested, ball) == Approx(std::hypot(0.5, 1.0) - 0.5 - 0.05).margin(1e-12));
  // touching
  const TaperedCapsuleD touching{V3(0, 0.2, 0), V3(1, 0.2, 0), 0.1, 0.1};
  REQUIRE(toorad::capsule_capsule_distance(a, touching) == Approx(0.0).margin(1e-15));
  // crossing axes: deeply overlapping, negative
  const TaperedCapsuleD crossing{V3(0.5, -1, 0), V3(0.5, 1, 0), 0.05, 0.2};
  REQUIRE(toorad::capsule_capsule_distance(a, crossing) < -0.1);
}

TEST_CASE("geometry: tapered capsule signed distance inside matches the support-function depth",
          "[geometry][property]") {
  toorad::Rng rng(3);
  int inside = 0;
  for (int trial = 0; trial < 400 && inside < 60; ++trial) {
    const TaperedCapsuleD c = random_capsule(rng, true);
    const V3 center = c.center(rng.uniform());
    const V3 p = center + random_point(rng, 0.1);
    const double ours = toorad::capsule_signed_distance(c, p);
    if (ours >= 0) continue;
    ++inside;
    CAPTURE(trial, ours);
    REQUIRE(-ours == Approx(sampled_depth(c, p)).margin(1e-9));
  }
  REQUIRE(inside >= 60);
}

TEST_CASE("geometry: signed distance outside equals the distance to a ball of the union", "[geometry][property]") {
  // Outside the hull, the SDF is min over s of |p − c(s)| − r(s) (a convex 1-D search).
  toorad::Rng rng(4);
  int outside = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const TaperedCapsuleD c = random_capsule(rng, true);
    const V3 p = random_point(rng, 0.8);
    const double ours = toorad::capsule_signed_distance(c, p);
    const double union_distance = golden_min([&](double s) { return (p - c.center(s)).norm() - c.radius(s); });
    if (union_distance > 0) {
      ++outside;
      REQUIRE(ours == Approx(union_distance).margin(1e-12));
    } else {
      REQUIRE(ours <= 1e-12);
    }
  }
  REQUIRE(outside > 300);
}

TEST_CASE("geometry: signed distance gradient is the finite-difference gradient", "[geometry][property]") {
  toorad::Rng rng(5);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const TaperedCapsuleD c = random_capsule(rng, true);
    const V3 p = random_point(rng, 0.8);
    V3 g;
    const double d = toorad::capsule_signed_distance(c, p, &g);
    REQUIRE(g.norm() == Approx(1.0).epsilon(1e-12));
    const double h = 1e-6;
    V3 fd;
    for (int i = 0; i < 3; ++i) {
      V3 e = V3::Zero();
      e[i] = h;
      fd[i] = (toorad::capsule_signed_distance(c, V3(p + e)) - toorad::capsule_signed_distance(c, V3(p - e))) / (2 * h);
    }
    // skip points within h of a region seam or the axis, where the SDF is not differentiable
    if (std::abs(fd.norm() - 1.0) > 1e-4) continue;
    ++checked;
    CAPTURE(trial, d);
    REQUIRE((fd - g).norm() < 1e-5);
  }
  REQUIRE(checked > 450);
}

TEST_CASE("geometry: overlap test agrees with the distance", "[geometry]") {
  toorad::Rng rng(6);
  for (int trial = 0; trial < 3000; ++trial) {
    const TaperedCapsuleD a = random_capsule(rng, true), b = random_capsule(rng, true);
    const double margin = rng.uniform(0.0, 0.05);
    const double d = toorad::capsule_capsule_distance(a, b);
    CAPTURE(trial, d, margin);
    REQUIRE(toorad::capsules_within(a, b, margin) == (d < margin));
    // Thresholds a hair either side of the distance (located to ~1e-12 m): the search decides them.
    for (const double gap : {1e-9, 1e-6}) {
      REQUIRE(toorad::capsules_within(a, b, d + gap));
      REQUIRE_FALSE(toorad::capsules_within(a, b, d - gap));
    }
  }
}

TEST_CASE("geometry: capsule construction validates its input", "[geometry]") {
  const double nan = std::nan("");
  REQUIRE_NOTHROW(toorad::make_tapered_capsule<double>(V3::Zero(), V3::UnitX(), 0.1, 0.0));
  REQUIRE_THROWS_WITH(toorad::make_tapered_capsule<double>(V3(nan, 0, 0), V3::UnitX(), 0.1, 0.1, "forearm"),
                      Catch::Contains("forearm.p0 = (nan, 0, 0)"));
  REQUIRE_THROWS_WITH(toorad::make_tapered_capsule<double>(V3::Zero(), V3::UnitX(), -0.1, 0.1, "forearm"),
                      Catch::Contains("forearm.r0 = -0.1"));
  REQUIRE_THROWS_AS(
      toorad::make_tapered_capsule<double>(V3::Zero(), V3::UnitX(), 0.1, std::numeric_limits<double>::infinity()),
      toorad::InvalidArgument);
}

TEST_CASE("geometry: capsule queries allocate nothing", "[geometry][alloc]") {
  toorad::Rng rng(7);
  std::vector<TaperedCapsuleD> caps;
  for (int i = 0; i < 64; ++i) caps.push_back(random_capsule(rng, i % 2 == 0));
  double sink = 0;
  long count = 0;
  {
    toorad::test::AllocScope scope;
    for (std::size_t i = 0; i + 1 < caps.size(); ++i) {
      V3 g;
      sink += toorad::capsule_capsule_distance(caps[i], caps[i + 1]);
      sink += toorad::capsule_signed_distance(caps[i], caps[i + 1].p0, &g);
      sink += toorad::capsules_within(caps[i], caps[i + 1], 0.01) ? 1.0 : 0.0;
    }
    count = scope.count();
  }
  REQUIRE(count == 0);
  REQUIRE(std::isfinite(sink));
}

TEST_CASE("geometry: capsule distance bounds enclose the distance", "[geometry][property]") {
  toorad::Rng rng(15);
  for (int trial = 0; trial < 2000; ++trial) {
    const bool tapered = trial % 2 == 0;
    const TaperedCapsuleD a = random_capsule(rng, tapered), b = random_capsule(rng, tapered);
    const auto bounds = toorad::capsule_distance_bounds(a, b);
    const double d = toorad::capsule_capsule_distance(a, b);
    REQUIRE(bounds.lower <= d + 1e-12);
    REQUIRE(bounds.upper >= d - 1e-12);
    if (!tapered) REQUIRE(bounds.lower == Approx(d).margin(1e-12));
  }
}
