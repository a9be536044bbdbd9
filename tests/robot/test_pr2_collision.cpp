#include <catch2/catch.hpp>

#include <cmath>
#include <type_traits>

#include <toorad/body/arm_angles.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/core/types.hpp>
#include <toorad/geometry/box.hpp>
#include <toorad/geometry/capsule.hpp>
#include <toorad/geometry/collision_world.hpp>
#include <toorad/robot/pr2_collision.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/robot_base_pose.hpp>
#include <toorad/robot/serial_chain.hpp>

#include "robot/robot_test_support.hpp"
#include "support/alloc_guard.hpp"

using namespace toorad;
using toorad::test::random_pr2_config;
using V3 = Vec<double, 3>;

TEST_CASE("robot: the base pose places base_footprint in W", "[robot]") {
  const RobotBasePose<double> c(0.4, -0.7, toorad::kPi / 2, 0.2);
  const Iso3<double> X_WB = base_footprint_pose(c);
  CHECK((X_WB * V3(1, 0, 0) - V3(0.4, 0.3, 0)).norm() < 1e-15);
  CHECK((X_WB.linear().col(2) - V3::UnitZ()).norm() == 0);
  CHECK((c.x() == 0.4 && c.y() == -0.7 && c.theta() == toorad::kPi / 2 && c.spine() == 0.2));
  CHECK(RobotBasePose<double>() == RobotBasePose<double>(0, 0, 0, 0));
}

// A base pose is its own type: it takes an Eigen vector only when asked and never becomes an arm
// configuration (or the other way around) by accident.
static_assert(!std::is_convertible_v<Vec<double, 4>, RobotBasePose<double>>);
static_assert(!std::is_convertible_v<RobotBasePose<double>, Vec<double, 4>>);
static_assert(std::is_constructible_v<RobotBasePose<double>, Vec<double, 4>>);
static_assert(!std::is_constructible_v<RobotBasePose<double>, ArmAngles<double>>);
static_assert(!std::is_constructible_v<ArmAngles<double>, RobotBasePose<double>>);

TEST_CASE("robot: PR2 primitives are posed with their links", "[robot]") {
  const Pr2Model<double> model;
  const RobotBasePose<double> c(1.0, 2.0, toorad::kPi, 0.1);
  const Iso3<double> X_WB = base_footprint_pose(c);
  Vec<double, 8> q = Vec<double, 8>::Zero();
  q[0] = c[3];
  SerialChainData<double, 8> data;
  forward_kinematics(model.chain(), data, q);
  Pr2Shapes<double> posed;
  pose_pr2_primitives(model, X_WB, data, posed);
  // At q = 0 the upper arm runs along base x from the lift joint (0.1 in front of the pan axis).
  int upper_arm = -1, plinth = -1, gripper = -1;
  for (int i = 0; i < Pr2Model<double>::kPrimitives; ++i) {
    const std::string name = model.primitives()[static_cast<std::size_t>(i)].name;
    if (name == "upper_arm") upper_arm = i;
    if (name == "base_plinth") plinth = i;
    if (name == "gripper") gripper = i;
  }
  REQUIRE(upper_arm >= 0);
  const auto& ua = posed.shapes[static_cast<std::size_t>(upper_arm)];
  REQUIRE(ua.kind == CollisionShape<double>::Kind::Capsule);
  CHECK((ua.capsule.p0 - X_WB * V3(-0.05 + 0.1 + 0.042, -0.188, 0.790675 + 0.1)).norm() < 1e-12);
  CHECK((ua.capsule.p1 - X_WB * V3(-0.05 + 0.1 + 0.4, -0.188, 0.790675 + 0.1)).norm() < 1e-12);
  CHECK(ua.capsule.r0 == 0.098);
  const auto& base = posed.shapes[static_cast<std::size_t>(plinth)];
  REQUIRE(base.kind == CollisionShape<double>::Kind::Box);
  CHECK((base.box.X_WB.translation() - V3(1.0, 2.0, 0.141)).norm() < 1e-12);
  CHECK((base.box.half_size - V3(0.335, 0.335, 0.141)).norm() < 1e-12);
  // The gripper box spans the tool point (x 0.024 … 0.200 in the palm frame; the tool is at 0.18).
  const Iso3<double> X_WT = X_WB * pr2_tool_pose(model, q);
  CHECK(box_signed_distance(posed.shapes[static_cast<std::size_t>(gripper)].box, V3(X_WT.translation())) < 0);
}

