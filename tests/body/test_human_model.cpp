#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <toorad/body/gravity_torque.hpp>
#include <toorad/body/human_model.hpp>
#include <toorad/body/self_collision.hpp>
#include <toorad/core/random.hpp>

#include "body/body_test_support.hpp"

using namespace toorad;
using toorad::test::deg;
using A = ArmAngles<double>;

namespace {
ArmPose<double> pose_of(const HumanModel<double>& model, Side side, const A& a) {
  return toorad::test::pose_of(side, a, model);
}
}  // namespace

TEST_CASE("body: torque cost is 1 for the straight horizontal arm and 0 hanging", "[body]") {
  const HumanModel<double> model;
  // The authors' hand-found straight-arm constant, 12.376665 N·m, is this normalizer.
  REQUIRE(model.straight_arm_torque(Side::Left) == Approx(12.376665).epsilon(1e-7));
  for (Side side : {Side::Left, Side::Right}) {
    REQUIRE(torque_cost(model, pose_of(model, side, A(deg(90), 0, 0, 0))) == Approx(1.0).epsilon(1e-12));
    REQUIRE(torque_cost(model, pose_of(model, side, A(0, 0, deg(90), 0))) == Approx(1.0).epsilon(1e-12));
    REQUIRE(torque_cost(model, pose_of(model, side, A(0, deg(40), deg(90), 0))) == Approx(1.0).epsilon(1e-12));
    REQUIRE(torque_cost(model, pose_of(model, side, A())) == Approx(0.0).margin(1e-15));
  }
  // Bent elbow with a horizontal upper arm: less than straight, more than zero.
  const double bent = torque_cost(model, pose_of(model, Side::Left, A(deg(90), 0, 0, deg(90))));
  REQUIRE(bent > 0.2);
  REQUIRE(bent < 1.0);
}

TEST_CASE("body: torque cost stays in the unit interval over the range of motion", "[body][property]") {
  BodyMeasurements<double> m;
  m.right.forearm_length_m = 0.21;  // an asymmetric person
  m.right.hand_length_m = 0.01;
  const HumanModel<double> model(m);
  Rng rng(8);
  double highest = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const A a{rng.uniform(-0.1, 1.8), rng.uniform(-0.2, 1.8), rng.uniform(-0.2, 1.8), rng.uniform(0, 2.4)};
    for (Side side : {Side::Left, Side::Right}) {
      const double c = torque_cost(model, pose_of(model, side, a));
      REQUIRE(c >= 0);
      REQUIRE(c <= 1 + 1e-12);
      highest = std::max(highest, c);
    }
  }
  REQUIRE(highest > 0.95);
}

TEST_CASE("body: self-collision cases built by hand", "[body]") {
  const HumanModel<double> model;
  for (Side side : {Side::Left, Side::Right}) {
    CAPTURE(to_string(side));
    // hanging at rest, raised sideways, raised forward, forward with the elbow bent: free
    for (const A& a : {A(0, 0, 0, 0), A(deg(90), 0, 0, 0), A(0, 0, deg(90), 0), A(0, 0, deg(60), deg(60)),
                       A(deg(45), deg(20), deg(45), deg(30))}) {
      CAPTURE(a.coeffs().transpose());
      REQUIRE_FALSE(check_self_collision(model, pose_of(model, side, a)).colliding);
    }
    // forearm across the belly: upper arm hanging, elbow at 90°, turned toward the midline
    const auto across = check_self_collision(model, pose_of(model, side, A(0, deg(90), 0, deg(90))));
    REQUIRE(across.colliding);
    REQUIRE(across.penetration > 0.02);
    REQUIRE(across.arm_part == arm_parts(side)[1]);  // the forearm
    REQUIRE((across.obstacle == BodyPart::Pelvis || across.obstacle == BodyPart::Abdomen));
    // hand reaching across to the other shoulder hits the chest or the other girdle
    REQUIRE(check_self_collision(model, pose_of(model, side, A(0, deg(90), deg(90), deg(120)))).colliding);
  }
  // A margin turns near misses into collisions: the hanging arm clears the pelvis by ~1.5 cm.
  REQUIRE_FALSE(check_self_collision(model, pose_of(model, Side::Left, A()), 0.005).colliding);
  REQUIRE(check_self_collision(model, pose_of(model, Side::Left, A()), 0.05).colliding);
}

