// PR2 kinematics, closed-form IK, dexterity, the layered IK graph and the full robot score.
//
//   build/release/bench/bench_robot --benchmark_min_time=0.5
//
// KDL's and IKFast's figures on the same machine kind, measured outside this binary, are in
// docs/performance.md.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include <toorad/body/human_model.hpp>
#include <toorad/body/wheelchair.hpp>
#include <toorad/control/hardware_interface.hpp>
#include <toorad/core/random.hpp>
#include <toorad/core/types.hpp>
#include <toorad/dexterity/isotropy.hpp>
#include <toorad/dressing/robot_reach_score.hpp>
#include <toorad/geometry/collision_world.hpp>
#include <toorad/ik_graph/layered_graph.hpp>
#include <toorad/robot/pr2_ik.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/robot_base_pose.hpp>

namespace {

using Config = toorad::Vec<double, 8>;

std::vector<Config> random_configs(const toorad::Pr2Model<double>& model, int n) {
  toorad::Rng rng(7);
  std::vector<Config> qs(static_cast<std::size_t>(n));
  for (Config& q : qs)
    for (int i = 0; i < 8; ++i) q[i] = rng.uniform(model.lower()[i], model.upper()[i]);
  return qs;
}

void BM_Pr2ToolPose(benchmark::State& state) {
  const toorad::Pr2Model<double> model;
  const auto qs = random_configs(model, 1024);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(toorad::pr2_tool_pose(model, qs[i]));
    i = (i + 1) % qs.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Pr2Jacobian(benchmark::State& state) {
  const toorad::Pr2Model<double> model;
  const auto qs = random_configs(model, 1024);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(toorad::pr2_jacobian(model, qs[i]));
    i = (i + 1) % qs.size();
  }
  state.SetItemsProcessed(state.iterations());
}

std::vector<toorad::Iso3<double>> reachable_poses(const toorad::Pr2Model<double>& model,
                                                  const std::vector<Config>& qs) {
  std::vector<toorad::Iso3<double>> poses;
  for (const Config& q : qs) poses.push_back(toorad::pr2_tool_pose(model, q));
  return poses;
}

// One closed-form solve at the pose's own upper-arm roll (what IKFast does per free value).
void BM_Pr2IkOneFreeValue(benchmark::State& state) {
  const toorad::Pr2Model<double> model;
  const auto qs = random_configs(model, 1024);
  const auto poses = reachable_poses(model, qs);
  auto out = std::make_unique<toorad::Pr2IkSolutions<double>>();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(toorad::pr2_arm_ik_at(model, poses[i], qs[i][0], qs[i][3], *out));
    i = (i + 1) % qs.size();
  }
  state.SetItemsProcessed(state.iterations());
}

// TOORAD's IK per goal: every solution with the upper-arm roll swept at 0.1 rad (47 values).
void BM_Pr2IkSweep(benchmark::State& state) {
  const toorad::Pr2Model<double> model;
  const auto qs = random_configs(model, 1024);
  const auto poses = reachable_poses(model, qs);
  auto out = std::make_unique<toorad::Pr2IkSolutions<double>>();
  std::size_t i = 0;
  double solutions = 0;
  for (auto _ : state) {
    solutions += toorad::pr2_arm_ik(model, poses[i], qs[i][0], 0.1, *out);
    i = (i + 1) % qs.size();
  }
  state.counters["solutions_per_pose"] = solutions / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
}

void BM_Jlwki(benchmark::State& state) {
  const toorad::Pr2Model<double> model;
  const auto qs = random_configs(model, 256);
  std::vector<toorad::Mat<double, 6, 7>> Js;
  for (const Config& q : qs) Js.push_back(toorad::pr2_jacobian(model, q).rightCols<7>());
  const toorad::Vec<double, 7> lo = model.lower().tail<7>(), hi = model.upper().tail<7>();
  const std::array<bool, 7> continuous = {false, false, false, false, true, false, true};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(toorad::jlwki(Js[i], toorad::Vec<double, 7>(qs[i].tail<7>()), lo, hi, continuous));
    i = (i + 1) % Js.size();
  }
  state.SetItemsProcessed(state.iterations());
}

