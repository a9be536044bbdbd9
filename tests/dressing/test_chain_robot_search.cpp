// The robot level for any robot: chain_robot_search over what the mount leaves free, its graded
// penalties, the arm's reach bound, and the planner's levels with a ChainRobot.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include <toorad/core/constants.hpp>
#include <toorad/core/types.hpp>
#include <toorad/dressing/chain_reach_score.hpp>
#include <toorad/dressing/chain_robot_search.hpp>
#include <toorad/dressing/planner.hpp>
#include <toorad/dressing/robot_reach_score.hpp>
#include <toorad/dressing/robot_search.hpp>
#include <toorad/geometry/collision_world.hpp>
#include <toorad/geometry/fcl_shapes.hpp>
#include <toorad/robot/chain_robot.hpp>
#include <toorad/robot/pr2_ik.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/robot_base_pose.hpp>

#include "dressing/dressing_test_support.hpp"
#include "robot/robot_test_support.hpp"

using namespace toorad;

namespace {

const RobotBasePose<double> kTruth(0.9, -0.4, 2.6, 0.2);

/// Six goals made by FK of a smooth arm motion from kTruth: a configuration reaching them exists.
std::vector<RobotGoal<double>> reachable_goals(const Pr2Model<double>& model) {
  return test::smooth_pr2_goals(model, kTruth, 6);
}

RobotSearchOptions<double> small_search() {
  RobotSearchOptions<double> o;
  o.seeds = {RobotBasePose<double>(kTruth.coeffs() + Vec<double, 4>(0.12, -0.1, 0.2, 0.05)),
             RobotBasePose<double>(-0.5, 0.8, 0.0, 0.1)};
  o.population = 6;
  o.iterations = 5;
  return o;
}

}  // namespace

TEST_CASE("dressing: a generic arm's reach bound and origin are the PR2's reach sphere", "[dressing][chain]") {
  const Pr2Model<double> model;
  const ChainRobot robot = test::pr2_as_chain_robot(model);
  CHECK(robot.arm_reach() == Approx(Pr2Model<double>::kArmReach).margin(1e-12));
  CHECK(robot.arm_joints() == 7);
  CHECK(robot.search_dimension() == 4);
  for (double lift : {0.0, 0.15, 0.3})
    CHECK((robot.arm_origin_B(robot.reference_config(lift)) - Pr2Model<double>::pan_origin(lift)).norm() < 1e-12);
  // A goal beyond the bound is skipped before IK, in both scores alike.
  std::vector<RobotGoal<double>> goals = reachable_goals(model);
  goals[0].X_WG.translation() += Vec<double, 3>(0, 0, 3);
  ChainReachWorkspace ws(robot, 8);
  const RobotReachScore<double> s = chain_reach_score(robot, goals, base_footprint_pose(kTruth), kTruth[3], {}, ws);
  auto builtin = std::make_unique<RobotReachWorkspace<double>>(8);
  robot_reach_score(model, goals, kTruth, {}, *builtin);
  CHECK(s.depth == 0);
  CHECK(ws.outcome(0) == GoalOutcome::OutOfReach);
  CHECK(builtin->outcome(0) == GoalOutcome::OutOfReach);
}

TEST_CASE("dressing: the generic robot search reaches every goal and is deterministic", "[dressing][chain]") {
  const Pr2Model<double> model;
  const ChainRobot robot = test::pr2_as_chain_robot(model);
  const std::vector<RobotGoal<double>> goals = reachable_goals(model);
  ChainRobotSearchWorkspace ws(robot, small_search(), 8);
  const RobotSearchResult<double> r = chain_robot_search(robot, goals, {}, ws);
  CHECK(r.score.complete);
  CHECK(r.value == small_search().alpha * r.score.reach + small_search().beta * r.score.manipulability);
  CHECK(r.penalty == -r.value);
  CHECK(r.evaluations > 0);
  CHECK(r.evaluations <= 2 * 5 * 6);
  // The reported score is the one of the reported configuration.
  ChainReachWorkspace again_ws(robot, 8);
  const RobotReachScore<double> again =
      chain_reach_score(robot, goals, robot.mount().base_pose(r.config), r.config[3], {}, again_ws);
  CHECK(again.reach == r.score.reach);
  CHECK(again.manipulability == r.score.manipulability);
  // Same inputs, same bits (a fresh workspace and a reused one).
  ChainRobotSearchWorkspace ws2(robot, small_search(), 8);
  const RobotSearchResult<double> r2 = chain_robot_search(robot, goals, {}, ws2);
  const RobotSearchResult<double> r3 = chain_robot_search(robot, goals, {}, ws);
  CHECK(r2.config == r.config);
  CHECK(r3.config == r.config);
  CHECK(r2.penalty == r.penalty);
}

