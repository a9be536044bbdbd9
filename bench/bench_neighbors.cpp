// Fixed-radius neighbor classification on the reference set of docs/performance.md: 20,000 training points in
// [0, 1]^4 with 3 labels, r = 0.1, 4,096 queries in the same cube.
//
//   build/release/bench/bench_neighbors --benchmark_min_time=0.5
//
// The data are toorad::Rng draws unless TOORAD_NEIGHBORS_DATA names a file written by
// bench/compare_sklearn.py (which runs scikit-learn on the same data side by side); then
// TOORAD_NEIGHBORS_PREDICTIONS, if set, receives toorad's predictions (uniform, then distance
// weights) for the script to compare with scikit-learn's. nanoflann (Debian's libnanoflann-dev,
// header-only, bench only) is timed on the same data when found: radiusSearch, then a uniform vote.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <toorad/core/random.hpp>
#include <toorad/neighbors/radius_classifier.hpp>

#ifdef TOORAD_HAVE_NANOFLANN
#include <nanoflann.hpp>
#endif

namespace {

using Classifier = toorad::RadiusNeighborsClassifier<double, 4>;
using Points = Eigen::Matrix<double, 4, Eigen::Dynamic>;
constexpr double kRadius = 0.1;

struct DataSet {
  Points points;
  std::vector<int> labels;
  Points queries;
};

DataSet generate() {
  constexpr int kPoints = 20000, kQueries = 4096;
  toorad::Rng rng(2019);
  DataSet d{Points(4, kPoints), std::vector<int>(kPoints), Points(4, kQueries)};
  for (int j = 0; j < kPoints; ++j) {
    for (int i = 0; i < 4; ++i) d.points(i, j) = rng.uniform();
    // Three spatially coherent classes with 10 % label noise, like a cloth-labelled grid.
    const double s = d.points.col(j).sum();
    int label = s < 1.7 ? 0 : (s < 2.3 ? 1 : 2);
    if (rng.uniform() < 0.1) label = static_cast<int>(rng.uniform_int(3));
    d.labels[static_cast<std::size_t>(j)] = label;
  }
  for (int j = 0; j < kQueries; ++j)
    for (int i = 0; i < 4; ++i) d.queries(i, j) = rng.uniform();
  return d;
}

// File format (bench/compare_sklearn.py): "n m", then n lines "x0 x1 x2 x3 label", then m
// lines "x0 x1 x2 x3".
DataSet load(const char* path) {
  std::ifstream in(path);
  int n = 0, m = 0;
  if (!(in >> n >> m) || n <= 0 || m <= 0) throw std::runtime_error(std::string("bad header in ") + path);
  DataSet d{Points(4, n), std::vector<int>(static_cast<std::size_t>(n)), Points(4, m)};
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < 4; ++i) in >> d.points(i, j);
    in >> d.labels[static_cast<std::size_t>(j)];
  }
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < 4; ++i) in >> d.queries(i, j);
  if (!in) throw std::runtime_error(std::string("truncated data in ") + path);
  return d;
}

const DataSet& data() {
  static const DataSet d = [] {
    const char* path = std::getenv("TOORAD_NEIGHBORS_DATA");
    return path != nullptr ? load(path) : generate();
  }();
  return d;
}

Classifier fitted(toorad::Weights weights) {
  Classifier clf(kRadius, weights, 0);
  clf.fit(data().points, data().labels);
  return clf;
}

// Written once (outside any timing) when the comparison script asks for it.
void write_predictions_once() {
  static const bool done = [] {
    const char* path = std::getenv("TOORAD_NEIGHBORS_PREDICTIONS");
    if (path == nullptr) return true;
    std::FILE* f = std::fopen(path, "w");
    if (f == nullptr) throw std::runtime_error(std::string("cannot write ") + path);
    for (toorad::Weights w : {toorad::Weights::Uniform, toorad::Weights::Distance}) {
      const Classifier clf = fitted(w);
      for (Eigen::Index j = 0; j < data().queries.cols(); ++j) {
        const toorad::Vec<double, 4> q = data().queries.col(j);
        std::fprintf(f, "%d\n", clf.predict(q));
      }
    }
    std::fclose(f);
    return true;
  }();
  (void)done;
}

