#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <toorad/core/check.hpp>
#include <toorad/core/parallel.hpp>
#include <toorad/core/random.hpp>
#include <toorad/optim/kmeans.hpp>

#include "support/invalid_argument.hpp"

using namespace toorad;

namespace {

// Σ‖x_j − c_label(j)‖², recomputed independently.
template <class Scalar, int D>
double inertia_of(const Eigen::Matrix<Scalar, D, Eigen::Dynamic>& x, const Eigen::Matrix<Scalar, D, Eigen::Dynamic>& c,
                  const std::vector<int>& labels) {
  double sum = 0;
  for (Eigen::Index j = 0; j < x.cols(); ++j)
    sum += static_cast<double>((x.col(j) - c.col(labels[static_cast<std::size_t>(j)])).squaredNorm());
  return sum;
}

// The optimal k-means inertia by enumerating all k^n labelings (centres = cluster means).
double brute_force_optimum(const Eigen::MatrixXd& x, int k) {
  const auto n = static_cast<int>(x.cols());
  std::vector<int> label(static_cast<std::size_t>(n), 0);
  double best = std::numeric_limits<double>::infinity();
  for (;;) {
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(x.rows(), k);
    std::vector<int> counts(static_cast<std::size_t>(k), 0);
    for (int j = 0; j < n; ++j) {
      sums.col(label[static_cast<std::size_t>(j)]) += x.col(j);
      ++counts[static_cast<std::size_t>(label[static_cast<std::size_t>(j)])];
    }
    double total = 0;
    for (int j = 0; j < n; ++j) {
      const int c = label[static_cast<std::size_t>(j)];
      total += (x.col(j) - sums.col(c) / counts[static_cast<std::size_t>(c)]).squaredNorm();
    }
    best = std::min(best, total);
    int i = 0;
    while (i < n && ++label[static_cast<std::size_t>(i)] == k) label[static_cast<std::size_t>(i++)] = 0;
    if (i == n) return best;
  }
}

template <int D>
void check_nearest_centres(const Eigen::Matrix<double, D, Eigen::Dynamic>& x, const KmeansResult<double, D>& r) {
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    const double own = (x.col(j) - r.centers.col(r.labels[static_cast<std::size_t>(j)])).squaredNorm();
    for (Eigen::Index c = 0; c < r.centers.cols(); ++c) REQUIRE(own <= (x.col(j) - r.centers.col(c)).squaredNorm());
  }
}

}  // namespace

TEST_CASE("kmeans: scikit-learn's documented example", "[kmeans]") {
  // sklearn.cluster.KMeans docstring: these six points, n_clusters = 2 → centres (10, 2) and (1, 2).
  Eigen::Matrix<double, 2, Eigen::Dynamic> x(2, 6);
  x << 1, 1, 1, 10, 10, 10,  //
      2, 4, 0, 2, 4, 0;
  const auto r = kmeans(x, 2, KmeansOptions{});
  REQUIRE(r.inertia == 16.0);
  REQUIRE(r.converged);
  const int a = r.labels[0];
  REQUIRE(r.centers.col(a) == Eigen::Vector2d(1, 2));
  REQUIRE(r.centers.col(1 - a) == Eigen::Vector2d(10, 2));
  REQUIRE(r.labels == std::vector<int>{a, a, a, 1 - a, 1 - a, 1 - a});
}

TEST_CASE("kmeans: tiny sets reach the brute-force optimum", "[kmeans]") {
  Rng rng(7);
  int optimal = 0, sets = 0;
  for (int t = 0; t < 150; ++t) {
    const int n = 4 + static_cast<int>(rng.uniform_int(4));  // 4..7 points
    const int k = 2 + static_cast<int>(rng.uniform_int(2));  // 2..3 clusters
    Eigen::MatrixXd x(2, n);
    for (Eigen::Index j = 0; j < n; ++j) x.col(j) = Eigen::Vector2d{rng.uniform(), rng.uniform()};
    KmeansOptions options;
    options.seed = static_cast<std::uint64_t>(t);
    const auto r = kmeans(x, k, options);
    const double best = brute_force_optimum(x, k);
    // Never below the optimum (it is the optimum), and consistent with its own labels/centres.
    REQUIRE(r.inertia >= best * (1 - 1e-12));
    REQUIRE(r.inertia == Approx(inertia_of(x, r.centers, r.labels)).epsilon(1e-12));
    ++sets;
    optimal += r.inertia <= best * (1 + 1e-9) ? 1 : 0;
  }
  // Lloyd can stop in a local optimum; ten k-means++ restarts find the global one on nearly all.
  REQUIRE(optimal >= sets - 2);
}

TEST_CASE("kmeans: separated blobs give back their centres", "[kmeans]") {
  Rng rng(11);
  const Eigen::Matrix<double, 4, 3> truth = (Eigen::Matrix<double, 4, 3>() << 0, 1, 0,  //
                                             0, 0, 1,                                   //
                                             0, 1, 1,                                   //
                                             0, 0, -1)
                                                .finished();
  const int per = 300;
  Eigen::Matrix<double, 4, Eigen::Dynamic> x(4, 3 * per);
  for (int b = 0; b < 3; ++b)
    for (int j = 0; j < per; ++j)
      for (int i = 0; i < 4; ++i) x(i, b * per + j) = truth(i, b) + 0.05 * rng.normal();
  const auto r = kmeans(x, 3, KmeansOptions{});
  REQUIRE(r.converged);
  for (int b = 0; b < 3; ++b) {
    // The cluster of the blob's first point holds exactly that blob, its centre near the truth.
    const int c = r.labels[static_cast<std::size_t>(b * per)];
    for (int j = 0; j < per; ++j) REQUIRE(r.labels[static_cast<std::size_t>(b * per + j)] == c);
    REQUIRE((r.centers.col(c) - truth.col(b)).norm() < 0.02);
  }
  // Expected inertia ≈ n·D·σ² = 900·4·0.0025 = 9.
  REQUIRE(r.inertia == Approx(9.0).epsilon(0.1));
  check_nearest_centres<4>(x, r);
}

