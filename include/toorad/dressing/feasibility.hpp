#pragma once
/// @file
/// Is an arm configuration a usable one for a subtask? The person's checks of TOORAD, each graded
/// (how far from passing) so that an optimizer can be steered back, never a random penalty; and the
/// paper's grid search: every configuration at a fixed step over the range-of-motion box through
/// those checks, giving the feasible set with its coarse cost, whose K-means centres seed the
/// CMA-ES over arm configurations.
///
/// Checks, in evaluation order (cheap first; the first failure decides):
///  1. range of motion (the box and the profile's predicates) — violation in rad;
///  2. self-collision of the dressed arm — penetration [m];
///  3. arm–wheelchair collision — penetration [m];
///  4. the tool's path against the arm: clearance below `tool_clearance` — deficit [m];
///  5. the stretch constraint, when an arm is already dressed — excess beyond the soft band [m]
///     (exact on the waypoints: the distance to the anchor is convex along each straight segment,
///     so no sampled goal is farther than the farthest waypoint);
///  6. the sleeve map (a fixed-radius classifier over cloth trials, TOORAD's veto rule: any
///     non-success neighbor rejects) — the fraction of non-success neighbors in the ball.
/// The costs of a feasible configuration: C_t (torque_cost) and C_s (stretch excess ≤ soft band);
/// coarse cost = C_t + 5·C_s (the authors' grid objective).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "toorad/body/arm_kinematics.hpp"
#include "toorad/body/gravity_torque.hpp"
#include "toorad/body/human_model.hpp"
#include "toorad/body/range_of_motion.hpp"
#include "toorad/body/self_collision.hpp"
#include "toorad/body/wheelchair.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/parallel.hpp"
#include "toorad/core/progress.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dressing/stretch.hpp"
#include "toorad/dressing/subtask.hpp"
#include "toorad/dressing/trajectory_policy.hpp"
#include "toorad/neighbors/radius_classifier.hpp"
#include "toorad/optim/kmeans.hpp"

