#pragma once
/// @file
/// The planner's budget: every number its levels use (the paper's, or a quick one), and its checks.

#include <cmath>
#include <cstdint>
#include <string>

#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/dressing/arm_seeds.hpp"
#include "toorad/dressing/robot_search.hpp"
#include "toorad/dressing/trajectory_policy.hpp"

namespace toorad {

/// Every number the planner's levels use. `paper()` is the paper's budget exactly (but for
/// refinement_candidates: the paper refined its best alone); `fast()` a small one for tests and
/// quick looks. Any field may be overridden.
struct PlannerOptions {
  std::string name = "paper";
  double grid_step = 2.5 * kPi / 180;  ///< [rad]
  /// The most grid points one arm's range-of-motion box may give: 10× the paper's 4.79 M of the
  /// default box at 2.5° (~30 s of checks per subtask per core). A wider box (a profile's ±360°
  /// ranges: 442 M points at 2.5°) is refused before any work, naming the box and the step.
  std::int64_t max_grid_points = 50'000'000;
  SeedOptions seeds;  ///< K = 3
  int arm_population = 20;
  int arm_iterations = 50;            ///< per seed
  double arm_sigma = 10 * kPi / 180;  ///< per joint [rad]
  double arm_c_mean = 0.5;
  std::uint64_t arm_seed = 1234;
  SearchStopping<double> arm_stopping;  ///< the arm level's CMA-ES stopping rules
  RobotSearchOptions<double> search;    ///< the low level (8 goals)
  GoalSampling sampling = GoalSampling::optimizing();
  RobotSearchOptions<double> refinement = refinement_search();  ///< seeds replaced by the best c_r
  /// How many of the mid level's best evaluations (distinct arm configurations) the refinement may
  /// try, in order, until one is complete (planner.hpp, step 4); 1 refines the best alone, as the
  /// paper did. After them it tries up to refinement_candidates − 1 more that lie
  /// refinement_spacing apart.
  int refinement_candidates = 5;
  /// How far apart those further candidates lie [rad]: each differs from every better one of them
  /// by at least this in one of its four angles (0: none are added). The best few are often near
  /// one another and refine alike; 5° is two of the paper's grid steps.
  double refinement_spacing = 5 * kPi / 180;
  GoalSampling refinement_sampling = GoalSampling::refinement();

  static RobotSearchOptions<double> refinement_search() {
    RobotSearchOptions<double> o;
    o.iterations = 80;
    o.sigma = Vec<double, 4>(0.05, 0.05, 5 * kPi / 180, 0.01);
    return o;
  }
  /// The paper's numbers (docs/dressing.md).
  static PlannerOptions paper() { return PlannerOptions{}; }
  /// A quick budget: 5° grid, 6 × 5 arm candidates per seed, 8 × 6 robot candidates per seed, a
  /// 20-iteration refinement.
  static PlannerOptions fast() {
    PlannerOptions b;
    b.name = "fast";
    b.grid_step = 5 * kPi / 180;
    b.arm_population = 6;
    b.arm_iterations = 5;
    b.search.population = 8;
    b.search.iterations = 6;
    b.refinement.population = 10;
    b.refinement.iterations = 20;
    return b;
  }
};

/// @throws InvalidArgument naming the field.
inline void validate_planner_options(const PlannerOptions& b) {
  TOORAD_CHECK(std::isfinite(b.grid_step) && b.grid_step >= 0.1 * kPi / 180, "PlannerOptions.grid_step = ", b.grid_step,
               ": must be finite and >= 0.1 degrees");
  TOORAD_CHECK(b.max_grid_points >= 1, "PlannerOptions.max_grid_points = ", b.max_grid_points, ": must be >= 1");
  TOORAD_CHECK(b.seeds.k >= 1, "PlannerOptions.seeds.k = ", b.seeds.k, ": must be >= 1");
  TOORAD_CHECK(b.arm_population >= 2 && b.arm_population <= 1000, "PlannerOptions.arm_population = ", b.arm_population,
               ": must be in [2, 1000]");
  TOORAD_CHECK(b.arm_iterations >= 1 && b.arm_iterations <= 100000,
               "PlannerOptions.arm_iterations = ", b.arm_iterations, ": must be in [1, 100000]");
  TOORAD_CHECK(std::isfinite(b.arm_sigma) && b.arm_sigma > 0, "PlannerOptions.arm_sigma = ", b.arm_sigma,
               ": must be finite and > 0");
  TOORAD_CHECK(std::isfinite(b.arm_c_mean) && b.arm_c_mean > 0 && b.arm_c_mean <= 1,
               "PlannerOptions.arm_c_mean = ", b.arm_c_mean, ": must be in (0, 1]");
  validate_search_stopping(b.arm_stopping, "PlannerOptions.arm_stopping");
  TOORAD_CHECK(b.refinement_candidates >= 1 && b.refinement_candidates <= 100,
               "PlannerOptions.refinement_candidates = ", b.refinement_candidates, ": must be in [1, 100]");
  TOORAD_CHECK(std::isfinite(b.refinement_spacing) && b.refinement_spacing >= 0 && b.refinement_spacing <= kPi,
               "PlannerOptions.refinement_spacing = ", b.refinement_spacing, ": must be in [0, pi] rad");
  validate_robot_search(b.search);
  validate_robot_search(b.refinement);
  validate_goal_sampling(b.sampling);
  validate_goal_sampling(b.refinement_sampling);
}

}  // namespace toorad
