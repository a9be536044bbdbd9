#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <toorad/core/random.hpp>
#include <toorad/geometry/segment_distance.hpp>

#include "geometry/geometry_test_support.hpp"

using V3 = toorad::Vec<double, 3>;
using toorad::test::random_point;

namespace {
// Brute force: dense grid over (s, t), then a local refinement on a finer grid around the best.
double brute_force_distance(const V3& p0, const V3& p1, const V3& q0, const V3& q1) {
  double best = std::numeric_limits<double>::infinity(), bs = 0, bt = 0;
  const int n = 200;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double s = double(i) / n, t = double(j) / n;
      const double d = (p0 + s * (p1 - p0) - q0 - t * (q1 - q0)).squaredNorm();
      if (d < best) best = d, bs = s, bt = t;
    }
  for (int i = -100; i <= 100; ++i)
    for (int j = -100; j <= 100; ++j) {
      const double s = std::clamp(bs + i * 1e-4 / 2, 0.0, 1.0), t = std::clamp(bt + j * 1e-4 / 2, 0.0, 1.0);
      best = std::min(best, (p0 + s * (p1 - p0) - q0 - t * (q1 - q0)).squaredNorm());
    }
  return std::sqrt(best);
}
}  // namespace

TEST_CASE("geometry: segment-segment distance matches brute force on random segments", "[geometry][property]") {
  toorad::Rng rng(31);
  for (int trial = 0; trial < 300; ++trial) {
    const V3 p0 = random_point(rng, 1.0), p1 = random_point(rng, 1.0), q0 = random_point(rng, 1.0),
             q1 = random_point(rng, 1.0);
    const auto c = toorad::closest_points_segment_segment(p0, p1, q0, q1);
    REQUIRE(c.s >= 0);
    REQUIRE(c.s <= 1);
    REQUIRE(c.t >= 0);
    REQUIRE(c.t <= 1);
    const double d = std::sqrt(c.distance_sq);
    const double brute = brute_force_distance(p0, p1, q0, q1);
    REQUIRE(d <= brute + 1e-12);  // never worse than any sampled pair
    REQUIRE(d >= brute - 2e-4);   // refinement grid spacing bounds the brute force's own error
    // the reported points realize the reported distance
    REQUIRE((p0 + c.s * (p1 - p0) - q0 - c.t * (q1 - q0)).squaredNorm() == Approx(c.distance_sq).margin(1e-15));
  }
}

TEST_CASE("geometry: segment distance handles parallel and degenerate segments", "[geometry]") {
  const V3 o = V3::Zero(), x = V3::UnitX(), y = V3::UnitY();
  // parallel, overlapping in projection: distance is the offset
  auto c = toorad::closest_points_segment_segment(o, x, V3(0.5, 0.3, 0), V3(1.5, 0.3, 0));
  REQUIRE(std::sqrt(c.distance_sq) == Approx(0.3).epsilon(1e-15));
  // parallel, disjoint in projection
  c = toorad::closest_points_segment_segment(o, x, V3(2, 0.3, 0), V3(3, 0.3, 0));
  REQUIRE(std::sqrt(c.distance_sq) == Approx(std::hypot(1.0, 0.3)).epsilon(1e-15));
  // anti-parallel, collinear, overlapping
  c = toorad::closest_points_segment_segment(o, x, V3(0.8, 0, 0), V3(-0.2, 0, 0));
  REQUIRE(c.distance_sq == 0.0);
  // nearly parallel
  c = toorad::closest_points_segment_segment(o, x, V3(0, 0.1, 0), V3(1, 0.1 + 1e-9, 0));
  REQUIRE(std::sqrt(c.distance_sq) == Approx(0.1).epsilon(1e-8));
  // both zero length
  c = toorad::closest_points_segment_segment(o, o, y, y);
  REQUIRE(c.distance_sq == 1.0);
  // one zero length (a point) against a segment, either order
  c = toorad::closest_points_segment_segment(V3(0.25, 2, 0), V3(0.25, 2, 0), o, x);
  REQUIRE(c.distance_sq == Approx(4.0));
  REQUIRE(c.t == Approx(0.25));
  c = toorad::closest_points_segment_segment(o, x, V3(-1, 1, 0), V3(-1, 1, 0));
  REQUIRE(c.distance_sq == Approx(2.0));
  REQUIRE(c.s == 0.0);
  // crossing segments
  c = toorad::closest_points_segment_segment(V3(-1, 0, 0), V3(1, 0, 0), V3(0, -1, 0.5), V3(0, 1, 0.5));
  REQUIRE(std::sqrt(c.distance_sq) == Approx(0.5));
  REQUIRE(c.s == Approx(0.5));
  REQUIRE(c.t == Approx(0.5));
  // point–segment parameter
  REQUIRE(toorad::closest_segment_parameter(V3(0.3, 1, 0), o, x) == Approx(0.3));
  REQUIRE(toorad::closest_segment_parameter(V3(-3, 1, 0), o, x) == 0.0);
  REQUIRE(toorad::closest_segment_parameter(V3(3, 1, 0), o, o) == 0.0);
}