namespace toorad {

/// The check that rejected a configuration (None: feasible).
enum class ArmCheck : std::uint8_t { None, RangeOfMotion, SelfCollision, Wheelchair, ToolPath, Stretch, SleeveMap };

/// Number of ArmCheck values.
inline constexpr int kArmCheckCount = 7;

/// Snake-case name of a check.
constexpr const char* to_string(ArmCheck c) noexcept {
  constexpr const char* kNames[] = {"none",      "range_of_motion", "self_collision", "wheelchair",
                                    "tool_path", "stretch",         "sleeve_map"};
  const int i = static_cast<int>(c);
  return i >= 0 && i < kArmCheckCount ? kNames[i] : "unknown";
}

/// What the checks are made against (pointers not owned; null wheelchair / sleeve map / anchor =
/// that check is off).
template <class Scalar>
struct ArmFeasibilityContext {
  const HumanModel<Scalar>* human = nullptr;   ///< required
  const RangeOfMotion<Scalar>* rom = nullptr;  ///< required: the dressed arm's
  const Wheelchair<Scalar>* wheelchair = nullptr;
  const RadiusNeighborsClassifier<Scalar, 4>* sleeve_map = nullptr;  ///< labels: int(SleeveOutcome)
  std::optional<Vec<Scalar, 3>> stretch_anchor;  ///< the dressed shoulder's top, if one arm is dressed
};

/// Settings of the checks.
template <class Scalar>
struct ArmFeasibilityOptions {
  Scalar tool_clearance = Scalar(0.015);   ///< the tool path's smallest distance to the arm [m]
  int success_label = 0;                   ///< the sleeve map's success class (int(SleeveOutcome::Success))
  EmptyBall empty_ball = EmptyBall::Pass;  ///< a configuration with no labelled neighbor (the authors: passes)
  StretchLimits<Scalar> stretch;
  TrajectoryPolicy<Scalar> policy;
};

/// Verdict on one configuration.
template <class Scalar>
struct ArmFeasibility {
  bool feasible = false;
  ArmCheck failed = ArmCheck::None;
  Scalar violation = 0;       ///< how far the failed check is from passing (units: see the file comment)
  Scalar torque_cost = 0;     ///< C_t ∈ [0, 1] (set whenever the range-of-motion check passed)
  Scalar stretch_excess = 0;  ///< C_s [m] (0 without an anchor)
  /// C_t + 5·C_s, the grid search's cost (meaningful when feasible).
  Scalar coarse_cost() const noexcept { return torque_cost + 5 * stretch_excess; }
};

/// @throws InvalidArgument naming the field (human or rom missing, a non-finite anchor, a sleeve
///         map that is not fitted, bad thresholds).
template <class Scalar>
void validate_arm_feasibility(const ArmFeasibilityContext<Scalar>& ctx, const ArmFeasibilityOptions<Scalar>& o) {
  TOORAD_CHECK(ctx.human != nullptr, "ArmFeasibilityContext.human is null");
  TOORAD_CHECK(ctx.rom != nullptr, "ArmFeasibilityContext.rom is null");
  validate_range_of_motion(*ctx.rom, "ArmFeasibilityContext.rom");
  TOORAD_CHECK(!ctx.sleeve_map || ctx.sleeve_map->fitted(), "ArmFeasibilityContext.sleeve_map is not fitted");
  TOORAD_CHECK(!ctx.stretch_anchor || ctx.stretch_anchor->allFinite(), "ArmFeasibilityContext.stretch_anchor = (",
               ctx.stretch_anchor ? ctx.stretch_anchor->x() : 0, ", ", ctx.stretch_anchor ? ctx.stretch_anchor->y() : 0,
               ", ", ctx.stretch_anchor ? ctx.stretch_anchor->z() : 0, "): must be finite");
  TOORAD_CHECK(std::isfinite(o.tool_clearance), "ArmFeasibilityOptions.tool_clearance = ", o.tool_clearance,
               ": must be finite");
  validate_stretch_limits(o.stretch);
  validate_trajectory_policy(o.policy);
}

/// Runs the checks (see the file comment) on configuration a of `side` for subtask `kind`. The
/// context and options must be valid (validate_arm_feasibility). Optionally returns the pose and
/// the path it computed.
/// Allocation: none. Complexity: O(1) plus one classifier query (O(3^4 + ball size)).
template <class Scalar>
ArmFeasibility<Scalar> check_arm_configuration(const ArmFeasibilityContext<Scalar>& ctx, Side side, SubtaskKind kind,
                                               const ArmConfig<Scalar>& a,
                                               const ArmFeasibilityOptions<Scalar>& options = {},
                                               ArmPose<Scalar>* pose_out = nullptr,
                                               SubtaskPath<Scalar>* path_out = nullptr) noexcept {
  ArmFeasibility<Scalar> out;
  auto fail = [&](ArmCheck check, Scalar violation) {
    out.failed = check;
    out.violation = violation;
    return out;
  };
  ArmPose<Scalar> local_pose;
  ArmPose<Scalar>& pose = pose_out ? *pose_out : local_pose;
  arm_forward_kinematics(*ctx.human, side, a, pose);
  const RomCheck<Scalar> rom = check_range_of_motion(*ctx.rom, a, pose);
  if (!rom.feasible) return fail(ArmCheck::RangeOfMotion, rom.violation);
  out.torque_cost = torque_cost(*ctx.human, pose);
  const SelfCollision<Scalar> self = check_self_collision(*ctx.human, pose);
  if (self.colliding) return fail(ArmCheck::SelfCollision, self.penetration);
  if (ctx.wheelchair) {
    const WheelchairCollision<Scalar> chair = check_wheelchair_collision(*ctx.wheelchair, pose);
    if (chair.colliding) return fail(ArmCheck::Wheelchair, chair.penetration);
  }
  SubtaskPath<Scalar> local_path;
  SubtaskPath<Scalar>& path = path_out ? *path_out : local_path;
  path = subtask_path(pose, kind, options.policy);
  const Scalar clearance = tool_path_clearance(path, pose);
  if (clearance < options.tool_clearance) return fail(ArmCheck::ToolPath, options.tool_clearance - clearance);
  if (ctx.stretch_anchor) {
    const Stretch<Scalar> s = stretch(*ctx.stretch_anchor, path.waypoints.data(), path.count, options.stretch);
    out.stretch_excess = s.excess;
    if (!s.feasible) return fail(ArmCheck::Stretch, s.excess - options.stretch.soft_band);
  }
  if (ctx.sleeve_map) {
    const RadiusNeighborsClassifier<Scalar, 4>& map = *ctx.sleeve_map;
    if (!map.passes_veto(a, options.success_label, options.empty_ball)) {
      const int ball = map.count_neighbors(a);
      const int good = map.count_neighbors_with_label(a, options.success_label);
      return fail(ArmCheck::SleeveMap, ball > 0 ? Scalar(ball - good) / Scalar(ball) : Scalar(1));
    }
  }
  out.feasible = true;
  return out;
}

/// A regular grid over a box: along axis i, lower_i + k·step for k = 0 … ⌊(upper_i − lower_i)/step
/// + 1e-9⌋ (the upper bound itself when the step divides the range).
template <class Scalar>
struct ArmGrid {
  ArmConfig<Scalar> lower = ArmConfig<Scalar>::Zero();
  Scalar step = 0;
  std::array<int, 4> counts{};
  /// Total number of grid points.
  std::int64_t size() const noexcept { return std::int64_t(counts[0]) * counts[1] * counts[2] * counts[3]; }
  /// Grid point of flat index i (axis 3 fastest).
  ArmConfig<Scalar> point(std::int64_t i) const noexcept {
    ArmConfig<Scalar> a;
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
ArmGrid<Scalar> make_arm_grid(const ArmConfig<Scalar>& lower, const ArmConfig<Scalar>& upper, Scalar step) {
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
/// finished batch of blocks ("feasibility grid", done/total grid points).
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
        const ArmConfig<Scalar> a = grid.point(i);
        const ArmFeasibility<Scalar> f = check_arm_configuration(ctx, side, kind, a, options);
        ++block.rejected[static_cast<std::size_t>(f.failed)];
        if (!f.feasible) continue;
        block.points.insert(block.points.end(), a.data(), a.data() + 4);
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
    report_progress(progress, ProgressEvent{"feasibility grid", to_string(kind), done, total});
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
std::vector<ArmConfig<Scalar>> feasible_seeds(const FeasibleSet<Scalar>& set, const SeedOptions& options = {}) {
  TOORAD_CHECK(set.size() > 0, "feasible_seeds: the feasible set is empty");
  TOORAD_CHECK(options.k >= 1, "SeedOptions.k = ", options.k, ": must be >= 1");
  TOORAD_CHECK(options.max_points >= options.k, "SeedOptions.max_points = ", options.max_points,
               ": must be >= k = ", options.k);
  std::vector<ArmConfig<Scalar>> seeds;
  const int n = set.size();
  if (n <= options.k) {
    for (int i = 0; i < n; ++i) seeds.push_back(set.configs.col(i));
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
    seeds.push_back(set.configs.col(nearest));
  }
  return seeds;
}

}  // namespace toorad
