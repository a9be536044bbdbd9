#pragma once
/// @file
/// K-means clustering as scikit-learn's KMeans does it (algorithm "lloyd", 1.2): greedy k-means++
/// seeding, Lloyd iterations, `n_init` restarts keeping the lowest inertia.
///
/// Behaviour, step by step (scikit-learn 1.2):
/// - Seeding (greedy k-means++, Arthur & Vassilvitskii 2007): the first centre is a uniformly
///   drawn point; each further centre is the best of 2 + ⌊ln k⌋ candidates drawn with probability
///   proportional to the squared distance to the nearest centre so far, "best" = lowest total
///   squared distance once added.
/// - Lloyd: assign every point to its nearest centre (the lowest index wins ties), move each centre
///   to the mean of its points; an empty cluster takes the point farthest from its own centre (the
///   farthest first, one per empty cluster). Stop when no label changes, or when the squared
///   centre shift summed over all centres is ≤ tolerance · (mean over axes of the data's variance),
///   or after max_iterations; then assign once more so that labels and centres agree.
/// - Inertia: Σ_j ‖x_j − c_label(j)‖². The restart of lowest inertia is returned (the first on
///   ties).
/// Restart r draws from Rng(seed, r) only, so the result depends on (data, k, options) alone: the
/// same for every thread count, on every platform.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "toorad/core/check.hpp"
#include "toorad/core/parallel.hpp"
#include "toorad/core/random.hpp"

namespace toorad {

/// Options of kmeans() (scikit-learn's KMeans defaults).
struct KmeansOptions {
  int n_init = 10;             ///< restarts, each seeded by k-means++ (≥ 1)
  int max_iterations = 300;    ///< Lloyd iterations per restart (≥ 1)
  double tolerance = 1e-4;     ///< on the summed squared centre shift, relative to the mean variance (≥ 0)
  std::uint64_t seed = 0;      ///< restart r uses the stream Rng(seed, r)
  ThreadPool* pool = nullptr;  ///< runs restarts in parallel if set; the result does not change
};

/// What kmeans() found (the best restart).
template <class Scalar, int D>
struct KmeansResult {
  Eigen::Matrix<Scalar, D, Eigen::Dynamic> centers;  ///< D×k, column c = centre of cluster c
  std::vector<int> labels;                           ///< cluster of each point, in [0, k)
  Scalar inertia = 0;                                ///< Σ squared distance to the own centre
  int iterations = 0;                                ///< Lloyd iterations of the best restart
  bool converged = false;  ///< the best restart stopped on labels or tolerance, not max_iterations
  int best_init = 0;       ///< index of the best restart
};

namespace detail {

template <class Scalar, int D>
using KmeansPoints = Eigen::Matrix<Scalar, D, Eigen::Dynamic>;

template <class Scalar, int D>
Scalar squared_distance(const KmeansPoints<Scalar, D>& a, Eigen::Index i, const KmeansPoints<Scalar, D>& b,
                        Eigen::Index j) noexcept {
  return (a.col(i) - b.col(j)).squaredNorm();
}

// Greedy k-means++ (scikit-learn's _kmeans_plusplus with unit sample weights).
template <class Scalar, int D>
void kmeans_plusplus(const KmeansPoints<Scalar, D>& x, int k, Rng& rng, KmeansPoints<Scalar, D>& centers) {
  const Eigen::Index n = x.cols();
  const int trials = 2 + static_cast<int>(std::log(static_cast<double>(k)));
  centers.resize(x.rows(), k);
  auto first = static_cast<Eigen::Index>(rng.uniform_int(static_cast<std::uint64_t>(n)));
  centers.col(0) = x.col(first);
  std::vector<double> closest(static_cast<std::size_t>(n)), cumulative(static_cast<std::size_t>(n));
  std::vector<double> candidate(static_cast<std::size_t>(n)), best_candidate(static_cast<std::size_t>(n));
  double potential = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    closest[static_cast<std::size_t>(j)] = static_cast<double>(squared_distance<Scalar, D>(x, j, centers, 0));
    potential += closest[static_cast<std::size_t>(j)];
  }
  for (int c = 1; c < k; ++c) {
    std::partial_sum(closest.begin(), closest.end(), cumulative.begin());
    double best_potential = std::numeric_limits<double>::infinity();
    Eigen::Index best = 0;
    for (int t = 0; t < trials; ++t) {
      // The first point whose cumulative weight reaches u·potential (searchsorted, side left).
      const double target = rng.uniform() * potential;
      auto index = static_cast<Eigen::Index>(std::lower_bound(cumulative.begin(), cumulative.end(), target) -
                                             cumulative.begin());
      index = std::min(index, n - 1);
      double total = 0;
      for (Eigen::Index j = 0; j < n; ++j) {
        const double d = std::min(closest[static_cast<std::size_t>(j)],
                                  static_cast<double>(squared_distance<Scalar, D>(x, j, x, index)));
        candidate[static_cast<std::size_t>(j)] = d;
        total += d;
      }
      if (total < best_potential) {
        best_potential = total;
        best = index;
        best_candidate.swap(candidate);
      }
    }
    centers.col(c) = x.col(best);
    closest.swap(best_candidate);
    potential = best_potential;
  }
}

// Labels every point with its nearest centre (lowest index on ties); returns the inertia and
// writes each point's squared distance to its centre.
template <class Scalar, int D>
double kmeans_assign(const KmeansPoints<Scalar, D>& x, const KmeansPoints<Scalar, D>& centers, std::vector<int>& labels,
                     std::vector<double>& distance) noexcept {
  const Eigen::Index n = x.cols();
  const Eigen::Index k = centers.cols();
  double inertia = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    Scalar best = squared_distance<Scalar, D>(x, j, centers, 0);
    int label = 0;
    for (Eigen::Index c = 1; c < k; ++c) {
      const Scalar d = squared_distance<Scalar, D>(x, j, centers, c);
      if (d < best) {
        best = d;
        label = static_cast<int>(c);
      }
    }
    labels[static_cast<std::size_t>(j)] = label;
    distance[static_cast<std::size_t>(j)] = static_cast<double>(best);
    inertia += static_cast<double>(best);
  }
  return inertia;
}

