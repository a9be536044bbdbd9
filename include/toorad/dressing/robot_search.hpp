#pragma once
/// @file
/// TOORAD's low level: for one set of gripper goals, CMA-ES over the robot configuration
/// c_r = (x, y, θ, z) from several seeds, maximizing R_r = α·R_reach + β·R_manip
/// (robot_reach_score.hpp). The result is the best configuration seen over every evaluation of
/// every run (as the authors kept it), not a run's final mean.
///
/// What CMA-ES minimizes, deterministic and graded so that a failed configuration still says which
/// way is better (the authors drew random penalties for some cases; toorad does not):
///  - some goal reached: −R_r ∈ [−(α + β), −α/N];
///  - base or torso in collision: 3 + 1/(1 + d) ∈ (3, 4], d = horizontal distance from the base to
///    the first goal (farther from the person is better);
///  - no goal reached: 1 + e/(1 + e) ∈ [1, 2), e = how far the first goal lies beyond the arm's
///    reach sphere [m] (closer is better).
/// θ is periodic (searched on a circle, reported in [−π, π)); x, y are bounded; z lies in the
/// torso lift's range. Per-axis initial steps are the intended σ of the authors' code (their code set
/// them but never used them).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dressing/robot_reach_score.hpp"
#include "toorad/optim/cmaes.hpp"
#include "toorad/optim/run_cmaes.hpp"
#include "toorad/robot/pr2_model.hpp"
#include "toorad/robot/robot_base_pose.hpp"

namespace toorad {

/// The CMA-ES stopping rules of TOORAD's two searches, the arm level's and the robot level's (the
/// authors' settings for both; with the paper's iteration budgets they rarely act). One definition,
/// held by PlannerOptions::arm_stopping and RobotSearchOptions::stopping.
template <class Scalar>
struct SearchStopping {
  Scalar tol_fun = Scalar(1e-3);        ///< CmaesOptions::tol_fun
  Scalar tol_hist_fun = Scalar(1e-12);  ///< CmaesOptions::tol_hist_fun
  Scalar tol_x = Scalar(5e-4);          ///< CmaesOptions::tol_x
  int tol_stagnation = 100;             ///< CmaesOptions::tol_stagnation
  Scalar max_std = 4;                   ///< CmaesOptions::max_std

  /// Sets these rules in `c`.
  void apply(CmaesOptions<Scalar>& c) const noexcept {
    c.tol_fun = tol_fun;
    c.tol_hist_fun = tol_hist_fun;
    c.tol_x = tol_x;
    c.tol_stagnation = tol_stagnation;
    c.max_std = max_std;
  }
};

/// @throws InvalidArgument naming the field (`owner` prefixes it) unless every tolerance is finite
///         and >= 0, tol_stagnation >= 0 and max_std > 0.
template <class Scalar>
void validate_search_stopping(const SearchStopping<Scalar>& s, const char* owner) {
  check_nonnegative(owner, "tol_fun", s.tol_fun);
  check_nonnegative(owner, "tol_hist_fun", s.tol_hist_fun);
  check_nonnegative(owner, "tol_x", s.tol_x);
  TOORAD_CHECK(s.tol_stagnation >= 0, owner, ".tol_stagnation = ", s.tol_stagnation, ": must be >= 0");
  TOORAD_CHECK(s.max_std > 0, owner, ".max_std = ", s.max_std, ": must be > 0");
}

/// Settings of the robot search (defaults: the `paper` budget's fine stage).
template <class Scalar>
struct RobotSearchOptions {
  /// Start configurations (x [m], y [m], θ [rad], z [m]); default: the authors' five around the
  /// person (sides and front, the arm towards the person; z clamped into the torso's range).
  std::vector<RobotBasePose<Scalar>> seeds = default_seeds();
  int population = 20;
  int iterations = 20;  ///< per seed
  Vec<Scalar, 4> sigma = Vec<Scalar, 4>(Scalar(0.1), Scalar(0.1), Scalar(10 * kPi / 180), Scalar(0.02));
  Scalar xy_bound = Scalar(1.5);  ///< |x|, |y| ≤ this [m]
  Scalar alpha = 10;              ///< weight of R_reach
  Scalar beta = 1;                ///< weight of R_manip
  Scalar c_mean = Scalar(0.5);    ///< the authors' CMA_cmean
  std::uint64_t seed = 12345;     ///< every CMA-ES draw derives from it
  SearchStopping<Scalar> stopping;
  RobotReachOptions<Scalar> reach;