TEST_CASE("dressing: the generic robot search searches only what the mount leaves free", "[dressing][chain]") {
  const Pr2Model<double> model;
  const std::vector<RobotGoal<double>> goals = reachable_goals(model);
  // A stand at base_footprint height: x, y, θ; the torso held at its middle, c[3] reported 0.
  RobotMounting on_floor;
  on_floor.type = RobotMount::Stand;
  const ChainRobot stand = test::pr2_as_chain_robot(model, on_floor);
  CHECK(stand.search_dimension() == 3);
  ChainRobotSearchWorkspace stand_ws(stand, small_search(), 8);
  const RobotSearchResult<double> on_stand = chain_robot_search(stand, goals, {}, stand_ws);
  CHECK(on_stand.config[3] == 0);
  CHECK(on_stand.evaluations <= 2 * 5 * 6);
  CHECK(on_stand.score.depth > 0);
  // Fixed where the goals were made from (the torso at its middle, 0.155 m, not 0.2 m: the goals
  // are near but not on the arm's path): one score, nothing searched.
  RobotMounting fixed;
  fixed.type = RobotMount::Fixed;
  fixed.X_WB = base_footprint_pose(kTruth);
  const ChainRobot bolted = test::pr2_as_chain_robot(model, fixed);
  CHECK(bolted.search_dimension() == 0);
  ChainRobotSearchWorkspace fixed_ws(bolted, small_search(), 8);
  const RobotSearchResult<double> on_mount = chain_robot_search(bolted, goals, {}, fixed_ws);
  CHECK(on_mount.evaluations == 1);
  CHECK(on_mount.config == RobotBasePose<double>());
  ChainReachWorkspace direct_ws(bolted, 8);
  const RobotReachScore<double> direct =
      chain_reach_score(bolted, goals, fixed.X_WB, 0.0, {}, direct_ws, small_search().reach);
  CHECK(on_mount.score.depth == direct.depth);
  CHECK(on_mount.score.reach == direct.reach);
}

TEST_CASE("dressing: generic robot search penalties are graded where no goal is reached", "[dressing][chain]") {
  const Pr2Model<double> model;
  const ChainRobot robot = test::pr2_as_chain_robot(model);
  const std::vector<RobotGoal<double>> goals = reachable_goals(model);
  const RobotSearchOptions<double> o = small_search();
  ChainReachWorkspace ws(robot, 8);
  RobotReachScore<double> score;
  // Far away: nothing in reach, better closer — the built-in PR2's penalty to rounding.
  RobotSearchWorkspace<double> builtin(model, o, 8);
  RobotReachScore<double> builtin_score;
  for (double x : {3.0, 2.5}) {
    const RobotBasePose<double> c(x, 0, kPi, 0.1);
    const double p = chain_robot_search_penalty(robot, goals, c, {}, ws, o, score);
    INFO("x = " << x);
    CHECK(p >= 1);
    CHECK(p < 2);
    CHECK(p == Approx(robot_search_penalty(model, goals, c, {}, builtin.reach(), o, builtin_score)).epsilon(1e-12));
  }
  // The base on an obstacle: in collision, in (3, 4].
  CollisionWorld<double> world;
  world.add(CollisionShape<double>::of(make_axis_aligned_box(Vec<double, 3>(0, 0, 0.2), Vec<double, 3>(0.5, 0.5, 0.2))),
            "block");
  const std::vector<fcl::CollisionObjectd> obstacles = fcl_objects(world);
  const double blocked = chain_robot_search_penalty(robot, goals, RobotBasePose<double>(0, 0, 0, 0.1),
                                                    ChainRobotEnvironment{&obstacles, nullptr}, ws, o, score);
  CHECK(score.status == RobotReachStatus::BaseInCollision);
  CHECK(blocked > 3);
  CHECK(blocked <= 4);
}

