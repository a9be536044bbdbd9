// Dressing benchmarks: one configuration through the person's checks, and the paper's full grid
// search (every arm configuration at 2.5° over the default range-of-motion box, 4,789,125 points)
// on 1 and 2 threads. Run:
//   build/release/bench/bench_dressing --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include <toorad/toorad.hpp>

namespace {

using A = toorad::ArmConfig<double>;

double deg(double d) { return d * M_PI / 180.0; }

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
    const auto set = toorad::feasible_grid(scene.ctx, toorad::Side::Left, toorad::SubtaskKind::WholeArm, grid, {}, &pool);
    feasible = set.size();
    benchmark::DoNotOptimize(set.coarse_cost.data());
  }
  state.counters["feasible"] = feasible;
  state.SetItemsProcessed(state.iterations() * grid.size());
}
BENCHMARK(BM_FeasibleGrid)->Name("feasible_grid_2.5deg")->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
