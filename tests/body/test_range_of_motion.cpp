#include <catch2/catch.hpp>

#include <cmath>

#include <toorad/body/gravity_torque.hpp>
#include <toorad/body/range_of_motion.hpp>
#include <toorad/body/self_collision.hpp>

#include "body/body_test_support.hpp"
#include "support/alloc_guard.hpp"

using namespace toorad;
using toorad::test::deg;
using A = ArmAngles<double>;

namespace {
RomCheck<double> check(const RangeOfMotion<double>& rom, Side side, const A& a) {
  return check_range_of_motion(rom, a, toorad::test::pose_of(side, a));
}
}  // namespace

TEST_CASE("body: the range-of-motion box is inclusive and graded", "[body]") {
  const RangeOfMotion<double> rom;
  REQUIRE(check(rom, Side::Left, rom.lower).feasible);
  REQUIRE(check(rom, Side::Left, rom.upper).feasible);
  A below = rom.lower;
  below[2] -= deg(2);
  const auto r = check(rom, Side::Left, below);
  REQUIRE_FALSE(r.feasible);
  REQUIRE(r.first_violated == RomConstraint::Box);
  REQUIRE(r.violation == Approx(deg(2)));
  A above = rom.upper;
  above[3] += deg(1);
  above[0] += deg(3);
  REQUIRE(check(rom, Side::Right, above).violation == Approx(deg(4)));
}

TEST_CASE("body: upper arm not above horizontal", "[body]") {
  RangeOfMotion<double> rom;
  rom.max_upper_arm_elevation_rad = 0.0;
  REQUIRE(check(rom, Side::Left, A(deg(89), 0, 0, 0)).feasible);
  REQUIRE(check(rom, Side::Left, A(deg(90) - 1e-9, 0, 0, 0)).feasible);  // at the boundary
  const auto r = check(rom, Side::Left, A(deg(95), 0, 0, 0));
  REQUIRE_FALSE(r.feasible);
  REQUIRE(r.first_violated == RomConstraint::UpperArmElevation);
  REQUIRE(r.violations[std::size_t(RomConstraint::UpperArmElevation)] == Approx(deg(5)));
  REQUIRE(check(rom, Side::Right, A(0, 0, deg(100), 0)).violation == Approx(deg(10)));
}

TEST_CASE("body: forearm elevation window and minimum elbow flexion and heading", "[body]") {
  RangeOfMotion<double> rom;
  rom.forearm_elevation_tolerance_rad = deg(30);
  REQUIRE(check(rom, Side::Left, A(0, 0, 0, deg(90))).feasible);         // forearm horizontal
  REQUIRE(check(rom, Side::Left, A(0, 0, 0, deg(60) + 1e-9)).feasible);  // just inside 30° below
  REQUIRE(check(rom, Side::Left, A(0, 0, 0, deg(60) - 1e-6)).violation == Approx(1e-6).epsilon(1e-6));
  REQUIRE(check(rom, Side::Left, A(0, 0, 0, deg(50))).violation == Approx(deg(10)));
  REQUIRE(check(rom, Side::Left, A(0, 0, 0, deg(130))).violation == Approx(deg(10)));  // 40° above
  RangeOfMotion<double> elbow;
  elbow.min_elbow_flexion_rad = deg(30);
  REQUIRE(check(elbow, Side::Right, A(0, 0, deg(45), deg(30))).feasible);
  REQUIRE(check(elbow, Side::Right, A(0, 0, deg(45), deg(10))).violation == Approx(deg(20)));
  RangeOfMotion<double> heading;
  heading.upper_arm_heading_rad = std::make_pair(deg(30), deg(93));
  REQUIRE(check(heading, Side::Left, A(deg(90), 0, 0, 0)).feasible);     // straight out: 90°
  REQUIRE(check(heading, Side::Right, A(deg(90), 0, 0, 0)).feasible);    // mirrored
  const auto forward = check(heading, Side::Left, A(0, 0, deg(90), 0));  // straight ahead: 0°
  REQUIRE(forward.first_violated == RomConstraint::Heading);
  REQUIRE(forward.violation == Approx(deg(30)));
  REQUIRE(check(heading, Side::Left, A()).feasible);  // hanging: undefined, not checked
}

TEST_CASE("body: elbow range coupled to shoulder elevation interpolates its table", "[body]") {
  RangeOfMotion<double> rom;
  rom.elbow_coupling = {{deg(-90), deg(0), deg(135)}, {deg(0), deg(20), deg(100)}, {deg(10), deg(40), deg(90)}};
  validate_range_of_motion(rom);
  // upper arm horizontal (elevation 0): a3 ∈ [20°, 100°]
  REQUIRE(check(rom, Side::Left, A(deg(90), 0, 0, deg(20))).feasible);
  REQUIRE(check(rom, Side::Left, A(deg(90), 0, 0, deg(15))).violation == Approx(deg(5)).margin(1e-9));
  // elevation 5° (a0 = 95°): halfway, [30°, 95°]
  REQUIRE(check(rom, Side::Left, A(deg(95), 0, 0, deg(25))).violation == Approx(deg(5)).margin(1e-9));
  REQUIRE(check(rom, Side::Left, A(deg(95), 0, 0, deg(97))).violation == Approx(deg(2)).margin(1e-9));
  // above the table: held at the last point
  REQUIRE(check(rom, Side::Left, A(deg(100), 0, 0, deg(35))).violation == Approx(deg(5)).margin(1e-9));
  // hanging (elevation −90°): [0°, 135°]
  REQUIRE(check(rom, Side::Left, A(0, 0, 0, deg(120))).feasible);
}

TEST_CASE("body: range-of-motion validation names the bad field", "[body]") {
  RangeOfMotion<double> rom;
  rom.upper[3] = deg(-5);
  REQUIRE_THROWS_WITH(validate_range_of_motion(rom, "arms.left.rom"), Catch::Contains("arms.left.rom.a3.max: "));
  RangeOfMotion<double> coupling;
  coupling.elbow_coupling = {{0.1, 0, 1}, {0.05, 0, 1}};
  REQUIRE_THROWS_WITH(validate_range_of_motion(coupling), Catch::Contains("elbow_coupling[1].upper_arm_elevation"));
  RangeOfMotion<double> tolerance;
  tolerance.forearm_elevation_tolerance_rad = -0.1;
  REQUIRE_THROWS_AS(validate_range_of_motion(tolerance), InvalidArgument);
}

TEST_CASE("body: the per-configuration hot path allocates nothing", "[body][alloc]") {
  const HumanModel<double> model;
  RangeOfMotion<double> rom;
  rom.max_upper_arm_elevation_rad = 0.0;
  rom.forearm_elevation_tolerance_rad = deg(30);
  rom.elbow_coupling = {{deg(-90), 0, deg(135)}, {deg(0), deg(20), deg(100)}};
  double sink = 0;
  long count = 0;
  {
    test::AllocScope scope;
    ArmPose<double> pose;
    for (int i = 0; i < 200; ++i) {
      const A a(deg(i % 100), deg((i * 7) % 100), deg((i * 13) % 100), deg((i * 3) % 135));
      arm_forward_kinematics(model, pose, Side::Left, a);
      sink += check_self_collision(model, pose).penetration + check_range_of_motion(rom, a, pose).violation +
              torque_cost(model, pose);
    }
    count = scope.count();
  }
  REQUIRE(count == 0);
  REQUIRE(std::isfinite(sink));
}
