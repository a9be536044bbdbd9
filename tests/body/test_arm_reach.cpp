#include <catch2/catch.hpp>

#include <cmath>

#include <toorad/body/arm_kinematics.hpp>
#include <toorad/body/arm_reach.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>

#include "body/body_test_support.hpp"

using namespace toorad;
using toorad::test::deg;
using V3 = Vec<double, 3>;
using A = ArmAngles<double>;

TEST_CASE("body: the minimum-jerk course starts and ends at rest", "[body][reach]") {
  CHECK(minimum_jerk(0.0) == 0);
  CHECK(minimum_jerk(1.0) == 1);
  CHECK(minimum_jerk(0.5) == Approx(0.5).margin(1e-15));
  CHECK(minimum_jerk(-1.0) == 0);
  CHECK(minimum_jerk(2.0) == 1);
  const double h = 1e-5;
  for (double tau : {0.0, 1.0}) {  // velocity and acceleration vanish at the ends
    const double v = (minimum_jerk(tau + h) - minimum_jerk(tau - h)) / (2 * h);
    CHECK(std::abs(v) < 1e-8);
  }
  double previous = 0;  // monotone, symmetric, peak speed 1.875 at the middle
  for (int k = 1; k <= 100; ++k) {
    const double tau = k / 100.0;
    CHECK(minimum_jerk(tau) >= previous);
    CHECK(minimum_jerk(tau) + minimum_jerk(1 - tau) == Approx(1).margin(1e-12));
    previous = minimum_jerk(tau);
  }
  CHECK((minimum_jerk(0.5 + h) - minimum_jerk(0.5 - h)) / (2 * h) == Approx(1.875).epsilon(1e-8));
}

TEST_CASE("body: arm angles come back from the limb directions", "[body][reach]") {
  Rng rng(42, 7);
  const HumanModel<double> model;
  int compared = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    A a = toorad::test::random_arm_config(rng);
    a[3] = std::max(a[3], deg(2));
    const Side side = trial % 2 == 0 ? Side::Left : Side::Right;
    const ArmPose<double> pose = toorad::test::pose_of(side, a, model);
    const A back = arm_angles_from_directions(side, pose.upper_arm_direction, pose.forearm_direction, a);
    const ArmPose<double> again = toorad::test::pose_of(side, back, model);
    CAPTURE(trial, a.coeffs().transpose(), back.coeffs().transpose());
    REQUIRE((again.elbow - pose.elbow).norm() < 1e-9);
    REQUIRE((again.fist - pose.fist).norm() < 1e-9);
    if (std::abs(std::abs(a[1]) - kPi / 2) > deg(1)) {  // away from the gimbal, the angles themselves
      REQUIRE((back.coeffs() - a.coeffs()).norm() < 1e-7);
      ++compared;
    }
  }
  CHECK(compared > 1900);
  // A straight arm: the roll about it is the reference's.
  const A straight(deg(20), deg(10), deg(70), 0);
  const ArmPose<double> pose = toorad::test::pose_of(Side::Left, straight, model);
  const A back = arm_angles_from_directions(Side::Left, pose.upper_arm_direction, pose.forearm_direction, straight);
  CHECK((back.coeffs() - straight.coeffs()).norm() < 1e-9);
}

TEST_CASE("body: a reach moves the fist on a straight line into the target pose", "[body][reach]") {
  const HumanModel<double> model;
  const A target(deg(10), deg(5), deg(60), deg(80));
  const ArmReach<double> reach = make_arm_reach(model, Side::Right, target, 0.40, 3.0);
  const ArmPose<double> goal = toorad::test::pose_of(Side::Right, target, model);
  ArmPose<double> pose;
  A a;
  REQUIRE(arm_reach_pose(model, reach, 3.0, pose, a));
  CHECK(a.coeffs() == target.coeffs());
  CHECK((pose.fist - goal.fist).norm() == 0);
  V3 previous_elbow = V3::Zero();
  for (int k = 0; k <= 60; ++k) {
    const double t = 3.0 * k / 60;
    CAPTURE(t);
    REQUIRE(arm_reach_pose(model, reach, t, pose, a));
    const V3 fist = reach.fist_at(t);
    CHECK((pose.fist - fist).norm() < 1e-9);                                      // the pose puts the fist there
    CHECK(((fist - goal.fist) - (fist - goal.fist).dot(goal.forearm_direction) *  // on the target forearm's line
                                    goal.forearm_direction)
              .norm() < 1e-12);
    CHECK((pose.elbow - pose.shoulder).norm() == Approx(reach.upper_arm_length).epsilon(1e-12));
    if (k > 0) CHECK((pose.elbow - previous_elbow).norm() < 0.03);  // the elbow follows smoothly
    previous_elbow = pose.elbow;
  }
  CHECK((reach.fist_at(0) - goal.fist).norm() == Approx(0.40).epsilon(1e-12));
  CHECK((reach.fist_at(1.5) - goal.fist).norm() == Approx(0.20).epsilon(1e-12));  // halfway at half time
  CHECK((pose.elbow - goal.elbow).norm() < 1e-9);
}

TEST_CASE("body: a reach the arm cannot make is refused where it fails", "[body][reach]") {
  const HumanModel<double> model;
  // The fist starting 0.5 m back along a straight arm's line would be behind the shoulder.
  const ArmReach<double> reach = make_arm_reach(model, Side::Left, A(0, 0, deg(90), deg(5)), 0.60, 2.0);
  ArmPose<double> pose;
  A a;
  CHECK_FALSE(arm_reach_pose(model, reach, 0.0, pose, a));
  CHECK(arm_reach_pose(model, reach, 2.0, pose, a));
  CHECK_THROWS_WITH(make_arm_reach(model, Side::Left, A(0, 0, 0, std::nan("")), 0.1, 1.0),
                    Catch::Contains("must be finite"));
  CHECK_THROWS_WITH(make_arm_reach(model, Side::Left, A(), -0.1, 1.0), Catch::Contains("travel = -0.1"));
  CHECK_THROWS_WITH(make_arm_reach(model, Side::Left, A(), 0.1, 0.0), Catch::Contains("duration = 0"));
}
