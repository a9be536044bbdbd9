#include <catch2/catch.hpp>

#include <memory>
#include <vector>

#include <toorad/core/types.hpp>
#include <toorad/dressing/robot_reach_score.hpp>
#include <toorad/dressing/robot_search.hpp>
#include <toorad/geometry/collision_world.hpp>
#include <toorad/robot/pr2_ik.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/robot_base_pose.hpp>

#include "support/alloc_guard.hpp"
#include "support/person_world.hpp"

using namespace toorad;

namespace {

// Goals made by forward kinematics of a smooth arm motion from a known robot configuration, so a
// configuration that reaches all of them exists; the search starts from a seed away from it.
struct SearchScene {
  Pr2Model<double> model;
  RobotBasePose<double> truth = RobotBasePose<double>(0.9, -0.4, 2.6, 0.2);
  std::vector<RobotGoal<double>> goals;
  RobotSearchOptions<double> options;
  SearchScene() {
    Vec<double, 7> q;
    q << -0.6, 0.3, -1.2, -1.1, 0.4, -0.9, 0.2;
    const Iso3<double> X_WB = base_footprint_pose(truth);
    for (int g = 0; g < 6; ++g) {
      Vec<double, 7> qg = q;
      qg[0] += 0.05 * g;
      qg[3] += 0.03 * g;
      RobotGoal<double> goal;
      goal.X_WG = X_WB * pr2_tool_pose(model, pr2_full_config(truth[3], qg));
      goals.push_back(goal);
    }
    options.seeds = {RobotBasePose<double>(truth.coeffs() + Vec<double, 4>(0.12, -0.1, 0.2, 0.05)),
                     RobotBasePose<double>(-0.5, 0.8, 0.0, 0.1)};
    options.population = 10;
    options.iterations = 12;
  }
};

}  // namespace

TEST_CASE("dressing: the robot search reaches every goal and reports the score of its best configuration",
          "[dressing]") {
  const SearchScene scene;
  RobotSearchWorkspace<double> ws(scene.model, scene.options, 8);
  const RobotSearchResult<double> r = robot_search(scene.model, scene.goals, {}, ws);
  CHECK(r.score.complete);
  CHECK(r.score.reach == 1);
  CHECK(r.value == scene.options.alpha * r.score.reach + scene.options.beta * r.score.manipulability);
  CHECK(r.penalty == -r.value);
  CHECK(r.evaluations > 0);
  CHECK(r.evaluations <= 2 * 12 * 10);
  // The reported score is the one of the reported configuration.
  RobotReachWorkspace<double> check(8);
  const RobotReachScore<double> again = robot_reach_score(scene.model, scene.goals, r.config, {}, check);
  CHECK(again.reach == r.score.reach);
  CHECK(again.manipulability == r.score.manipulability);
  // And it is at least as good as the best seed's.
  for (const RobotBasePose<double>& seed : scene.options.seeds) {
    const RobotReachScore<double> s = robot_reach_score(
        scene.model, scene.goals, RobotSearchWorkspace<double>::clamp_seed(scene.model, seed), {}, check);
    CHECK(r.value >= scene.options.alpha * s.reach + scene.options.beta * s.manipulability);
  }
}

TEST_CASE("dressing: the robot search is deterministic and independent of the workspace's history", "[dressing]") {
  const SearchScene scene;
  RobotSearchWorkspace<double> a(scene.model, scene.options, 8), b(scene.model, scene.options, 8);
  const RobotSearchResult<double> first = robot_search(scene.model, scene.goals, {}, a);
  const std::vector<RobotGoal<double>> other(scene.goals.begin(), scene.goals.begin() + 3);
  (void)robot_search(scene.model, other, {}, b);  // b has run another search before
  const RobotSearchResult<double> second = robot_search(scene.model, scene.goals, {}, b);
  CHECK(first.config == second.config);
  CHECK(first.penalty == second.penalty);
  CHECK(first.evaluations == second.evaluations);
  RobotSearchOptions<double> reseeded = scene.options;
  reseeded.seed = 7;
  RobotSearchWorkspace<double> c(scene.model, reseeded, 8);
  CHECK(first.config != robot_search(scene.model, scene.goals, {}, c).config);
}

TEST_CASE("dressing: bad robot search options are rejected with the field", "[dressing]") {
  const SearchScene scene;
  RobotSearchOptions<double> o = scene.options;
  o.population = 1;
  CHECK_THROWS_WITH((RobotSearchWorkspace<double>(scene.model, o)), Catch::Contains("population = 1"));
  o = scene.options;
  o.seeds.clear();
  CHECK_THROWS_WITH((RobotSearchWorkspace<double>(scene.model, o)), Catch::Contains("seeds is empty"));
  o = scene.options;
  o.sigma[2] = 0;
  CHECK_THROWS_WITH((RobotSearchWorkspace<double>(scene.model, o)), Catch::Contains("sigma[2] = 0"));
  o = scene.options;
  o.c_mean = 1.5;
  CHECK_THROWS_WITH((RobotSearchWorkspace<double>(scene.model, o)), Catch::Contains("c_mean = 1.5"));
}

TEST_CASE("dressing: a robot search allocates nothing once its workspace has run", "[dressing][alloc]") {
  const SearchScene scene;
  CollisionWorld<double> world = test::person_world();
  RobotEnvironment<double> env;
  env.obstacles = &world;
  auto ws = std::make_unique<RobotSearchWorkspace<double>>(scene.model, scene.options, 8);
  double sink = robot_search(scene.model, scene.goals, env, *ws).value;  // sizes the obstacle index
  long count = 0;
  {
    test::AllocScope scope;
    sink += robot_search(scene.model, scene.goals, env, *ws).value;
    count = scope.count();
  }
  REQUIRE(count == 0);
  CHECK(sink >= 0);
}
