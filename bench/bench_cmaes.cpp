// CMA-ES overhead: the cost of ask() + tell() per iteration with a trivial objective (the sphere,
// ~λ·n flops), fixed sizes next to Eigen::Dynamic; construction; a whole n = 4 sphere run.
//
//   build/release/bench/bench_cmaes --benchmark_min_time=0.5
//
// Reported per benchmark iteration = one CMA-ES iteration; items/s = samples (candidates) per second.
#include <benchmark/benchmark.h>

#include <toorad/optim/cmaes.hpp>

namespace {

template <int N>
toorad::Vec<double, N> start_point(int n) {
  return toorad::Vec<double, N>::Constant(n, 3.0);
}

// One CMA-ES iteration (ask, sphere fitness, tell) with pycma's default termination criteria; when
// a run terminates it is reset, so the loop measures steady-state iterations (reset cost included
// once per run, ~0.5 %).
template <int N>
void BM_CmaesIteration(benchmark::State& state) {
  const int n = N == Eigen::Dynamic ? int(state.range(0)) : N;
  toorad::CmaesOptions<double> options;
  options.sigma0 = 0.5;
  options.lambda = int(state.range(1));
  const auto x0 = start_point<N>(n);
  toorad::Cmaes<double, N> es(x0, options);
  for (auto _ : state) {
    const auto& X = es.ask();
    auto& f = es.fitness();
    for (int k = 0; k < es.lambda(); ++k) f[k] = X.col(k).squaredNorm();
    benchmark::DoNotOptimize(es.tell(f));
    if (es.status() != toorad::CmaesStatus::Running) es.reset(x0);
  }
  state.SetItemsProcessed(state.iterations() * es.lambda());
  state.counters["lambda"] = es.lambda();
}

template <int N>
void BM_CmaesConstruct(benchmark::State& state) {
  toorad::CmaesOptions<double> options;
  options.sigma0 = 0.5;
  const auto x0 = start_point<N>(N);
  for (auto _ : state) {
    toorad::Cmaes<double, N> es(x0, options);
    benchmark::DoNotOptimize(&es);
  }
}

// A whole run: construction + sphere from 3·1 with σ0 = 0.5 to f ≤ 1e-8 (≈ 576 evaluations).
void BM_CmaesSphereRun4(benchmark::State& state) {
  toorad::CmaesOptions<double> options;
  options.sigma0 = 0.5;
  options.f_target = 1e-8;
  std::int64_t evaluations = 0;
  for (auto _ : state) {
    options.seed = std::uint64_t(state.iterations() % 64 + 1);
    const auto r = toorad::cmaes_minimize([](const toorad::Vec<double, 4>& x) { return x.squaredNorm(); },
                                          toorad::Vec<double, 4>::Constant(3.0).eval(), options);
    evaluations += r.evaluations;
    benchmark::DoNotOptimize(r.f);
  }
  state.counters["evaluations"] = benchmark::Counter(double(evaluations), benchmark::Counter::kAvgIterations);
}

}  // namespace

// range(0) = n for Dynamic, range(1) = λ (0 = default 4 + ⌊3 ln n⌋).
BENCHMARK_TEMPLATE(BM_CmaesIteration, 4)->Args({4, 0})->Args({4, 20})->Name("cmaes_iteration/fixed/n=4");
BENCHMARK_TEMPLATE(BM_CmaesIteration, 10)->Args({10, 0})->Name("cmaes_iteration/fixed/n=10");
BENCHMARK_TEMPLATE(BM_CmaesIteration, 40)->Args({40, 0})->Name("cmaes_iteration/fixed/n=40");
BENCHMARK_TEMPLATE(BM_CmaesIteration, Eigen::Dynamic)
    ->Args({4, 0})
    ->Args({4, 20})
    ->Args({10, 0})
    ->Args({40, 0})
    ->Name("cmaes_iteration/dynamic");
BENCHMARK_TEMPLATE(BM_CmaesConstruct, 4)->Name("cmaes_construct/fixed/n=4");
BENCHMARK(BM_CmaesSphereRun4)->Name("cmaes_sphere_run/fixed/n=4")->Unit(benchmark::kMicrosecond);
