// RobotCollisionModel: shapes on a hand-built three-joint planar arm, posed by forward kinematics
// and measured with FCL against obstacles and against itself.
#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

#include <fcl/geometry/shape/sphere.h>

#include <toorad/core/check.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/robot/robot_chain.hpp>
#include <toorad/robot/robot_collision.hpp>

#include "support/alloc_guard.hpp"

using namespace toorad;

namespace {

/// Three revolute joints about z, 0.5 m apart along x; links l0, l1, l2 and the tool 0.5 m past l2.
RobotChain<double> planar_arm() {
  std::vector<ChainJoint<double>> joints(3);
  std::vector<RobotJointDescription<double>> descriptions(3);
  for (int i = 0; i < 3; ++i) {
    if (i > 0) joints[static_cast<std::size_t>(i)].origin.translation() = Vec<double, 3>(0.5, 0, 0);
    RobotJointDescription<double>& d = descriptions[static_cast<std::size_t>(i)];
    d.name = "j" + std::to_string(i);
    d.child_link = "l" + std::to_string(i);
    d.lower = d.soft_lower = -kPi;
    d.upper = d.soft_upper = kPi;
  }
  Iso3<double> tip = Iso3<double>::Identity();
  tip.translation() = Vec<double, 3>(0.5, 0, 0);
  std::vector<ChainLink<double>> links = {{"base", "", -1, Iso3<double>::Identity()},
                                          {"l0", "base", 0, Iso3<double>::Identity()},
                                          {"l1", "l0", 1, Iso3<double>::Identity()},
                                          {"l2", "l1", 2, Iso3<double>::Identity()},
                                          {"tool", "l2", 2, tip}};
  return RobotChain<double>("planar", "base", "tool", joints, descriptions, tip, links);
}

std::vector<RobotShape> planar_arm_shapes() {
  const Vec<double, 3> o = Vec<double, 3>::Zero(), x(0.5, 0, 0);
  return {box_shape("base", Vec<double, 3>(-0.1, -0.1, -0.3), Vec<double, 3>(0.1, 0.1, -0.1)),
          capsule_shape("l0", o, x, 0.05), capsule_shape("l1", o, x, 0.05), capsule_shape("l2", o, x, 0.05)};
}

fcl::CollisionObjectd collision_test_sphere(double x, double y, double z, double radius) {
  Iso3<double> X = Iso3<double>::Identity();
  X.translation() = Vec<double, 3>(x, y, z);
  return fcl::CollisionObjectd(std::make_shared<fcl::Sphered>(radius), X);
}

}  // namespace

TEST_CASE("robot: collision shapes posed by the chain give FCL's distances", "[robot][collision]") {
  const RobotChain<double> chain = planar_arm();
  const RobotCollisionModel model(chain, planar_arm_shapes());
  RobotCollisionData data(model);
  RobotChainData<double> frames(chain);
  const fcl::CollisionObjectd sphere = collision_test_sphere(0.25, 0.3, 0, 0.05);
  forward_kinematics(chain, frames, ChainConfig<double>::Zero(3));
  pose_robot_collision(model, data, frames, Iso3<double>::Identity());
  CHECK(robot_obstacle_distance(model, data, sphere) == Approx(0.2).margin(1e-9));
  CHECK_FALSE(robot_collides(model, data, sphere));
  // Turned a quarter about z, the arm lies along y: 0.25 m from the sphere's centre.
  ChainConfig<double> q = ChainConfig<double>::Zero(3);
  q[0] = 0.5 * kPi;
  forward_kinematics(chain, frames, q);
  pose_robot_collision(model, data, frames, Iso3<double>::Identity());
  CHECK(robot_obstacle_distance(model, data, sphere) == Approx(0.15).margin(1e-9));
  // The base pose moves everything: 1 m along x puts the sphere beside the base box.
  Iso3<double> X_WB = Iso3<double>::Identity();
  X_WB.translation() = Vec<double, 3>(0.25, 0.3, 0.25);
  pose_robot_collision(model, data, frames, X_WB);
  CHECK(robot_collides(model, data, sphere));
  CHECK(robot_obstacle_distance(model, data, sphere) == 0);
}

