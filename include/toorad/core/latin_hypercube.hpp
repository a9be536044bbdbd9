#pragma once
/// @file
/// Latin-hypercube sampling of a box: n points such that each axis' n equal strata hold exactly one
/// point each, positions inside a stratum uniform.

#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "toorad/core/check.hpp"
#include "toorad/core/random.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

/// n Latin-hypercube points in the box [lower, upper] (D × n), drawn from Rng(seed): per axis, a
/// Fisher–Yates permutation of the strata, then a uniform offset in each. Deterministic for a seed;
/// a point's index is its column, so shards of a sample are column ranges of the same matrix.
/// @throws InvalidArgument if n < 1, or the box is not finite with lower ≤ upper.
/// Allocation: the result and one permutation. Complexity: O(D·n).
template <class Scalar, int D>
Eigen::Matrix<Scalar, D, Eigen::Dynamic> latin_hypercube(const Vec<Scalar, D>& lower, const Vec<Scalar, D>& upper,
                                                         int n, std::uint64_t seed) {
  TOORAD_CHECK(n >= 1, "latin_hypercube: n = ", n, ": must be >= 1");
  const Eigen::Index dims = lower.size();
  TOORAD_CHECK(upper.size() == dims, "latin_hypercube: upper has ", upper.size(), " coordinates, lower ", dims);
  for (Eigen::Index d = 0; d < dims; ++d)
    TOORAD_CHECK(std::isfinite(lower[d]) && std::isfinite(upper[d]) && lower[d] <= upper[d], "latin_hypercube: axis ",
                 d, " = [", lower[d], ", ", upper[d], "]: must be finite with lower <= upper");
  Rng rng(seed);
  Eigen::Matrix<Scalar, D, Eigen::Dynamic> points(dims, n);
  std::vector<int> strata(static_cast<std::size_t>(n));
  for (Eigen::Index d = 0; d < dims; ++d) {
    std::iota(strata.begin(), strata.end(), 0);
    for (std::size_t i = strata.size() - 1; i > 0; --i) std::swap(strata[i], strata[rng.uniform_int(i + 1)]);
    const double width = static_cast<double>(upper[d] - lower[d]) / n;
    for (int i = 0; i < n; ++i)
      points(d, i) = lower[d] + static_cast<Scalar>((strata[static_cast<std::size_t>(i)] + rng.uniform()) * width);
  }
  return points;
}

}  // namespace toorad