  static std::vector<RobotBasePose<Scalar>> default_seeds() {
    const Scalar d = Scalar(kPi / 180);
    return {RobotBasePose<Scalar>(Scalar(0.1), Scalar(0.6), 215 * d, Scalar(0.3)),
            RobotBasePose<Scalar>(Scalar(0.1), Scalar(-0.6), 35 * d, Scalar(0.3)),
            RobotBasePose<Scalar>(Scalar(0.8), Scalar(-0.3), 45 * d, Scalar(0.3)),
            RobotBasePose<Scalar>(Scalar(0.8), Scalar(0.3), -115 * d, Scalar(0.3)),
            RobotBasePose<Scalar>(Scalar(0.8), 0, 135 * d, Scalar(0.3))};
  }
};

/// The best robot configuration found and its score.
template <class Scalar>
struct RobotSearchResult {
  RobotBasePose<Scalar> config = RobotBasePose<Scalar>();
  RobotReachScore<Scalar> score;
  Scalar value = 0;    ///< R_r = α·R_reach + β·R_manip of `config` (0 if no goal was reached)
  Scalar penalty = 0;  ///< the minimized value at `config` (see the file comment)
  std::int64_t evaluations = 0;
};

namespace detail {
/// The graded penalty of a robot configuration that reaches no goal (see the file comment): the
/// base at X_WB, the first goal at p_WG, the arm's reach sphere of radius `reach` around p_BA.
template <class Scalar>
Scalar unreached_penalty(RobotReachStatus status, const Vec<Scalar, 3>& p_WG, const Iso3<Scalar>& X_WB,
                         const Vec<Scalar, 3>& p_BA, Scalar reach) noexcept {
  if (status == RobotReachStatus::BaseInCollision) {
    const Scalar d = std::hypot(p_WG.x() - X_WB.translation().x(), p_WG.y() - X_WB.translation().y());
    return 3 + 1 / (1 + d);
  }
  const Scalar e = std::max(Scalar(0), (X_WB * p_BA - p_WG).norm() - reach);
  return 1 + e / (1 + e);
}

/// The CMA-ES options of a robot search over the first n ∈ {3, 4} of (x, y, θ, z), z in
/// [z_lower, z_upper].
template <class Scalar>
CmaesOptions<Scalar> robot_cmaes_options(int n, Scalar z_lower, Scalar z_upper, const RobotSearchOptions<Scalar>& o) {
  CmaesOptions<Scalar> c;
  c.sigma0 = 1;
  c.stds = o.sigma.head(n);
  c.lambda = o.population;
  c.c_mean = o.c_mean;
  c.lower = VecX<Scalar>(n);
  c.upper = VecX<Scalar>(n);
  c.lower.head(3) << -o.xy_bound, -o.xy_bound, Scalar(-kPi);
  c.upper.head(3) << o.xy_bound, o.xy_bound, Scalar(kPi);
  if (n == 4) {
    c.lower[3] = z_lower;
    c.upper[3] = z_upper;
  }
  c.periodic = {2};
  c.max_iterations = o.iterations;
  o.stopping.apply(c);
  c.seed = o.seed;
  return c;
}
}  // namespace detail

/// @throws InvalidArgument naming the field (no seeds, a non-finite seed, population < 2,
///         iterations < 1, σ not finite and > 0, xy_bound ≤ 0, negative weights, bad stopping rules).
template <class Scalar>
void validate_robot_search(const RobotSearchOptions<Scalar>& o) {
  TOORAD_CHECK(!o.seeds.empty(), "RobotSearchOptions.seeds is empty");
  for (std::size_t k = 0; k < o.seeds.size(); ++k)
    TOORAD_CHECK(o.seeds[k].allFinite(), "RobotSearchOptions.seeds[", k, "] is not finite");
  TOORAD_CHECK(o.population >= 2 && o.population <= 1000, "RobotSearchOptions.population = ", o.population,
               ": must be in [2, 1000]");
  TOORAD_CHECK(o.iterations >= 1 && o.iterations <= 100000, "RobotSearchOptions.iterations = ", o.iterations,
               ": must be in [1, 100000]");
  for (int i = 0; i < 4; ++i)
    TOORAD_CHECK(std::isfinite(o.sigma[i]) && o.sigma[i] > 0, "RobotSearchOptions.sigma[", i, "] = ", o.sigma[i],
                 ": must be finite and > 0");
  TOORAD_CHECK(std::isfinite(o.xy_bound) && o.xy_bound > 0, "RobotSearchOptions.xy_bound = ", o.xy_bound,
               ": must be finite and > 0");
  TOORAD_CHECK(std::isfinite(o.alpha) && o.alpha >= 0, "RobotSearchOptions.alpha = ", o.alpha,
               ": must be finite and >= 0");
  TOORAD_CHECK(std::isfinite(o.beta) && o.beta >= 0, "RobotSearchOptions.beta = ", o.beta, ": must be finite and >= 0");
  TOORAD_CHECK(std::isfinite(o.c_mean) && o.c_mean > 0 && o.c_mean <= 1, "RobotSearchOptions.c_mean = ", o.c_mean,
               ": must be in (0, 1]");
  validate_search_stopping(o.stopping, "RobotSearchOptions.stopping");
}

/// What one thread needs to run robot searches: the robot score's buffers and a CMA-ES instance,
/// allocated once.
template <class Scalar>
class RobotSearchWorkspace {
 public:
  /// @throws InvalidArgument for invalid options (validate_robot_search).
  RobotSearchWorkspace(const Pr2Model<Scalar>& model, const RobotSearchOptions<Scalar>& options, int max_goals = 20)
      : options_((validate_robot_search(options), options)),
        reach_(max_goals),
        es_(clamp_seed(model, options.seeds.front()).coeffs(),
            detail::robot_cmaes_options(4, model.lower()[0], model.upper()[0], options)),
        scores_(static_cast<std::size_t>(options.population)) {}

