// Dressing benchmarks: one configuration through the person's checks, the paper's full grid
// search (every arm configuration at 2.5° over the default range-of-motion box, 4,789,125 points)
// on 1 and 2 threads, and one arm candidate through the `paper` low level. Run:
//   build/release/bench/bench_dressing --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include <toorad/body/arm_kinematics.hpp>
#include <toorad/body/human_model.hpp>
#include <toorad/body/range_of_motion.hpp>
#include <toorad/body/subtask.hpp>
#include <toorad/body/wheelchair.hpp>
#include <toorad/control/hardware_interface.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/parallel.hpp>
#include <toorad/core/random.hpp>
#include <toorad/dressing/arm_feasibility.hpp>
#include <toorad/dressing/arm_grid.hpp>
#include <toorad/dressing/arm_seeds.hpp>
#include <toorad/dressing/dressing_scene.hpp>
#include <toorad/dressing/objective.hpp>
#include <toorad/dressing/planner.hpp>
#include <toorad/dressing/planner_problem.hpp>
#include <toorad/dressing/trajectory_policy.hpp>
#include <toorad/io/profile_json.hpp>
#include <toorad/neighbors/radius_classifier.hpp>

namespace {

using A = toorad::ArmAngles<double>;

double deg(double d) { return d * toorad::kPi / 180.0; }

// The 50th-percentile left arm with its profile's forearm window, the wheelchair, an anchor at the
// right shoulder's top, and a sleeve map of 20,000 labelled configurations spread over the box
// (a third of them not successes), the size of a dense cloth-trial dataset.
struct Scene {
  toorad::HumanModel<double> human;
  toorad::RangeOfMotion<double> rom;
  toorad::Wheelchair<double> chair;
  toorad::RadiusNeighborsClassifier<double, 4> map{deg(7.5), toorad::Weights::Uniform, std::nullopt};
  toorad::ArmFeasibilityContext<double> ctx;
  Scene() {
    rom.forearm_elevation_tolerance_rad = deg(30);
    toorad::Rng rng(3);
    Eigen::Matrix<double, 4, Eigen::Dynamic> points(4, 20000);
    std::vector<int> labels(20000);
    for (int i = 0; i < 20000; ++i) {
      for (int d = 0; d < 4; ++d) points(d, i) = rng.uniform(rom.lower[d], rom.upper[d]);
      labels[static_cast<std::size_t>(i)] = rng.uniform(0.0, 1.0) < 0.67 ? 0 : 1 + (i % 2);
    }
    map.fit(points, labels);
    ctx.human = &human;
    ctx.rom = &rom;
    ctx.wheelchair = &chair;
    ctx.sleeve_map = &map;
    ctx.stretch_anchor = toorad::shoulder_top(human, toorad::Side::Right);
  }
};

void BM_CheckArmConfiguration(benchmark::State& state) {
  const Scene scene;
  toorad::Rng rng(11);
  std::vector<A> configs(1024);
  for (A& a : configs)
    for (int d = 0; d < 4; ++d) a[d] = rng.uniform(scene.rom.lower[d], scene.rom.upper[d]);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto f = toorad::check_arm_configuration(scene.ctx, toorad::Side::Left, toorad::SubtaskKind::WholeArm,
                                                   configs[i++ & 1023]);
    benchmark::DoNotOptimize(f.violation);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CheckArmConfiguration)->Name("check_arm_configuration");

void BM_FeasibleGrid(benchmark::State& state) {
  const Scene scene;
  const auto grid = toorad::make_arm_grid(scene.rom.lower, scene.rom.upper, deg(2.5));
  toorad::ThreadPool pool(static_cast<int>(state.range(0)));
  int feasible = 0;
  for (auto _ : state) {
    const auto set =
        toorad::feasible_grid(scene.ctx, toorad::Side::Left, toorad::SubtaskKind::WholeArm, grid, {}, &pool);
    feasible = set.size();
    benchmark::DoNotOptimize(set.coarse_cost.data());
  }
  state.counters["feasible"] = feasible;
  state.SetItemsProcessed(state.iterations() * grid.size());
}
BENCHMARK(BM_FeasibleGrid)
    ->Name("feasible_grid_2.5deg")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

// The mid level's unit of work: one arm candidate of the 50th-percentile profile's left whole-arm
// subtask evaluated with the `paper` budget's low level (person's checks, 8 goals, a robot search
// of 5 seeds × 20 iterations × 20 robot configurations), as the planner does it, at the arm
// configuration (60°, 0°, 0°, 90°). No sleeve map, no stretch anchor (the first subtask's case).
void BM_SubtaskEvaluation(benchmark::State& state) {
  const toorad::PlannerProblem p = toorad::planner_problem(toorad::default_profile());
  toorad::ArmFeasibilityContext<double> ctx;
  ctx.human = &p.human;
  ctx.rom = &p.left_rom;
  ctx.wheelchair = p.wheelchair ? &*p.wheelchair : nullptr;
  const toorad::DressingScene<double> world(p.human, p.wheelchair);
  const toorad::PlannerOptions budget = toorad::PlannerOptions::paper();
  toorad::SubtaskEvaluator<double> evaluator(p.robot, world, budget.search, budget.sampling, p.weights);
  const A a(deg(60), 0, 0, deg(90));
  toorad::SubtaskEvaluation<double> e;
  for (auto _ : state) {
    e = evaluator.evaluate(ctx, toorad::Side::Left, toorad::SubtaskKind::WholeArm, a, p.checks);
    benchmark::DoNotOptimize(e.cost);
  }
  state.SetLabel(e.human.feasible ? "feasible" : toorad::to_string(e.human.failed));
  state.counters["robot_scores"] = static_cast<double>(e.robot.evaluations);
  state.counters["R_reach"] = e.robot.score.reach;
  state.SetItemsProcessed(state.iterations() * e.robot.evaluations);
}
BENCHMARK(BM_SubtaskEvaluation)->Name("subtask_evaluation_paper")->Unit(benchmark::kMillisecond);

}  // namespace