TEST_CASE("dressing: FCL mirrors of a scene follow its posed arm", "[dressing][chain]") {
  CollisionWorld<double> world;
  world.add(CollisionShape<double>::of(
                TaperedCapsule<double>{Vec<double, 3>(0, 0, 0), Vec<double, 3>(0.3, 0, 0), 0.05, 0.04}),
            "arm");
  world.add(CollisionShape<double>::of(make_axis_aligned_box(Vec<double, 3>(1, 0, 0), Vec<double, 3>(0.1, 0.1, 0.1))),
            "box");
  std::vector<fcl::CollisionObjectd> objects = fcl_objects(world);
  world.set(0, CollisionShape<double>::of(
                   TaperedCapsule<double>{Vec<double, 3>(0.7, 0, 0.2), Vec<double, 3>(0.7, 0, -0.1), 0.05, 0.04}));
  update_fcl_objects(world, objects);
  const std::vector<fcl::CollisionObjectd> fresh = fcl_objects(world);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    CHECK(objects[i].getTransform().isApprox(fresh[i].getTransform(), 1e-15));
    CHECK((objects[i].getAABB().min_ - fresh[i].getAABB().min_).norm() < 1e-15);
  }
  // The moved capsule is now beside the box (0.7 vs 0.9), not at the origin.
  CHECK(objects[0].getTransform().translation().isApprox(Vec<double, 3>(0.7, 0, 0.05)));
}

TEST_CASE("dressing: the planner's levels run with a generic robot", "[dressing][chain]") {
  PlannerProblem p;
  p.human = HumanModel<double>();
  p.wheelchair.emplace();
  p.left_rom = RangeOfMotion<double>();
  p.right_rom = RangeOfMotion<double>();
  p.chain_robot = std::make_shared<const ChainRobot>(test::pr2_as_chain_robot(p.robot));
  PlannerOptions budget = PlannerOptions::fast();
  budget.grid_step = 10 * kPi / 180;
  budget.arm_population = 4;
  budget.arm_iterations = 2;
  budget.seeds.k = 1;
  budget.search.population = 4;
  budget.search.iterations = 2;
  budget.search.seeds.resize(2);
  budget.refinement.population = 4;
  budget.refinement.iterations = 3;
  const Subtask subtask{Side::Left, SubtaskKind::Forearm};
  const SubtaskPlan plan = plan_subtask(p, subtask, std::nullopt, budget);
  INFO(plan.reason);
  REQUIRE(plan.grid_feasible > 0);
  CHECK(plan.arm_evaluations == 4 * 2);
  CHECK(plan.gripper_goals.size() == plan.tool_goals.size());
  CHECK(plan.joint_path.size() == static_cast<std::size_t>(plan.refined.score.depth));
  for (const ChainConfig<double>& q : plan.joint_path) CHECK(q.size() == 7);
  // Each joint vector reaches its goal from the refined configuration (FK of the full chain).
  const ChainRobot& robot = *p.chain_robot;
  for (std::size_t g = 0; g < plan.joint_path.size(); ++g) {
    ChainConfig<double> q = robot.reference_config(plan.refined.config[3]);
    q.segment(1, 7) = plan.joint_path[g];
    const Iso3<double> X_WG = robot.mount().base_pose(plan.refined.config) * tip_pose(robot.chain(), q);
    CHECK((X_WG.translation() - plan.gripper_goals[g].X_WG.translation()).norm() < 1e-9);
  }
  // The same plan again, bit for bit.
  const SubtaskPlan again = plan_subtask(p, subtask, std::nullopt, budget);
  CHECK(again.objective == plan.objective);
  CHECK(again.refined.config == plan.refined.config);
}

TEST_CASE("dressing: a generic robot's mount is checked at construction", "[dressing][chain]") {
  const Pr2Model<double> model;
  const ChainRobot mobile = test::pr2_as_chain_robot(model);
  auto build = [&](int lift, const RobotMounting& mount) {
    return ChainRobot(mobile.chain(), mobile.limits(), mobile.collision(), mobile.X_GT_right(), lift, mount);
  };
  RobotMounting fixed;
  fixed.type = RobotMount::Fixed;
  CHECK_THROWS_WITH(build(0, fixed), Catch::Contains("ChainRobot of robot 'pr2': a fixed robot has no lift joint"));
  RobotMounting high;
  high.height_m = std::nan("");
  CHECK_THROWS_WITH(build(0, high), Catch::Contains("mount height nan: must be finite"));
  fixed.X_WB.linear() *= 2;
  CHECK_THROWS_WITH(build(-1, fixed), Catch::Contains("mount X_WB"));
}