  const RobotSearchOptions<Scalar>& options() const noexcept { return options_; }
  /// The robot score's buffers (after robot_search: those of the last evaluation, not of the best;
  /// call robot_reach_score again at result.config for the best one's path).
  RobotReachWorkspace<Scalar>& reach() noexcept { return reach_; }

  /// A seed moved into the search box (x, y clamped, θ wrapped, z clamped to the torso's range).
  static RobotBasePose<Scalar> clamp_seed(const Pr2Model<Scalar>& model, const RobotBasePose<Scalar>& c) noexcept {
    RobotBasePose<Scalar> s = c;
    s[2] = std::remainder(c[2], Scalar(2 * kPi));
    if (s[2] >= Scalar(kPi)) s[2] -= Scalar(2 * kPi);
    s[3] = std::clamp(c[3], model.lower()[0], model.upper()[0]);
    return s;
  }

 private:
  template <class S>
  friend RobotSearchResult<S> robot_search(const Pr2Model<S>&, const std::vector<RobotGoal<S>>&,
                                           const RobotEnvironment<S>&, RobotSearchWorkspace<S>&);
  RobotSearchOptions<Scalar> options_;
  RobotReachWorkspace<Scalar> reach_;
  Cmaes<Scalar, 4> es_;
  std::vector<RobotReachScore<Scalar>> scores_;  ///< per population slot, of the current iteration
};

/// The minimized value of one robot configuration (see the file comment), with its score.
/// Allocation: none (see robot_reach_score). Complexity: one robot score.
template <class Scalar>
Scalar robot_search_penalty(const Pr2Model<Scalar>& model, const std::vector<RobotGoal<Scalar>>& goals,
                            const RobotBasePose<Scalar>& c, const RobotEnvironment<Scalar>& env,
                            RobotReachWorkspace<Scalar>& ws, const RobotSearchOptions<Scalar>& o,
                            RobotReachScore<Scalar>& score) noexcept {
  score = robot_reach_score(model, goals, c, env, ws, o.reach);
  if (score.depth > 0) return -(o.alpha * score.reach + o.beta * score.manipulability);
  if (goals.empty()) return 1;
  using Model = Pr2Model<Scalar>;
  return detail::unreached_penalty<Scalar>(score.status, goals.front().X_WG.translation(), base_footprint_pose(c),
                                           Model::pan_origin(c[3]), Model::kArmReach);
}

/// Runs the robot search for `goals` (see the file comment): one CMA-ES run per seed, each
/// iterations × population evaluations, serially (the slots share the workspace's buffers;
/// parallelize over callers, one workspace each).
/// Deterministic: the same inputs give the same result bit for bit.
/// Allocation: none once ws has seen an obstacle world of this size. Complexity: seeds ×
/// iterations × population robot scores.
template <class Scalar>
RobotSearchResult<Scalar> robot_search(const Pr2Model<Scalar>& model, const std::vector<RobotGoal<Scalar>>& goals,
                                       const RobotEnvironment<Scalar>& env, RobotSearchWorkspace<Scalar>& ws) {
  const RobotSearchOptions<Scalar>& o = ws.options_;
  RobotSearchResult<Scalar> best;
  best.penalty = std::numeric_limits<Scalar>::infinity();
  for (const RobotBasePose<Scalar>& seed : o.seeds) {
    ws.es_.reset(RobotSearchWorkspace<Scalar>::clamp_seed(model, seed).coeffs());
    run_cmaes(
        ws.es_, nullptr,
        [&](std::size_t k, const auto& x) {
          return robot_search_penalty(model, goals, RobotBasePose<Scalar>(x), env, ws.reach_, o, ws.scores_[k]);
        },
        [&](const auto& population, const VecX<Scalar>& fitness) {
          for (Eigen::Index k = 0; k < fitness.size(); ++k) {
            ++best.evaluations;
            if (fitness[k] < best.penalty) {
              best.penalty = fitness[k];
              best.config = RobotBasePose<Scalar>(population.col(k));
              best.score = ws.scores_[static_cast<std::size_t>(k)];
            }
          }
        });
  }
  best.value = best.score.depth > 0 ? o.alpha * best.score.reach + o.beta * best.score.manipulability : Scalar(0);
  return best;
}

}  // namespace toorad
