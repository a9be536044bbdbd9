#include <catch2/catch.hpp>

#include <cmath>

#include <toorad/body/wheelchair.hpp>
#include <toorad/core/random.hpp>

#include "body/body_test_support.hpp"
#include "support/alloc_guard.hpp"

using namespace toorad;
using toorad::test::deg;
using toorad::test::pose_of;
using A = ArmAngles<double>;

TEST_CASE("body: arm and wheelchair collisions built by hand", "[body]") {
  const Wheelchair<double> chair;
  for (Side side : {Side::Left, Side::Right}) {
    CAPTURE(to_string(side));
    // arm held forward or out to the side, forearm horizontal: clear of the chair
    REQUIRE_FALSE(check_wheelchair_collision(chair, pose_of(side, A(0, 0, deg(90), 0))).colliding);
    REQUIRE_FALSE(check_wheelchair_collision(chair, pose_of(side, A(deg(80), 0, 0, deg(10)))).colliding);
    REQUIRE_FALSE(check_wheelchair_collision(chair, pose_of(side, A(0, 0, deg(30), deg(60)))).colliding);
    // hanging straight down, the forearm passes through the seat board (as in the authors' model)
    const auto hanging = check_wheelchair_collision(chair, pose_of(side, A()));
    REQUIRE(hanging.colliding);
    REQUIRE(hanging.chair_part == WheelchairPart::Seat);
    // slightly abducted and bent down onto the armrest
    const auto armrest = check_wheelchair_collision(chair, pose_of(side, A(deg(20), 0, deg(0), deg(80))));
    REQUIRE(armrest.colliding);
    REQUIRE(armrest.chair_part == (side == Side::Left ? WheelchairPart::LeftArmrest : WheelchairPart::RightArmrest));
    REQUIRE(armrest.penetration > 0);
  }
}

TEST_CASE("body: wheelchair dimensions are validated", "[body]") {
  WheelchairDimensions<double> d;
  d.seat_size_m.y() = -0.46;
  REQUIRE_THROWS_WITH(Wheelchair<double>(d), Catch::Contains("wheelchair.seat.size"));
  WheelchairDimensions<double> w;
  w.wheel_radius_m = std::nan("");
  REQUIRE_THROWS_WITH(Wheelchair<double>(w), Catch::Contains("wheelchair.wheel.radius = nan"));
}

TEST_CASE("body: the wheelchair check allocates nothing", "[body][alloc]") {
  const Wheelchair<double> chair;
  const ArmPose<double> pose = pose_of(Side::Left, A(deg(20), 0, deg(30), deg(70)));
  int hits = 0;
  long count = 0;
  {
    test::AllocScope scope;
    for (int i = 0; i < 100; ++i) hits += check_wheelchair_collision(chair, pose).colliding;
    count = scope.count();
  }
  REQUIRE(count == 0);
  REQUIRE((hits == 0 || hits == 100));
}

TEST_CASE("body: first-contact wheelchair check agrees with the full check", "[body][property]") {
  const Wheelchair<double> chair;
  Rng rng(21);
  int colliding = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const A a = toorad::test::random_arm_config(rng);
    const auto pose = pose_of(trial % 2 ? Side::Left : Side::Right, a);
    const bool full = check_wheelchair_collision(chair, pose).colliding;
    REQUIRE(check_wheelchair_collision(chair, pose, 0.0, ContactDetail::FirstContact).colliding == full);
    colliding += full;
  }
  REQUIRE(colliding > 100);
  REQUIRE(colliding < 2900);
}