TEST_CASE("body: self-collision agrees with brute force over all pairs", "[body][property]") {
  const HumanModel<double> model;
  Rng rng(9);
  int colliding = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const A a = toorad::test::random_arm_config(rng);
    const Side side = trial % 2 ? Side::Left : Side::Right;
    const ArmPose<double> pose = pose_of(model, side, a);
    double deepest = 0;
    bool any = false;
    for (const TaperedCapsule<double>* part : {&pose.upper_arm, &pose.forearm, &pose.hand})
      for (BodyPart o : self_collision_obstacles(side)) {
        const double d = capsule_capsule_distance(*part, model.rest_capsule(o));
        if (d < 0) any = true, deepest = std::max(deepest, -d);
      }
    const auto check = check_self_collision(model, pose);
    REQUIRE(check.colliding == any);
    REQUIRE(check.penetration == Approx(deepest).margin(1e-12));
    REQUIRE(check_self_collision(model, pose, 0.0, ContactDetail::FirstContact).colliding == any);
    colliding += any;
  }
  REQUIRE(colliding > 200);
  REQUIRE(colliding < 2800);
}

TEST_CASE("body: bad measurements are rejected naming the field", "[body]") {
  struct Case {
    const char* expected;
    std::function<void(BodyMeasurements<double>&)> edit;
  };
  const std::vector<Case> cases = {
      {"BodyMeasurements.left.forearm_length_m = -0.2", [](auto& m) { m.left.forearm_length_m = -0.2; }},
      {"BodyMeasurements.right.upper_arm_length_m = nan", [](auto& m) { m.right.upper_arm_length_m = std::nan(""); }},
      {"BodyMeasurements.left.fist_radius_m = 0", [](auto& m) { m.left.fist_radius_m = 0; }},
      {"BodyMeasurements.right.hand_proximal_radius_m = 0.7", [](auto& m) { m.right.hand_proximal_radius_m = 0.7; }},
      {"BodyMeasurements.shoulder_half_width_m = inf",
       [](auto& m) { m.shoulder_half_width_m = std::numeric_limits<double>::infinity(); }},
      {"BodyMeasurements.shoulder_height_m = 0.3: must exceed shoulder_above_pelvis_m = 0.361",
       [](auto& m) { m.shoulder_height_m = 0.3; }},
      {"BodyMeasurements.shoulder_forward_m = 5", [](auto& m) { m.shoulder_forward_m = 5; }},
      {"BodyMeasurements.left.upper_arm_length_m = 0.04: must exceed upper_arm_proximal_radius_m = 0.053",
       [](auto& m) { m.left.upper_arm_length_m = 0.04; }},
      {"BodyMeasurements.neck_height_m = 0.4: must exceed chest_height_m = 0.414",
       [](auto& m) { m.neck_height_m = 0.4; }},
      {"BodyMeasurements.thigh_proximal_radius_m = -1", [](auto& m) { m.thigh_proximal_radius_m = -1; }},
      {"BodyMeasurements.head_radius_m = 0", [](auto& m) { m.head_radius_m = 0; }},
  };
  for (const Case& c : cases) {
    BodyMeasurements<double> m;
    c.edit(m);
    CAPTURE(c.expected);
    REQUIRE_THROWS_AS(HumanModel<double>(m), InvalidArgument);
    REQUIRE_THROWS_WITH(HumanModel<double>(m), Catch::Contains(c.expected));
  }
}

TEST_CASE("body: body part and side names", "[body]") {
  REQUIRE(std::string(to_string(BodyPart::LeftUpperArm)) == "left_upper_arm");
  REQUIRE(std::string(to_string(BodyPart::RightShin)) == "right_shin");
  REQUIRE(std::string(to_string(BodyPart::Count)) == "unknown");
  REQUIRE(std::string(to_string(Side::Right)) == "right");
}
