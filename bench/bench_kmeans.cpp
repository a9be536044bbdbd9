// K-means (k-means++ seeding, Lloyd, n_init = 10) on 4-D data shaped like TOORAD's feasible arm
// configurations: n points in three Gaussian clusters (σ 0.15 rad) plus 20 % uniform background
// over a 2 rad box, k = 3.
//
//   build/release/bench/bench_kmeans --benchmark_min_time=0.5
//
// If TOORAD_KMEANS_DATA names a file written by bench/compare_sklearn.py ("n k" then n lines of
// 4 coordinates), the program first clusters it once and writes "inertia iterations" to
// TOORAD_KMEANS_RESULT, for the script to compare with scikit-learn's KMeans.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include <toorad/core/parallel.hpp>
#include <toorad/core/random.hpp>
#include <toorad/optim/kmeans.hpp>

namespace {

using Points = Eigen::Matrix<double, 4, Eigen::Dynamic>;

Points feasible_like(int n) {
  toorad::Rng rng(2019);
  Points x(4, n);
  const double centres[3][4] = {{0.3, 0.2, 0.9, 1.2}, {1.1, -0.3, 0.4, 0.6}, {0.6, 0.5, 1.4, 1.8}};
  for (int j = 0; j < n; ++j) {
    if (rng.uniform() < 0.2) {
      for (int i = 0; i < 4; ++i) x(i, j) = rng.uniform(-0.2, 1.8);
    } else {
      const auto c = rng.uniform_int(3);
      for (int i = 0; i < 4; ++i) x(i, j) = centres[c][i] + 0.15 * rng.normal();
    }
  }
  return x;
}

void BM_Kmeans(benchmark::State& state) {
  const Points x = feasible_like(static_cast<int>(state.range(0)));
  toorad::KmeansOptions options;
  for (auto _ : state) benchmark::DoNotOptimize(toorad::kmeans(x, 3, options).inertia);
  state.SetItemsProcessed(state.iterations() * x.cols());
}

void BM_KmeansTwoThreads(benchmark::State& state) {
  const Points x = feasible_like(static_cast<int>(state.range(0)));
  toorad::ThreadPool pool(2);
  toorad::KmeansOptions options;
  options.pool = &pool;
  for (auto _ : state) benchmark::DoNotOptimize(toorad::kmeans(x, 3, options).inertia);
  state.SetItemsProcessed(state.iterations() * x.cols());
}

// The comparison run for bench/compare_sklearn.py, before any benchmark.
const bool kCompared = [] {
  const char* data = std::getenv("TOORAD_KMEANS_DATA");
  const char* result = std::getenv("TOORAD_KMEANS_RESULT");
  if (data == nullptr || result == nullptr) return false;
  std::ifstream in(data);
  int n = 0, k = 0;
  if (!(in >> n >> k) || n <= 0 || k <= 0) throw std::runtime_error(std::string("bad header in ") + data);
  Points x(4, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < 4; ++i) in >> x(i, j);
  if (!in) throw std::runtime_error(std::string("truncated data in ") + data);
  const auto r = toorad::kmeans(x, k, toorad::KmeansOptions{});
  std::FILE* f = std::fopen(result, "w");
  if (f == nullptr) throw std::runtime_error(std::string("cannot write ") + result);
  std::fprintf(f, "%.17g %d\n", r.inertia, r.iterations);
  std::fclose(f);
  return true;
}();

}  // namespace

BENCHMARK(BM_Kmeans)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KmeansTwoThreads)->Arg(100000)->Unit(benchmark::kMillisecond);