void BM_Fit(benchmark::State& state) {
  for (auto _ : state) {
    Classifier clf(kRadius, toorad::Weights::Uniform);
    clf.fit(data().points, data().labels);
    benchmark::DoNotOptimize(clf.size());
  }
  state.SetItemsProcessed(state.iterations() * data().points.cols());
}

void BM_Predict(benchmark::State& state) {
  write_predictions_once();
  const Classifier clf = fitted(state.range(0) == 0 ? toorad::Weights::Uniform : toorad::Weights::Distance);
  const Points& q = data().queries;
  Eigen::Index j = 0;
  for (auto _ : state) {
    const toorad::Vec<double, 4> x = q.col(j);
    benchmark::DoNotOptimize(clf.predict(x));
    j = j + 1 == q.cols() ? 0 : j + 1;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(state.range(0) == 0 ? "uniform" : "distance");
}

void BM_PassesVeto(benchmark::State& state) {
  const Classifier clf = fitted(toorad::Weights::Uniform);
  const Points& q = data().queries;
  Eigen::Index j = 0;
  for (auto _ : state) {
    const toorad::Vec<double, 4> x = q.col(j);
    benchmark::DoNotOptimize(clf.passes_veto(x, 1, toorad::EmptyBall::Pass));
    j = j + 1 == q.cols() ? 0 : j + 1;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_RadiusNeighbors(benchmark::State& state) {
  const Classifier clf = fitted(toorad::Weights::Uniform);
  const Points& q = data().queries;
  std::vector<int> out;
  out.reserve(1024);
  Eigen::Index j = 0;
  for (auto _ : state) {
    const toorad::Vec<double, 4> x = q.col(j);
    clf.radius_neighbors(x, out);
    benchmark::DoNotOptimize(out.data());
    j = j + 1 == q.cols() ? 0 : j + 1;
  }
  state.SetItemsProcessed(state.iterations());
}

// Reference: every training point tested (what the grid saves).
void BM_BruteForcePredict(benchmark::State& state) {
  const Points& p = data().points;
  const Points& q = data().queries;
  const double r2 = kRadius * kRadius;
  Eigen::Index j = 0;
  for (auto _ : state) {
    int votes[3] = {0, 0, 0};
    for (Eigen::Index k = 0; k < p.cols(); ++k)
      if ((p.col(k) - q.col(j)).squaredNorm() <= r2) ++votes[data().labels[static_cast<std::size_t>(k)]];
    int best = 0;
    for (int c = 1; c < 3; ++c) best = votes[c] > votes[best] ? c : best;
    benchmark::DoNotOptimize(best);
    j = j + 1 == q.cols() ? 0 : j + 1;
  }
  state.SetItemsProcessed(state.iterations());
}

#ifdef TOORAD_HAVE_NANOFLANN
struct NanoflannPoints {
  const Points* points;
  std::size_t kdtree_get_point_count() const { return static_cast<std::size_t>(points->cols()); }
  double kdtree_get_pt(std::size_t idx, std::size_t dim) const {
    return (*points)(static_cast<Eigen::Index>(dim), static_cast<Eigen::Index>(idx));
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using NanoflannTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, NanoflannPoints>, NanoflannPoints, 4>;

void BM_NanoflannPredict(benchmark::State& state) {
  const NanoflannPoints adaptor{&data().points};
  NanoflannTree tree(4, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  const Points& q = data().queries;
  std::vector<std::pair<std::uint32_t, double>> matches;
  matches.reserve(1024);
  const nanoflann::SearchParams params(32, 0, false);
  Eigen::Index j = 0;
  for (auto _ : state) {
    const toorad::Vec<double, 4> x = q.col(j);
    tree.radiusSearch(x.data(), kRadius * kRadius, matches, params);  // squared radius for L2
    int votes[3] = {0, 0, 0};
    for (const auto& m : matches) ++votes[data().labels[m.first]];
    int best = 0;
    for (int c = 1; c < 3; ++c) best = votes[c] > votes[best] ? c : best;
    benchmark::DoNotOptimize(best);
    j = j + 1 == q.cols() ? 0 : j + 1;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_NanoflannPredict);
#endif

}  // namespace

BENCHMARK(BM_Fit)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Predict)->Arg(0)->Arg(1);
BENCHMARK(BM_PassesVeto);
BENCHMARK(BM_RadiusNeighbors);
BENCHMARK(BM_BruteForcePredict);