// Moves every centre to the mean of its points; empty clusters take the farthest points (from
// their own centres, the farthest first), as scikit-learn's _relocate_empty_clusters does.
template <class Scalar, int D>
void kmeans_update(const KmeansPoints<Scalar, D>& x, const std::vector<int>& labels,
                   const std::vector<double>& distance, KmeansPoints<Scalar, D>& centers) {
  const Eigen::Index n = x.cols();
  const Eigen::Index k = centers.cols();
  Eigen::Matrix<double, D, Eigen::Dynamic> sums = Eigen::Matrix<double, D, Eigen::Dynamic>::Zero(x.rows(), k);
  std::vector<Eigen::Index> counts(static_cast<std::size_t>(k), 0);
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto c = static_cast<Eigen::Index>(labels[static_cast<std::size_t>(j)]);
    sums.col(c) += x.col(j).template cast<double>();
    ++counts[static_cast<std::size_t>(c)];
  }
  std::vector<Eigen::Index> empty;
  for (Eigen::Index c = 0; c < k; ++c)
    if (counts[static_cast<std::size_t>(c)] == 0) empty.push_back(c);
  if (!empty.empty()) {
    // The len(empty) points farthest from their centres (lower index first on ties); only those
    // are ordered.
    std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), Eigen::Index{0});
    const auto farthest = order.begin() + static_cast<std::ptrdiff_t>(empty.size());
    std::partial_sort(order.begin(), farthest, order.end(), [&](Eigen::Index a, Eigen::Index b) {
      const double da = distance[static_cast<std::size_t>(a)], db = distance[static_cast<std::size_t>(b)];
      return da > db || (da == db && a < b);
    });
    for (std::size_t e = 0; e < empty.size(); ++e) {
      const Eigen::Index j = order[e];
      const auto from = static_cast<Eigen::Index>(labels[static_cast<std::size_t>(j)]);
      if (counts[static_cast<std::size_t>(from)] <= 1) continue;  // never empty another cluster
      sums.col(from) -= x.col(j).template cast<double>();
      --counts[static_cast<std::size_t>(from)];
      sums.col(empty[e]) = x.col(j).template cast<double>();
      counts[static_cast<std::size_t>(empty[e])] = 1;
    }
  }
  for (Eigen::Index c = 0; c < k; ++c) {
    const Eigen::Index m = counts[static_cast<std::size_t>(c)];
    if (m > 0) centers.col(c) = (sums.col(c) / static_cast<double>(m)).template cast<Scalar>();
    // A cluster still empty (fewer distinct far points than empty clusters) keeps its centre.
  }
}

}  // namespace detail

