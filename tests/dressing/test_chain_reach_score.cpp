// chain_reach_score: the robot score of any robot, checked on the PR2 (as a ChainRobot with the
// built-in model's primitives) against the built-in robot_reach_score on the same goals.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <toorad/core/constants.hpp>
#include <toorad/core/types.hpp>
#include <toorad/dressing/chain_reach_score.hpp>
#include <toorad/dressing/robot_reach_score.hpp>
#include <toorad/geometry/collision_world.hpp>
#include <toorad/geometry/fcl_shapes.hpp>
#include <toorad/robot/chain_robot.hpp>
#include <toorad/robot/pr2_ik.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/robot_base_pose.hpp>
#include <toorad/robot/robot_collision.hpp>

#include "dressing/dressing_test_support.hpp"
#include "robot/robot_test_support.hpp"

using namespace toorad;

TEST_CASE("dressing: the generic robot score of the PR2 equals the built-in one on free goals", "[dressing][chain]") {
  const Pr2Model<double> model;
  const ChainRobot robot = test::pr2_as_chain_robot(model);
  const RobotBasePose<double> c(0.9, -0.4, 2.6, 0.2);
  const std::vector<RobotGoal<double>> goals = test::smooth_pr2_goals(model, c, 8);
  auto builtin_ws = std::make_unique<RobotReachWorkspace<double>>(8);
  const RobotReachScore<double> builtin = robot_reach_score(model, goals, c, {}, *builtin_ws);
  ChainReachWorkspace ws(robot, 8);
  const RobotReachScore<double> generic = chain_reach_score(robot, goals, base_footprint_pose(c), c[3], {}, ws);
  REQUIRE(builtin.status == RobotReachStatus::Ok);
  REQUIRE(generic.status == RobotReachStatus::Ok);
  CHECK(generic.complete);
  CHECK(generic.reach == builtin.reach);
  CHECK(generic.manipulability == Approx(builtin.manipulability).epsilon(1e-9));
  for (int g = 0; g < 8; ++g) {
    INFO("goal " << g);
    CHECK(ws.path_value(g) == Approx(builtin_ws->path_value(g)).epsilon(1e-9));
    CHECK(ws.valid_solutions(g) <= ws.ik_solutions(g).size());
    CHECK(ws.ik_solutions(g).size() == builtin_ws->ik_solutions(g).size());
  }
}

TEST_CASE("dressing: the generic robot score stops where an obstacle blocks a goal", "[dressing][chain]") {
  const Pr2Model<double> model;
  const ChainRobot robot = test::pr2_as_chain_robot(model);
  const RobotBasePose<double> c(0.9, -0.4, 2.6, 0.2);
  const std::vector<RobotGoal<double>> goals = test::smooth_pr2_goals(model, c, 8);
  // A box around the last goal's tool point: that goal (and the ones the gripper then also meets)
  // cannot be reached, in both scores alike.
  CollisionWorld<double> world;
  world.add(CollisionShape<double>::of(
                make_axis_aligned_box(Vec<double, 3>(goals[7].X_WG.translation()), Vec<double, 3>(0.1, 0.1, 0.1))),
            "block");
  const std::vector<fcl::CollisionObjectd> obstacles = fcl_objects(world);
  ChainReachWorkspace ws(robot, 8);
  const RobotReachScore<double> s =
      chain_reach_score(robot, goals, base_footprint_pose(c), c[3], ChainRobotEnvironment{&obstacles, nullptr}, ws);
  auto builtin_ws = std::make_unique<RobotReachWorkspace<double>>(8);
  RobotEnvironment<double> env;
  env.obstacles = &world;
  const RobotReachScore<double> builtin = robot_reach_score(model, goals, c, env, *builtin_ws);
  INFO("generic depth " << s.depth << ", built-in depth " << builtin.depth);
  CHECK(s.status == RobotReachStatus::Ok);
  CHECK(s.depth < 8);
  CHECK(s.depth > 0);
  CHECK(s.depth == builtin.depth);
  CHECK(ws.outcome(s.depth) == GoalOutcome::InCollision);
  // The base on the box: nothing is evaluated.
  const RobotReachScore<double> on_base = chain_reach_score(
      robot, goals, Iso3<double>(Eigen::Translation3d(goals[7].X_WG.translation() - Vec<double, 3>(0, 0, 0.2))), c[3],
      ChainRobotEnvironment{&obstacles, nullptr}, ws);
  CHECK(on_base.status == RobotReachStatus::BaseInCollision);
  // Bad input.
  CHECK(chain_reach_score(robot, goals, base_footprint_pose(c), 1.0, {}, ws).status == RobotReachStatus::InvalidInput);
  ChainReachWorkspace small(robot, 2);
  CHECK(chain_reach_score(robot, goals, base_footprint_pose(c), c[3], {}, small).status ==
        RobotReachStatus::InvalidInput);
}
