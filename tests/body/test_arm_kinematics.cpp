#include <catch2/catch.hpp>

#include <cmath>
#include <type_traits>

#include <toorad/body/arm_kinematics.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>

#include "body/body_test_support.hpp"

using namespace toorad;
using toorad::test::deg;
using V3 = Vec<double, 3>;
using A = ArmAngles<double>;

namespace {
void require_near(const V3& a, const V3& b, double tol = 1e-12) {
  CAPTURE(a.transpose(), b.transpose());
  REQUIRE((a - b).norm() < tol);
}
}  // namespace

// Arm angles are their own type: an Eigen vector becomes one only when asked, and a robot's base
// pose (the other 4-vector of the planner) has no way in at all.
static_assert(!std::is_convertible_v<Vec<double, 4>, A>);
static_assert(!std::is_convertible_v<A, Vec<double, 4>>);
static_assert(std::is_constructible_v<A, Vec<double, 4>>);
static_assert(!std::is_constructible_v<A, Coordinates<double, 4>>);

TEST_CASE("body: rest pose matches the authors' 50th-percentile model", "[body]") {
  const HumanModel<double> model;
  ArmPose<double> pose;
  arm_forward_kinematics(model, pose, Side::Left, A());
  // Shoulder joint 0.179 m from the midline; elbow, wrist, fist 0.082, −0.175, −0.249 m relative to
  // the pelvis origin (0.361 m below the shoulder), as in the authors' skeleton.
  const double pelvis_z = 0.95 - 0.361;
  require_near(pose.shoulder, V3(0, 0.179, 0.95));
  require_near(pose.elbow, V3(0, 0.179, pelvis_z + 0.082));
  require_near(pose.wrist, V3(0, 0.179, pelvis_z - 0.175));
  require_near(pose.fist, V3(0, 0.179, pelvis_z - 0.249));
  REQUIRE(pose.upper_arm.r0 == 0.053);
  REQUIRE(pose.hand.r1 == 0.042);
  // The model's rest capsules are the same.
  require_near(model.rest_capsule(BodyPart::LeftForearm).p1, pose.wrist);
  require_near(model.rest_capsule(BodyPart::RightUpperArm).p0, V3(0, -0.179, 0.95));
}

TEST_CASE("body: each arm angle moves the arm the way its name says", "[body]") {
  const HumanModel<double> model;
  ArmPose<double> l, r;
  const V3 sl = model.shoulder(Side::Left), sr = model.shoulder(Side::Right);
  // a0 = 90°: abducted, straight out to the side
  arm_forward_kinematics(model, l, Side::Left, A(deg(90), 0, 0, 0));
  arm_forward_kinematics(model, r, Side::Right, A(deg(90), 0, 0, 0));
  require_near(l.elbow, sl + V3(0, 0.279, 0));
  require_near(r.elbow, sr + V3(0, -0.279, 0));
  // a2 = 90°: flexed, straight forward
  arm_forward_kinematics(model, l, Side::Left, A(0, 0, deg(90), 0));
  require_near(l.elbow, sl + V3(0.279, 0, 0));
  // a2 = 90° then a1 = 90°: the forward arm swings toward the midline (−y for the left arm)
  arm_forward_kinematics(model, l, Side::Left, A(0, deg(90), deg(90), 0));
  require_near(l.elbow, sl + V3(0, -0.279, 0));
  arm_forward_kinematics(model, r, Side::Right, A(0, deg(90), deg(90), 0));
  require_near(r.elbow, sr + V3(0, 0.279, 0));
  // a3 = 90° with the upper arm hanging: forearm forward
  arm_forward_kinematics(model, l, Side::Left, A(0, 0, 0, deg(90)));
  require_near(l.wrist, l.elbow + V3(0.257, 0, 0));
  require_near(l.fist, l.wrist + V3(0.074, 0, 0));
}

TEST_CASE("body: left and right arms are mirror images for the same configuration", "[body][property]") {
  const HumanModel<double> model;
  const Eigen::Vector3d mirror(1, -1, 1);
  Rng rng(5);
  for (int trial = 0; trial < 500; ++trial) {
    const A a{rng.uniform(-0.2, 1.8), rng.uniform(-0.2, 1.8), rng.uniform(-0.2, 1.8), rng.uniform(0, 2.4)};
    ArmPose<double> l, r;
    arm_forward_kinematics(model, l, Side::Left, a);
    arm_forward_kinematics(model, r, Side::Right, a);
    require_near(r.elbow, mirror.cwiseProduct(l.elbow));
    require_near(r.wrist, mirror.cwiseProduct(l.wrist));
    require_near(r.fist, mirror.cwiseProduct(l.fist));
    // segment lengths are preserved
    REQUIRE((l.elbow - l.shoulder).norm() == Approx(0.279).epsilon(1e-12));
    REQUIRE((l.wrist - l.elbow).norm() == Approx(0.257).epsilon(1e-12));
    // elbow angle between the segments is a3
    REQUIRE(std::acos(std::clamp(l.upper_arm_direction.dot(l.forearm_direction), -1.0, 1.0)) ==
            Approx(std::abs(a[3])).margin(1e-7));
  }
}

TEST_CASE("body: limb frames are right-handed with x along the limb and y horizontal", "[body][property]") {
  Rng rng(6);
  for (int trial = 0; trial < 500; ++trial) {
    const V3 origin{rng.normal(), rng.normal(), rng.normal()};
    const V3 dir{rng.normal(), rng.normal(), rng.normal()};
    const Iso3<double> X = limb_frame(origin, dir);
    const Eigen::Matrix3d R = X.linear();
    REQUIRE((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    REQUIRE(R.determinant() == Approx(1.0));
    require_near(R.col(0), dir.normalized());
    require_near(X.translation(), origin);
    if (std::abs(dir.normalized().z()) <= 0.99) {
      REQUIRE(std::abs(R(2, 1)) < 1e-12);  // y horizontal
      REQUIRE(R(2, 2) >= 0);               // z points up
    }
  }
  // near-vertical fallback: y is W's +y made orthogonal to x
  const Iso3<double> down = limb_frame(V3::Zero().eval(), V3(0, 0, -1).eval());
  require_near(down.linear().col(1), V3::UnitY());
  const Iso3<double> almost = limb_frame(V3::Zero().eval(), V3(0.05, 0.02, -1).eval());
  REQUIRE(almost.linear().col(1).dot(V3::UnitY()) > 0.99);
}

TEST_CASE("body: elevation and outward heading of limb directions", "[body]") {
  REQUIRE(elevation(V3(1, 0, 0)) == Approx(0.0).margin(1e-15));
  REQUIRE(elevation(V3(1, 0, 1)) == Approx(toorad::kPi / 4));
  REQUIRE(elevation(V3(0, 0, -2)) == Approx(-toorad::kPi / 2));
  REQUIRE(outward_heading(Side::Left, V3(1, 1, 0)) == Approx(toorad::kPi / 4));
  REQUIRE(outward_heading(Side::Right, V3(1, -1, 0)) == Approx(toorad::kPi / 4));
  REQUIRE(outward_heading(Side::Left, V3(1, -1, 0)) == Approx(-toorad::kPi / 4));
  REQUIRE(outward_heading(Side::Left, V3(0, 0, -1)) == 0.0);
}
