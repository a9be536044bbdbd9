#pragma once
/// @file
/// The paper's grid search: every arm configuration at a fixed step over the range-of-motion box
/// through the person's checks (arm_feasibility.hpp), giving the feasible set with its coarse cost
/// (C_t + 5·C_s, the authors' grid objective).

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "toorad/body/subtask.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/parallel.hpp"
#include "toorad/core/progress.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dressing/arm_feasibility.hpp"

namespace toorad {

/// A regular grid over a box: along axis i, lower_i + k·step for k = 0 … ⌊(upper_i − lower_i)/step
/// + 1e-9⌋ (the upper bound itself when the step divides the range).
template <class Scalar>
struct ArmGrid {
  ArmAngles<Scalar> lower = ArmAngles<Scalar>();
  Scalar step = 0;
  std::array<int, 4> counts{};
  /// Total number of grid points.
  std::int64_t size() const noexcept { return std::int64_t(counts[0]) * counts[1] * counts[2] * counts[3]; }
  /// Grid point of flat index i (axis 3 fastest).
  ArmAngles<Scalar> point(std::int64_t i) const noexcept {
    ArmAngles<Scalar> a;
    for (int d = 3; d >= 0; --d) {
      const int c = counts[static_cast<std::size_t>(d)];
      a[d] = lower[d] + static_cast<Scalar>(i % c) * step;
      i /= c;
    }
    return a;
  }
};

/// The grid at `step` over the box [lower, upper].
/// @throws InvalidArgument if step is not finite and > 0, the box is not finite with lower ≤ upper,
///         or the grid would exceed 2^40 points.
template <class Scalar>
ArmGrid<Scalar> make_arm_grid(const ArmAngles<Scalar>& lower, const ArmAngles<Scalar>& upper, Scalar step) {
  TOORAD_CHECK(std::isfinite(step) && step > 0, "ArmGrid.step = ", step, ": must be finite and > 0");
  ArmGrid<Scalar> grid;
  grid.lower = lower;
  grid.step = step;
  double total = 1;
  for (int d = 0; d < 4; ++d) {
    TOORAD_CHECK(std::isfinite(lower[d]) && std::isfinite(upper[d]) && lower[d] <= upper[d], "ArmGrid box axis ", d,
                 " = [", lower[d], ", ", upper[d], "]: must be finite with lower <= upper");
    const double n = std::floor(static_cast<double>((upper[d] - lower[d]) / step) + 1e-9) + 1;
    total *= n;
    TOORAD_CHECK(total <= 1099511627776.0, "ArmGrid: step ", step, " gives more than 2^40 points");
    grid.counts[static_cast<std::size_t>(d)] = static_cast<int>(n);
  }
  return grid;
}

/// The feasible configurations of a grid search, in grid order.
template <class Scalar>
struct FeasibleSet {
  Eigen::Matrix<Scalar, 4, Eigen::Dynamic> configs;     ///< 4 × n [rad]
  std::vector<Scalar> coarse_cost;                      ///< per config: C_t + 5·C_s
  std::int64_t evaluated = 0;                           ///< grid points checked
  std::array<std::int64_t, kArmCheckCount> rejected{};  ///< per check that failed (index 0: none)
  /// Number of feasible configurations.
  int size() const noexcept { return static_cast<int>(configs.cols()); }
  /// Index of the configuration of least coarse cost (the first on ties; −1 if empty).
  int best() const noexcept {
    if (coarse_cost.empty()) return -1;
    return static_cast<int>(std::min_element(coarse_cost.begin(), coarse_cost.end()) - coarse_cost.begin());
  }
};

/// Every point of `grid` through check_arm_configuration, in parallel on `pool` (null: serial).
/// Deterministic and identical for any thread count: the grid is cut into blocks by index, each
/// block collects its feasible points, and the blocks are joined in order. Progress: one report per
/// finished batch of blocks ("feasibility grid", done/total grid points, seconds since the call).
/// @throws InvalidArgument from validate_arm_feasibility.
/// Allocation: the result and one buffer per block. Complexity: grid.size() checks.
template <class Scalar>
FeasibleSet<Scalar> feasible_grid(const ArmFeasibilityContext<Scalar>& ctx, Side side, SubtaskKind kind,
                                  const ArmGrid<Scalar>& grid, const ArmFeasibilityOptions<Scalar>& options = {},
                                  ThreadPool* pool = nullptr, const ProgressCallback& progress = {}) {
  validate_arm_feasibility(ctx, options);
  constexpr std::int64_t kBlock = 4096;
  const std::int64_t total = grid.size();
  const std::int64_t blocks = (total + kBlock - 1) / kBlock;
  struct Block {
    std::vector<Scalar> points;  // 4 per config
    std::vector<Scalar> cost;
    std::array<std::int64_t, kArmCheckCount> rejected{};
  };
  const auto t0 = std::chrono::steady_clock::now();
  FeasibleSet<Scalar> set;
  std::vector<Block> results;
  std::int64_t feasible_count = 0;
  const std::int64_t batch = std::max<std::int64_t>(1, std::min<std::int64_t>(blocks, 64));
  std::vector<std::vector<Scalar>> all_points, all_costs;
  for (std::int64_t first = 0; first < blocks; first += batch) {
    const std::int64_t n = std::min(batch, blocks - first);
    results.assign(static_cast<std::size_t>(n), Block{});
    parallel_for(pool, static_cast<std::size_t>(n), [&](std::size_t b) {
      Block& block = results[b];
      const std::int64_t begin = (first + static_cast<std::int64_t>(b)) * kBlock;
      const std::int64_t end = std::min(total, begin + kBlock);
      for (std::int64_t i = begin; i < end; ++i) {
        const ArmAngles<Scalar> a = grid.point(i);
        const ArmFeasibility<Scalar> f = check_arm_configuration(ctx, side, kind, a, options);
        ++block.rejected[static_cast<std::size_t>(f.failed)];
        if (!f.feasible) continue;
        block.points.insert(block.points.end(), a.coeffs().data(), a.coeffs().data() + 4);
        block.cost.push_back(f.coarse_cost());
      }
    });
    for (Block& block : results) {
      for (int c = 0; c < kArmCheckCount; ++c)
        set.rejected[static_cast<std::size_t>(c)] += block.rejected[static_cast<std::size_t>(c)];
      feasible_count += static_cast<std::int64_t>(block.cost.size());
      all_points.push_back(std::move(block.points));
      all_costs.push_back(std::move(block.cost));
    }
    const std::int64_t done = std::min(total, (first + n) * kBlock);
    report_progress(progress, ProgressEvent{"feasibility grid", to_string(kind), done, total,
                                            std::numeric_limits<double>::quiet_NaN(), detail::seconds_since(t0)});
  }
  set.evaluated = total;
  set.rejected[0] = 0;  // the feasible ones are not rejected
  set.configs.resize(4, static_cast<Eigen::Index>(feasible_count));
  set.coarse_cost.reserve(static_cast<std::size_t>(feasible_count));
  Eigen::Index col = 0;
  for (std::size_t b = 0; b < all_points.size(); ++b) {
    for (std::size_t k = 0; k < all_costs[b].size(); ++k, ++col)
      for (int d = 0; d < 4; ++d) set.configs(d, col) = all_points[b][4 * k + static_cast<std::size_t>(d)];
    set.coarse_cost.insert(set.coarse_cost.end(), all_costs[b].begin(), all_costs[b].end());
  }
  return set;
}

}  // namespace toorad
