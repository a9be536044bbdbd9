// XPBD cloth throughput: particle-iterations per second (particles × substeps × iterations per
// second of CPU), for a sheet gripped along one edge and swept back and forth by the tool over a
// forearm, hand and upper-arm capsule, with stretch + bending + tethers + collisions and friction
// (and stretch only, for the kernel's ceiling), float and double, ~1,000 and ~4,000 particles; and
// one whole sleeve trial.
//
//   build/release/bench/bench_cloth --benchmark_min_time=0.5
//
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <vector>

#include <toorad/cloth.hpp>

namespace {

template <class Scalar>
struct Scene {
  toorad::ClothModel<Scalar> model;
  toorad::ClothData<Scalar> data;
  int frame = 0;

  static toorad::ClothMesh<Scalar> mesh(int side) {
    auto m = toorad::make_grid_mesh<Scalar>({Scalar(-0.25), Scalar(-0.25), Scalar(0.15)}, {Scalar(0.5), 0, 0},
                                            {0, Scalar(0.5), 0}, side, side, Scalar(0.05));
    for (int i = 0; i < side; ++i) m.gripped.push_back(i);
    return m;
  }
  static toorad::ClothOptions<Scalar> parameters(bool bending) {
    toorad::ClothOptions<Scalar> p;
    p.damping = Scalar(0.5);
    if (!bending) p.bending_compliance = std::numeric_limits<Scalar>::infinity();
    return p;
  }
  Scene(int side, bool bending) : model(mesh(side), parameters(bending)), data(model) {
    using V = toorad::Vec<Scalar, 3>;
    const std::vector<toorad::TaperedCapsule<Scalar>> arm = {
        toorad::make_tapered_capsule<Scalar>(V(Scalar(-0.30), 0, 0), V(Scalar(-0.05), 0, 0), Scalar(0.0751),
                                             Scalar(0.0552)),
        toorad::make_tapered_capsule<Scalar>(V(Scalar(-0.05), 0, 0), V(Scalar(0.19), 0, 0), Scalar(0.0552),
                                             Scalar(0.0528)),
        toorad::make_tapered_capsule<Scalar>(V(Scalar(0.19), 0, 0), V(Scalar(0.25), 0, 0), Scalar(0.0528),
                                             Scalar(0.05))};
    toorad::set_colliders(model, data, arm);
    for (int f = 0; f < 60; ++f) advance();  // drape first
  }
  void advance() noexcept {
    toorad::Iso3<Scalar> X_WT = toorad::Iso3<Scalar>::Identity();
    X_WT.translation().y() = Scalar(0.15) * std::sin(Scalar(frame) * Scalar(0.05));
    ++frame;
    toorad::step(model, data, X_WT);
  }
};

template <class Scalar>
void BM_ClothFrame(benchmark::State& state) {
  Scene<Scalar> scene(static_cast<int>(state.range(0)), state.range(1) != 0);
  for (auto _ : state) {
    scene.advance();
    benchmark::DoNotOptimize(scene.data.x.data());
  }
  const auto& p = scene.model.parameters();
  const double per_frame = double(scene.model.particle_count()) * p.substeps * p.iterations;
  state.counters["particles"] = scene.model.particle_count();
  state.counters["particle_it/s"] =
      benchmark::Counter(per_frame * double(state.iterations()), benchmark::Counter::kIsRate);
}

/// One whole sleeve trial (settle 1 s, pull 0.7 m at 0.15 m/s, hold; ~350 frames of the default
/// 1,150-particle sleeve at 15 substeps) along the 50th-percentile forearm, tool at (0, 0.10 m).
void BM_SleeveTrial(benchmark::State& state) {
  using V = toorad::Vec<double, 3>;
  const toorad::SleeveOptions<double> parameters;
  const auto sleeve = toorad::make_sleeve(parameters);
  const toorad::ClothModel<double> model(sleeve.mesh, parameters.cloth);
  toorad::ClothData<double> data(model);
  const V elbow = V::Zero(), wrist(0.257, 0, 0), fist(0.257 + 0.074, 0, 0);
  const auto arm = toorad::make_sleeve_arm<double>({toorad::make_tapered_capsule<double>(elbow, wrist, 0.033, 0.0215),
                                                    toorad::make_tapered_capsule<double>(wrist, fist, 0.0215, 0.042)});
  const auto path = toorad::straight_pull_path(arm, 0.0, 0.10);
  std::size_t frames = 0;
  for (auto _ : state) {
    const auto result = toorad::run_sleeve_trial(model, data, sleeve, arm, path);
    frames = result.frames.size();
    benchmark::DoNotOptimize(result.verdict.outcome);
  }
  state.counters["pull_frames"] = double(frames);
}

}  // namespace

BENCHMARK(BM_SleeveTrial)->Unit(benchmark::kMillisecond);

// Args: (grid side, bending on). 32² = 1,024 and 64² = 4,096 particles; 20 substeps × 1 iteration.
BENCHMARK_TEMPLATE(BM_ClothFrame, float)->Args({32, 1})->Args({64, 1})->Args({32, 0})->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_ClothFrame, double)->Args({32, 1})->Args({64, 1})->Args({32, 0})->Unit(benchmark::kMicrosecond);
