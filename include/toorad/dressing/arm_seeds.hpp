#pragma once
/// @file
/// The CMA-ES starts of the arm level: K-means centres of the grid search's feasible set
/// (arm_grid.hpp), snapped to feasible members.

#include <limits>
#include <vector>

#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dressing/arm_grid.hpp"
#include "toorad/optim/kmeans.hpp"

namespace toorad {

/// Settings of the seeds drawn from a feasible set.
struct SeedOptions {
  int k = 3;               ///< clusters = CMA-ES starts (the paper: 3)
  int max_points = 50000;  ///< K-means on at most this many points: every ⌈n / max_points⌉-th
  KmeansOptions kmeans;    ///< n_init, iterations, seed
};

/// The CMA-ES starts of the paper: K-means centres of the feasible set, each replaced by the
/// feasible configuration nearest to it (a centre of a non-convex set may be infeasible; the
/// authors started from the raw centres). Sets larger than max_points are thinned by a fixed stride
/// (deterministic). Fewer feasible configurations than k give them all.
/// @throws InvalidArgument if the set is empty or the options are bad (k < 1, max_points < k).
/// Allocation: the thinned copy and K-means' buffers. Complexity: K-means on ≤ max_points points
/// plus one pass over the set per seed.
template <class Scalar>
std::vector<ArmAngles<Scalar>> feasible_seeds(const FeasibleSet<Scalar>& set, const SeedOptions& options = {}) {
  TOORAD_CHECK(set.size() > 0, "feasible_seeds: the feasible set is empty");
  TOORAD_CHECK(options.k >= 1, "SeedOptions.k = ", options.k, ": must be >= 1");
  TOORAD_CHECK(options.max_points >= options.k, "SeedOptions.max_points = ", options.max_points,
               ": must be >= k = ", options.k);
  std::vector<ArmAngles<Scalar>> seeds;
  const int n = set.size();
  if (n <= options.k) {
    for (int i = 0; i < n; ++i) seeds.emplace_back(set.configs.col(i));
    return seeds;
  }
  const int stride = (n + options.max_points - 1) / options.max_points;
  Eigen::Matrix<Scalar, 4, Eigen::Dynamic> thin(4, (n + stride - 1) / stride);
  for (int i = 0, j = 0; i < n; i += stride, ++j) thin.col(j) = set.configs.col(i);
  const KmeansResult<Scalar, 4> km = kmeans<Scalar, 4>(thin, options.k, options.kmeans);
  for (int c = 0; c < options.k; ++c) {
    int nearest = 0;
    Scalar best = std::numeric_limits<Scalar>::infinity();
    for (int i = 0; i < n; ++i) {
      const Scalar d = (set.configs.col(i) - km.centers.col(c)).squaredNorm();
      if (d < best) {
        best = d;
        nearest = i;
      }
    }
    seeds.emplace_back(set.configs.col(nearest));
  }
  return seeds;
}

}  // namespace toorad