TEST_CASE("robot: self-collision skips joined frames and the excluded pairs", "[robot][collision]") {
  const RobotChain<double> chain = planar_arm();
  const RobotCollisionModel model(chain, planar_arm_shapes());
  // Frames -1, 0, 1, 2: the base against l1 and l2, and l0 against l2.
  REQUIRE(model.self_pairs().size() == 3);
  RobotCollisionData data(model);
  RobotChainData<double> frames(chain);
  ChainConfig<double> q = ChainConfig<double>::Zero(3);
  q[1] = 1.0;
  forward_kinematics(chain, frames, q);
  pose_robot_collision(model, data, frames, Iso3<double>::Identity());
  CHECK(robot_self_collision(model, data).first == -1);
  q[1] = 3.0;  // folded back: l2 passes 7 cm from l0's axis, within the two radii
  forward_kinematics(chain, frames, q);
  pose_robot_collision(model, data, frames, Iso3<double>::Identity());
  CHECK(robot_self_collision(model, data) == std::pair<int, int>(1, 3));
  const RobotCollisionModel excluded(chain, planar_arm_shapes(), {{"l2", "l0"}});
  CHECK(excluded.self_pairs().size() == 2);
  RobotCollisionData excluded_data(excluded);
  pose_robot_collision(excluded, excluded_data, frames, Iso3<double>::Identity());
  CHECK(robot_self_collision(excluded, excluded_data).first == -1);
}

TEST_CASE("robot: a collision model refuses shapes that are not there", "[robot][collision]") {
  const RobotChain<double> chain = planar_arm();
  std::vector<RobotShape> shapes = planar_arm_shapes();
  shapes[1].link = "wing";
  CHECK_THROWS_WITH(RobotCollisionModel(chain, shapes),
                    Catch::Contains("collision shape 1 (capsule on link 'wing'): the link is not one of the robot's"));
  shapes = planar_arm_shapes();
  shapes[2].size.x() = 0;
  CHECK_THROWS_WITH(RobotCollisionModel(chain, shapes), Catch::Contains(".radius = 0: must be finite and > 0"));
  RobotShape mesh;
  mesh.link = "l1";
  mesh.kind = RobotShape::Kind::Mesh;
  auto triangles = std::make_shared<TriangleMesh>();
  triangles->vertices = {Vec<double, 3>::Zero(), Vec<double, 3>::UnitX(), Vec<double, 3>::UnitY()};
  triangles->triangles = {{0, 1, 3}};
  mesh.mesh = triangles;
  CHECK_THROWS_WITH(RobotCollisionModel(chain, {mesh}), Catch::Contains("vertex index is outside [0, 3)"));
  CHECK_THROWS_WITH(RobotCollisionModel(chain, planar_arm_shapes(), {{"l0", "fin"}}),
                    Catch::Contains("excluded collision pair (l0, fin)"));
}

TEST_CASE("robot: posing collision shapes allocates nothing", "[robot][collision][alloc]") {
  const RobotChain<double> chain = planar_arm();
  const RobotCollisionModel model(chain, planar_arm_shapes());
  RobotCollisionData data(model);
  RobotChainData<double> frames(chain);
  ChainConfig<double> q = ChainConfig<double>::Zero(3);
  long count = 0;
  {
    test::AllocScope scope;
    for (int i = 0; i < 20; ++i) {
      q[0] = 0.1 * i;
      forward_kinematics(chain, frames, q);
      pose_robot_collision(model, data, frames, Iso3<double>::Identity());
    }
    count = scope.count();
  }
  REQUIRE(count == 0);
  CHECK(data.objects[1].getTranslation().allFinite());
}