// Best path through a layered graph of `layers` goals × 30 solutions (about a 0.1 rad sweep's
// count), edges by the 40° joint-step rule on random arm configurations.
void BM_LayeredPath(benchmark::State& state) {
  const int layers = static_cast<int>(state.range(0));
  const toorad::Pr2Model<double> model;
  const auto qs = random_configs(model, layers * 30);
  toorad::Rng rng(9);
  std::vector<double> values(qs.size());
  for (double& v : values) v = rng.uniform();
  const std::array<bool, 8> continuous = model.continuous();
  toorad::LayeredGraphWorkspace<double> ws;
  ws.reserve(static_cast<std::size_t>(layers), qs.size());
  for (auto _ : state) {
    const auto path = toorad::best_layered_path(
        layers, [](int) { return 30; }, [&](int l, int i) { return values[static_cast<std::size_t>(l * 30 + i)]; },
        [&](int l, int i, int j) {
          return toorad::joint_step_within(qs[static_cast<std::size_t>(l * 30 + i)],
                                           qs[static_cast<std::size_t>((l + 1) * 30 + j)], continuous,
                                           1.5);  // wide threshold: random configurations are far apart
        },
        ws);
    benchmark::DoNotOptimize(path.total);
  }
  state.SetItemsProcessed(state.iterations());
}

// The full robot score: the person (16 capsules) and the wheelchair (6 boxes, 2 cylinders) as
// obstacles, goals along a smooth gripper motion next to the person's left arm.
void BM_RobotReachScore(benchmark::State& state) {
  const int goals_count = static_cast<int>(state.range(0));
  const toorad::Pr2Model<double> model;
  const toorad::HumanModel<double> person;
  const toorad::Wheelchair<double> chair;
  toorad::CollisionWorld<double> world, chair_world;
  for (int i = 0; i < toorad::kBodyPartCount; ++i)
    world.add(toorad::CollisionShape<double>::of(person.rest_capsule(static_cast<toorad::BodyPart>(i))), "person");
  for (int i = 0; i < toorad::Wheelchair<double>::kBoxCount; ++i) {
    world.add(toorad::CollisionShape<double>::of(chair.box(i)), "chair");
    chair_world.add(toorad::CollisionShape<double>::of(chair.box(i)), "chair");
  }
  for (int i = 0; i < 2; ++i) world.add(toorad::CollisionShape<double>::of(chair.wheel(i)), "wheel");
  const toorad::RobotBasePose<double> c(0.55, 0.85, -1.9, 0.25);
  const toorad::Iso3<double> X_WB = toorad::base_footprint_pose(c);
  std::vector<toorad::RobotGoal<double>> goals;
  toorad::Vec<double, 7> q;
  q << -0.3, 0.2, -1.4, -1.2, 0.3, -0.8, 0.1;
  for (int g = 0; g < goals_count; ++g) {
    toorad::Vec<double, 7> qg = q;
    qg[0] += 0.4 * g / goals_count;
    qg[3] += 0.3 * g / goals_count;
    toorad::RobotGoal<double> goal;
    goal.X_WG = X_WB * toorad::pr2_tool_pose(model, toorad::pr2_full_config(c[3], qg));
    goal.check_gown_box = g < 3;
    goals.push_back(goal);
  }
  toorad::RobotEnvironment<double> env;
  env.obstacles = &world;
  env.gown_obstacles = &chair_world;
  auto ws = std::make_unique<toorad::RobotReachWorkspace<double>>(goals_count);
  toorad::RobotReachScore<double> score;
  for (auto _ : state) {
    score = toorad::robot_reach_score(model, goals, c, env, *ws);
    benchmark::DoNotOptimize(score.manipulability);
  }
  double solutions = 0, kept = 0;
  for (int g = 0; g < goals_count; ++g) {
    solutions += ws->ik_solutions(g).size();
    kept += ws->valid_solutions(g);
  }
  state.counters["reach"] = score.reach;
  state.counters["ik_solutions_per_goal"] = solutions / goals_count;
  state.counters["kept_per_goal"] = kept / goals_count;
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK(BM_Pr2ToolPose);
BENCHMARK(BM_Pr2Jacobian);
BENCHMARK(BM_Pr2IkOneFreeValue);
BENCHMARK(BM_Pr2IkSweep);
BENCHMARK(BM_Jlwki);
BENCHMARK(BM_LayeredPath)->Arg(8)->Arg(20);
BENCHMARK(BM_RobotReachScore)->Arg(8)->Arg(20)->Unit(benchmark::kMicrosecond);
