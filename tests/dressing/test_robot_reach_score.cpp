#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include <toorad/body/wheelchair.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/core/types.hpp>
#include <toorad/dexterity/isotropy.hpp>
#include <toorad/dressing/robot_reach_score.hpp>
#include <toorad/geometry/box.hpp>
#include <toorad/geometry/capsule.hpp>
#include <toorad/geometry/collision_world.hpp>
#include <toorad/robot/pr2_collision.hpp>
#include <toorad/robot/pr2_ik.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/robot_base_pose.hpp>
#include <toorad/robot/serial_chain.hpp>

#include "support/alloc_guard.hpp"
#include "support/person_world.hpp"

using namespace toorad;
using V3 = Vec<double, 3>;

namespace {

// A robot configuration and goals made by forward kinematics of a smooth arm motion, so that a
// complete path exists (the arm configurations themselves, 0.05 rad apart).
struct ReachScene {
  Pr2Model<double> model;
  RobotBasePose<double> c = RobotBasePose<double>(0.9, -0.4, 2.6, 0.2);
  std::vector<RobotGoal<double>> goals;
  std::vector<Vec<double, 7>> arm;
  explicit ReachScene(int count) {
    Vec<double, 7> q;
    q << -0.6, 0.3, -1.2, -1.1, 0.4, -0.9, 0.2;
    const Iso3<double> X_WB = base_footprint_pose(c);
    for (int g = 0; g < count; ++g) {
      Vec<double, 7> qg = q;
      qg[0] += 0.05 * g;
      qg[3] += 0.03 * g;
      arm.push_back(qg);
      RobotGoal<double> goal;
      goal.X_WG = X_WB * pr2_tool_pose(model, pr2_full_config(c[3], qg));
      goals.push_back(goal);
    }
  }
};

double arm_step(const Vec<double, 7>& a, const Vec<double, 7>& b) {
  double m = 0;
  for (int i : {0, 1, 2, 3, 5}) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace

TEST_CASE("dressing: a reachable motion without obstacles scores a complete path", "[dressing]") {
  const ReachScene scene(8);
  RobotReachWorkspace<double> ws(8);
  const RobotReachScore<double> s = robot_reach_score(scene.model, scene.goals, scene.c, {}, ws);
  REQUIRE(s.status == RobotReachStatus::Ok);
  CHECK(s.complete);
  CHECK(s.depth == 8);
  CHECK(s.reach == 1);
  CHECK(s.manipulability > 0);
  CHECK(s.manipulability <= 1);
  double total = 0;
  for (int g = 0; g < 8; ++g) {
    INFO("goal " << g);
    CHECK(ws.outcome(g) == GoalOutcome::OnPath);
    const Vec<double, 7>& q = ws.path_config(g);
    const Iso3<double> X_WT = base_footprint_pose(scene.c) * pr2_tool_pose(scene.model, pr2_full_config(scene.c[3], q));
    CHECK((X_WT.translation() - scene.goals[static_cast<std::size_t>(g)].X_WG.translation()).norm() < 1e-9);
    if (g > 0) CHECK(arm_step(ws.path_config(g - 1), q) < 40 * toorad::kPi / 180);
    // The value is the JLWKI of the arm columns, recomputed here.
    const Mat<double, 6, 7> J = pr2_jacobian(scene.model, pr2_full_config(scene.c[3], q)).rightCols<7>();
    const std::array<bool, 7> continuous = {false, false, false, false, true, false, true};
    const double v = jlwki(J, q, Vec<double, 7>(scene.model.lower().tail<7>()),
                           Vec<double, 7>(scene.model.upper().tail<7>()), continuous);
    CHECK(ws.path_value(g) == Approx(v).epsilon(1e-12));
    total += v;
    CHECK(ws.valid_solutions(g) >= 1);
  }
  CHECK(s.manipulability == Approx(total / 8).epsilon(1e-12));
  // Deterministic: the same call gives the same numbers.
  const RobotReachScore<double> again = robot_reach_score(scene.model, scene.goals, scene.c, {}, ws);
  CHECK(again.manipulability == s.manipulability);
}

TEST_CASE("dressing: goals out of reach or blocked end the path there", "[dressing]") {
  ReachScene scene(8);
  RobotReachWorkspace<double> ws(8);
  SECTION("a goal beyond the reach sphere skips IK") {
    scene.goals[5].X_WG.translation() += V3(3, 0, 0);
    const RobotReachScore<double> s = robot_reach_score(scene.model, scene.goals, scene.c, {}, ws);
    CHECK(s.depth == 5);
    CHECK_FALSE(s.complete);
    CHECK(s.reach == Approx(5.0 / 8));
    CHECK(ws.outcome(4) == GoalOutcome::OnPath);
    CHECK(ws.outcome(5) == GoalOutcome::OutOfReach);
    CHECK(ws.outcome(6) == GoalOutcome::NotEvaluated);
    CHECK(ws.ik_solutions(5).size() == 0);
  }
  SECTION("an obstacle on the last goal's gripper position") {
    CollisionWorld<double> world;
    const V3 p = scene.goals[7].X_WG.translation();
    world.add(CollisionShape<double>::of(TaperedCapsule<double>{p, p, 0.01, 0.01}), "ball");
    RobotEnvironment<double> env;
    env.obstacles = &world;
    const RobotReachScore<double> s = robot_reach_score(scene.model, scene.goals, scene.c, env, ws);
    REQUIRE(s.depth < 8);  // the gripper (20 cm long) meets the ball at some goal before or at the last
    for (int g = 0; g < s.depth; ++g) CHECK(ws.outcome(g) == GoalOutcome::OnPath);
    CHECK(ws.outcome(s.depth) == GoalOutcome::InCollision);
    CHECK(ws.ik_solutions(s.depth).size() > 0);
    CHECK(ws.valid_solutions(s.depth) == 0);
    CHECK(s.reach == Approx(s.depth / 8.0));
  }
  SECTION("joint steps too small for the motion: no edge after the first goal") {
    RobotReachOptions<double> options;
    options.max_joint_step = 1e-3;
    const RobotReachScore<double> s = robot_reach_score(scene.model, scene.goals, scene.c, {}, ws, options);
    CHECK(s.depth == 1);
    CHECK(ws.outcome(0) == GoalOutcome::OnPath);
    CHECK(ws.outcome(1) == GoalOutcome::NoEdge);        // its solutions are free, but none links to goal 0's
    CHECK(ws.outcome(2) == GoalOutcome::NotEvaluated);  // no path passes goal 1: the rest is not worked on
    CHECK(s.reach == Approx(1.0 / 8));
  }
  SECTION("the gown box hanging from the tool hits an obstacle below it") {
    CollisionWorld<double> chair;
    const V3 below = scene.goals[2].X_WG.translation() - V3(0, 0, 0.25);
    chair.add(CollisionShape<double>::of(make_axis_aligned_box(below, V3(0.2, 0.2, 0.05))), "seat");
    RobotEnvironment<double> env;
    env.gown_obstacles = &chair;
    scene.goals[2].check_gown_box = true;
    const RobotReachScore<double> s = robot_reach_score(scene.model, scene.goals, scene.c, env, ws);
    CHECK(s.depth == 2);
    CHECK(ws.outcome(2) == GoalOutcome::InCollision);
    scene.goals[2].check_gown_box = false;
    CHECK(robot_reach_score(scene.model, scene.goals, scene.c, env, ws).complete);
  }
}

TEST_CASE("dressing: the graph nodes equal a brute-force check of every solution next to a person", "[dressing]") {
  const Pr2Model<double> model;
  const Wheelchair<double> chair;
  CollisionWorld<double> world = test::person_world();
  for (int i = 0; i < Wheelchair<double>::kBoxCount; ++i)
    world.add(CollisionShape<double>::of(chair.box(i)), "chair box");
  for (int i = 0; i < 2; ++i) world.add(CollisionShape<double>::of(chair.wheel(i)), "wheel");
  RobotEnvironment<double> env;
  env.obstacles = &world;
  RobotReachWorkspace<double> ws(6);
  Rng rng(71);
  int partial = 0, goals_checked = 0, no_edge = 0;
  for (int trial = 0; trial < 600; ++trial) {
    // The robot 0.6–1.1 m from the person, facing them; goals around the person's left arm.
    const double angle = rng.uniform(-1.2, 1.2), dist = rng.uniform(0.6, 1.1);
    const RobotBasePose<double> c{dist * std::cos(angle), dist * std::sin(angle),
                                  angle + toorad::kPi + rng.uniform(-0.5, 0.5), rng.uniform(0, 0.3)};
    std::vector<RobotGoal<double>> goals(6);
    for (int g = 0; g < 6; ++g) {
      goals[static_cast<std::size_t>(g)].X_WG.linear() =
          Eigen::AngleAxisd{rng.uniform(-toorad::kPi, toorad::kPi),
                            V3{rng.normal(), rng.normal(), rng.normal()}.normalized()}
              .toRotationMatrix();
      goals[static_cast<std::size_t>(g)].X_WG.translation() =
          V3{rng.uniform(0.1, 0.5), rng.uniform(0.0, 0.5), rng.uniform(0.6, 1.1)};
    }
    const RobotReachScore<double> s = robot_reach_score(model, goals, c, env, ws);
    if (s.status != RobotReachStatus::Ok) continue;
    const Iso3<double> X_WB = base_footprint_pose(c);
    // By brute force: a node is a free solution with an edge from a node of the previous goal.
    std::vector<Vec<double, 7>> previous_nodes;
    const std::array<bool, 7> continuous = {false, false, false, false, true, false, true};
    for (int g = 0; g < 6; ++g) {
      const GoalOutcome o = ws.outcome(g);
      if (o == GoalOutcome::NotEvaluated || o == GoalOutcome::OutOfReach || o == GoalOutcome::NoIkSolution) break;
      const auto& ik = ws.ik_solutions(g);
      int free_count = 0;
      std::vector<Vec<double, 7>> nodes;
      for (int k = 0; k < ik.size(); ++k) {
        SerialChainData<double, 8> data;
        forward_kinematics(model.chain(), data, pr2_full_config(c[3], ik[k]));
        Pr2Shapes<double> posed;
        pose_pr2_primitives(model, X_WB, data, posed);
        bool free = !pr2_self_collision(model, posed);
        for (int i = 0; i < Pr2Model<double>::kPrimitives; ++i)
          if (model.primitives()[static_cast<std::size_t>(i)].link >= 1 &&
              first_collision(world, posed.shapes[static_cast<std::size_t>(i)]) >= 0)
            free = false;
        bool linked = g == 0;
        for (const auto& p : previous_nodes) linked = linked || joint_step_within(p, ik[k], continuous);
        free_count += free;
        if (free && linked) nodes.push_back(ik[k]);
      }
      INFO("trial " << trial << " goal " << g);
      CHECK(ws.valid_solutions(g) == static_cast<int>(nodes.size()));
      if (nodes.empty()) {  // this goal ends the path: free solutions that none links to are NoEdge
        CHECK(o == (free_count > 0 ? GoalOutcome::NoEdge : GoalOutcome::InCollision));
        CHECK(s.depth == g);
        no_edge += o == GoalOutcome::NoEdge;
      }
      ++goals_checked;
      partial += free_count > 0 && free_count < ik.size();
      previous_nodes = nodes;
    }
  }
  CHECK(goals_checked > 100);
  CHECK(partial > 10);  // goals where the person blocks some solutions but not all
  CHECK(no_edge > 10);  // goals with free solutions that no path reaches
}

TEST_CASE("dressing: the base in collision and bad input", "[dressing]") {
  const ReachScene scene(4);
  RobotReachWorkspace<double> ws(4);
  CollisionWorld<double> world;
  world.add(CollisionShape<double>::of(TaperedCapsule<double>{V3(5, 5, 0), V3(5, 5, 1), 0.1, 0.1}), "far");
  world.add(CollisionShape<double>::of(
                TaperedCapsule<double>{V3(scene.c[0], scene.c[1], 0.1), V3(scene.c[0], scene.c[1], 0.5), 0.1, 0.1}),
            "post under the robot");
  RobotEnvironment<double> env;
  env.obstacles = &world;
  const RobotReachScore<double> s = robot_reach_score(scene.model, scene.goals, scene.c, env, ws);
  CHECK(s.status == RobotReachStatus::BaseInCollision);
  CHECK(s.base_obstacle == 1);
  CHECK(s.reach == 0);
  CHECK(ws.outcome(0) == GoalOutcome::NotEvaluated);
  RobotBasePose<double> bad = scene.c;
  bad[3] = 0.5;  // spine above its limit
  CHECK(robot_reach_score(scene.model, scene.goals, bad, {}, ws).status == RobotReachStatus::InvalidInput);
  bad = scene.c;
  bad[0] = std::nan("");
  CHECK(robot_reach_score(scene.model, scene.goals, bad, {}, ws).status == RobotReachStatus::InvalidInput);
  RobotReachWorkspace<double> small(2);
  CHECK(robot_reach_score(scene.model, scene.goals, scene.c, {}, small).status == RobotReachStatus::InvalidInput);
  RobotReachOptions<double> options;
  options.phi = 1.5;
  CHECK(robot_reach_score(scene.model, scene.goals, scene.c, {}, ws, options).status == RobotReachStatus::InvalidInput);
  CHECK(robot_reach_score(scene.model, std::vector<RobotGoal<double>>{}, scene.c, {}, ws).reach == 0);
  CHECK(std::string(to_string(GoalOutcome::NoEdge)) == "no_edge");
}

TEST_CASE("dressing: the robot score allocates nothing once its workspace exists", "[dressing][alloc]") {
  const ReachScene scene(8);
  CollisionWorld<double> world = test::person_world();
  RobotEnvironment<double> env;
  env.obstacles = &world;
  auto ws = std::make_unique<RobotReachWorkspace<double>>(8);
  double sink =
      robot_reach_score(scene.model, scene.goals, scene.c, env, *ws).manipulability;  // sizes the obstacle index
  world.add(CollisionShape<double>::of(TaperedCapsule<double>{V3(9, 9, 9), V3(9, 9, 9), 0.1, 0.1}), "grown");
  sink += robot_reach_score(scene.model, scene.goals, scene.c, env, *ws).manipulability;  // the world grew: resize once
  // Joint steps too small for the motion: every solution after goal 0 is unlinked, and the goal
  // that ends the path is swept again to tell NoEdge from InCollision.
  RobotReachOptions<double> tiny_steps;
  tiny_steps.max_joint_step = 1e-3;
  long count = 0;
  int depth = 0;
  GoalOutcome stop = GoalOutcome::OnPath;
  {
    test::AllocScope scope;
    for (int i = 0; i < 3; ++i) sink += robot_reach_score(scene.model, scene.goals, scene.c, env, *ws).manipulability;
    depth = robot_reach_score(scene.model, scene.goals, scene.c, env, *ws, tiny_steps).depth;
    stop = ws->outcome(depth);
    count = scope.count();
  }
  REQUIRE(count == 0);
  CHECK(sink > 0);
  CHECK(depth == 1);
  CHECK(stop == GoalOutcome::NoEdge);
}