/// Clusters the columns of `points` (D×n, finite) into k clusters. Throws InvalidArgument naming
/// the field for n = 0, k outside [1, n], a non-finite coordinate, n_init < 1, max_iterations < 1
/// or a negative or non-finite tolerance.
/// Allocation: O(n·(D + n_init) + k) (not a hot path). Complexity: O(n_init · (n·k·(2 + ln k) +
/// iterations · n·k) · D).
template <class Scalar, int D>
KmeansResult<Scalar, D> kmeans(const Eigen::Matrix<Scalar, D, Eigen::Dynamic>& points, int k,
                               const KmeansOptions& options) {
  static_assert(std::is_floating_point_v<Scalar>, "Scalar must be a floating-point type");
  using Points = Eigen::Matrix<Scalar, D, Eigen::Dynamic>;
  const Eigen::Index n = points.cols();
  TOORAD_CHECK(n > 0, "kmeans: points has 0 columns: need at least one point");
  TOORAD_CHECK(points.rows() > 0, "kmeans: points has 0 rows");
  TOORAD_CHECK(k >= 1 && k <= n, "kmeans: k = ", k, ": must be in [1, ", n, "] (the number of points)");
  TOORAD_CHECK(options.n_init >= 1, "KmeansOptions.n_init = ", options.n_init, ": must be >= 1");
  TOORAD_CHECK(options.max_iterations >= 1, "KmeansOptions.max_iterations = ", options.max_iterations,
               ": must be >= 1");
  TOORAD_CHECK(std::isfinite(options.tolerance) && options.tolerance >= 0,
               "KmeansOptions.tolerance = ", options.tolerance, ": must be finite and >= 0");
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      TOORAD_CHECK(std::isfinite(points(i, j)), "kmeans: points(", i, ", ", j, ") = ", points(i, j),
                   ": must be finite");
    }
  }

  // scikit-learn's tolerance scale: the mean over axes of the (population) variance.
  const Eigen::Matrix<double, D, Eigen::Dynamic> xd = points.template cast<double>();
  const Eigen::Matrix<double, D, 1> mean = xd.rowwise().mean();
  const double variance = (xd.colwise() - mean).array().square().rowwise().mean().mean();
  const double tolerance = options.tolerance * variance;

  std::vector<KmeansResult<Scalar, D>> runs(static_cast<std::size_t>(options.n_init));
  parallel_for(options.pool, runs.size(), [&](std::size_t r) {
    Rng rng(options.seed, r);
    KmeansResult<Scalar, D>& run = runs[r];
    Points centers;
    detail::kmeans_plusplus<Scalar, D>(points, k, rng, centers);
    std::vector<int> labels(static_cast<std::size_t>(n), -1), previous(static_cast<std::size_t>(n), -1);
    std::vector<double> distance(static_cast<std::size_t>(n));
    bool converged = false;
    int iteration = 0;
    Points moved;
    while (iteration < options.max_iterations) {
      ++iteration;
      detail::kmeans_assign<Scalar, D>(points, centers, labels, distance);
      moved = centers;
      detail::kmeans_update<Scalar, D>(points, labels, distance, moved);
      const double shift = (moved - centers).template cast<double>().squaredNorm();
      centers.swap(moved);
      if (labels == previous || shift <= tolerance) {
        converged = true;
        break;
      }
      previous = labels;
    }
    // Labels and inertia for the final centres.
    run.inertia = static_cast<Scalar>(detail::kmeans_assign<Scalar, D>(points, centers, labels, distance));
    run.centers = std::move(centers);
    run.labels = std::move(labels);
    run.iterations = iteration;
    run.converged = converged;
    run.best_init = static_cast<int>(r);
  });
  std::size_t best = 0;
  for (std::size_t r = 1; r < runs.size(); ++r)
    if (runs[r].inertia < runs[best].inertia) best = r;
  return std::move(runs[best]);
}

}  // namespace toorad