TEST_CASE("kmeans: deterministic for a seed and for any thread count", "[kmeans]") {
  Rng rng(13);
  Eigen::Matrix<double, 3, Eigen::Dynamic> x(3, 2000);
  for (Eigen::Index j = 0; j < x.cols(); ++j) x.col(j) = Eigen::Vector3d{rng.uniform(), rng.uniform(), rng.uniform()};
  KmeansOptions options;
  options.seed = 99;
  options.n_init = 6;
  const auto serial = kmeans(x, 5, options);
  const auto again = kmeans(x, 5, options);
  REQUIRE(again.centers == serial.centers);
  REQUIRE(again.labels == serial.labels);
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    options.pool = &pool;
    const auto parallel = kmeans(x, 5, options);
    REQUIRE(parallel.centers == serial.centers);
    REQUIRE(parallel.labels == serial.labels);
    REQUIRE(parallel.inertia == serial.inertia);
    REQUIRE(parallel.best_init == serial.best_init);
  }
  check_nearest_centres<3>(x, serial);
}

TEST_CASE("kmeans: duplicates and k equal to n give zero inertia without NaN", "[kmeans]") {
  Eigen::Matrix<double, 2, Eigen::Dynamic> same = Eigen::Matrix<double, 2, Eigen::Dynamic>::Constant(2, 6, 0.5);
  const auto r = kmeans(same, 3, KmeansOptions{});
  REQUIRE(r.inertia == 0.0);
  REQUIRE(r.centers.allFinite());
  for (int label : r.labels) REQUIRE((label >= 0 && label < 3));

  Eigen::Matrix<double, 2, Eigen::Dynamic> x(2, 5);
  x << 0, 1, 2, 3, 4,  //
      0, 1, 0, 1, 0;
  const auto all = kmeans(x, 5, KmeansOptions{});
  REQUIRE(all.inertia == 0.0);
  std::vector<int> sorted = all.labels;
  std::sort(sorted.begin(), sorted.end());
  REQUIRE(sorted == std::vector<int>{0, 1, 2, 3, 4});

  // Two distinct values, three clusters: one cluster stays empty-handed, nothing breaks.
  Eigen::Matrix<double, 1, Eigen::Dynamic> two(1, 6);
  two << 0, 0, 0, 1, 1, 1;
  const auto r2 = kmeans(two, 3, KmeansOptions{});
  REQUIRE(r2.inertia == 0.0);
  REQUIRE(r2.centers.allFinite());
}

TEST_CASE("kmeans: float and dynamic-size points", "[kmeans]") {
  Rng rng(17);
  Eigen::MatrixXf x(5, 400);
  for (Eigen::Index j = 0; j < x.cols(); ++j)
    for (Eigen::Index i = 0; i < 5; ++i) x(i, j) = static_cast<float>((j % 2 == 0 ? 0.0 : 3.0) + 0.1 * rng.normal());
  const auto r = kmeans(x, 2, KmeansOptions{});
  REQUIRE(r.centers.rows() == 5);
  REQUIRE(r.centers.cols() == 2);
  REQUIRE(r.labels[0] != r.labels[1]);
  REQUIRE(static_cast<double>(r.inertia) == Approx(400 * 5 * 0.01).epsilon(0.15));
}

TEST_CASE("kmeans: bad input is an InvalidArgument naming the field", "[kmeans]") {
  using test::invalid_argument_message;
  Eigen::Matrix<double, 2, Eigen::Dynamic> x = Eigen::Matrix<double, 2, Eigen::Dynamic>::Random(2, 4);
  REQUIRE(invalid_argument_message([&] { kmeans(x, 5, KmeansOptions{}); }).find("k = 5: must be in [1, 4]") !=
          std::string::npos);
  REQUIRE(invalid_argument_message([&] { kmeans(x, 0, KmeansOptions{}); }).find("k = 0") != std::string::npos);
  REQUIRE(invalid_argument_message([&] {
            kmeans(Eigen::Matrix<double, 2, Eigen::Dynamic>(2, 0), 1, KmeansOptions{});
          }).find("0 columns") != std::string::npos);
  KmeansOptions bad;
  bad.n_init = 0;
  REQUIRE(invalid_argument_message([&] { kmeans(x, 2, bad); }).find("KmeansOptions.n_init = 0") != std::string::npos);
  bad = KmeansOptions{};
  bad.max_iterations = -3;
  REQUIRE(invalid_argument_message([&] { kmeans(x, 2, bad); }).find("KmeansOptions.max_iterations = -3") !=
          std::string::npos);
  bad = KmeansOptions{};
  bad.tolerance = -1e-3;
  REQUIRE(invalid_argument_message([&] { kmeans(x, 2, bad); }).find("KmeansOptions.tolerance = -0.001") !=
          std::string::npos);
  x(1, 2) = std::numeric_limits<double>::quiet_NaN();
  REQUIRE(invalid_argument_message([&] { kmeans(x, 2, KmeansOptions{}); }).find("points(1, 2) = nan") !=
          std::string::npos);
}