TEST_CASE("robot: every posed primitive carries the bounding sphere of its posed shape", "[robot]") {
  const Pr2Model<double> model;
  Rng rng(7);
  for (int t = 0; t < 50; ++t) {
    const RobotBasePose<double> c{rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-toorad::kPi, toorad::kPi), 0.1};
    SerialChainData<double, 8> data;
    forward_kinematics(model.chain(), data, random_pr2_config(model, rng));
    Pr2Shapes<double> posed;
    pose_pr2_primitives(model, base_footprint_pose(c), data, posed);
    for (const CollisionShape<double>& s : posed.shapes) {
      // What the generic constructors compute from the posed shape alone.
      const BoundingSphere<double> want = s.kind == CollisionShape<double>::Kind::Capsule
                                              ? CollisionShape<double>::of(s.capsule).bound
                                              : CollisionShape<double>::of(s.box).bound;
      CHECK((s.bound.center - want.center).norm() < 1e-12);
      CHECK(std::abs(s.bound.radius - want.radius) < 1e-12);
    }
  }
}

TEST_CASE("robot: the shoulder and chain spheres hold their links' primitives in every configuration", "[robot]") {
  // The robot score skips obstacles outside these spheres, so every point of the primitives must
  // lie inside: the pan and lift links' within shoulder_bound_radius of the pan joint, links 2 … 6
  // within the sphere around the midpoint of the pan joint and the wrist centre.
  using Model = Pr2Model<double>;
  const Model model;
  Rng rng(8);
  auto farthest = [](const CollisionShape<double>& s, const V3& centre) {
    if (s.kind == CollisionShape<double>::Kind::Capsule)
      return std::max((s.capsule.p0 - centre).norm() + s.capsule.r0, (s.capsule.p1 - centre).norm() + s.capsule.r1);
    double d = 0;
    for (int corner = 0; corner < 8; ++corner) {
      const V3 sign((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
      d = std::max(d, (s.box.X_WB * V3(sign.cwiseProduct(s.box.half_size)) - centre).norm());
    }
    return d;
  };
  double shoulder_slack = 1, chain_slack = 1;
  int shoulder_parts = 0, chain_parts = 0;
  for (int t = 0; t < 2000; ++t) {
    const Vec<double, 8> q = random_pr2_config(model, rng);
    SerialChainData<double, 8> data;
    forward_kinematics(model.chain(), data, q);
    Pr2Shapes<double> posed;
    pose_pr2_primitives(model, Iso3<double>::Identity(), data, posed);  // W = B
    const V3 pan = Model::pan_origin(q[0]);
    const Iso3<double> X_BT = pr2_tool_pose(model, q);
    const V3 wrist = X_BT.translation() - Model::kToolOffset * X_BT.linear().col(0);
    const double chain_radius = (Model::kArmReach - Model::kToolOffset) / 2 + model.chain_bound_radius();
    for (int i = 0; i < Model::kPrimitives; ++i) {
      const int link = model.primitives()[static_cast<std::size_t>(i)].link;
      const CollisionShape<double>& s = posed.shapes[static_cast<std::size_t>(i)];
      if (link >= 1 && link <= Model::kLastShoulderLink) {
        shoulder_slack = std::min(shoulder_slack, model.shoulder_bound_radius() - farthest(s, pan));
        ++shoulder_parts;
      }
      if (link >= 2 && link <= 6) {
        chain_slack = std::min(chain_slack, chain_radius - farthest(s, (pan + wrist) / 2));
        ++chain_parts;
      }
    }
  }
  CHECK(shoulder_parts == 3 * 2000);  // counterbalance, housing, lift ball
  CHECK(chain_parts == 5 * 2000);     // lift ball, upper arm, elbow ball, forearm, wrist ball
  CHECK(shoulder_slack >= -1e-12);
  CHECK(chain_slack >= -1e-12);
  CHECK(shoulder_slack < 0.05);  // and not loose: some configuration comes close
}

TEST_CASE("robot: PR2 self-collision flags arms folded into the body and not the stretched arm", "[robot]") {
  const Pr2Model<double> model;
  SerialChainData<double, 8> data;
  Pr2Shapes<double> posed;
  Vec<double, 8> q = Vec<double, 8>::Zero();
  forward_kinematics(model.chain(), data, q);
  pose_pr2_primitives(model, Iso3<double>::Identity(), data, posed);
  CHECK_FALSE(pr2_self_collision(model, posed));
  // Forearm folded back with the upper arm pointing down: the elbow and forearm sweep the torso column.
  q << 0.0, -0.3, 1.39, 0.0, -2.3, 0.0, -1.0, 0.0;
  forward_kinematics(model.chain(), data, q);
  pose_pr2_primitives(model, Iso3<double>::Identity(), data, posed);
  CHECK(pr2_self_collision(model, posed));
  Rng rng(61);
  int colliding = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    forward_kinematics(model.chain(), data, random_pr2_config(model, rng));
    pose_pr2_primitives(model, Iso3<double>::Identity(), data, posed);
    colliding += pr2_self_collision(model, posed);
  }
  CHECK(colliding > 20);
  CHECK(colliding < 1980);
}
