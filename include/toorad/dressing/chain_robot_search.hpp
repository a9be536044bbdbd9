#pragma once
/// @file
/// TOORAD's low level for any robot (ChainRobot): the robot search of robot_search.hpp — CMA-ES
/// from each seed, maximizing R_r = α·R_reach + β·R_manip, graded penalties when nothing is
/// reached, the best evaluation of all runs kept — over the coordinates the robot's mount leaves
/// free (ChainRobot::search_dimension):
///  - mobile with a lift: (x, y, θ, lift), as the PR2's (x, y, θ, spine);
///  - mobile without a lift, or a stand: (x, y, θ) at the mount's height;
///  - fixed: nothing to search; one score at the mount's pose.
/// A configuration is reported as RobotBasePose (x, y, θ, lift); coordinates the mount does not
/// search are 0. The base link is at ChainRobot::mount().base_pose(c). The penalty of a
/// configuration that reaches no goal measures the first goal against the arm's reach bound
/// (ChainRobot::arm_reach) around its first joint.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "toorad/core/constants.hpp"
#include "toorad/core/types.hpp"
#include "toorad/dressing/chain_reach_score.hpp"
#include "toorad/dressing/robot_search.hpp"
#include "toorad/optim/cmaes.hpp"
#include "toorad/optim/run_cmaes.hpp"
#include "toorad/robot/chain_robot.hpp"
#include "toorad/robot/robot_base_pose.hpp"

namespace toorad {

/// What one thread needs to run robot searches of one ChainRobot: the score's buffers and a CMA-ES
/// instance of the mount's dimension, allocated once.
class ChainRobotSearchWorkspace {
 public:
  /// @throws InvalidArgument for invalid options (validate_robot_search).
  ChainRobotSearchWorkspace(const ChainRobot& robot, const RobotSearchOptions<double>& options, int max_goals = 20)
      : options_((validate_robot_search(options), options)),
        reach_(robot, max_goals),
        scores_(static_cast<std::size_t>(options.population)) {
    const int n = robot.search_dimension();
    if (n == 0) return;
    const int lift = robot.lift_joint();
    const CmaesOptions<double> c = detail::robot_cmaes_options(n, lift >= 0 ? robot.limits().lower[lift] : 0.0,
                                                               lift >= 0 ? robot.limits().upper[lift] : 0.0, options);
    x0_ = clamp_seed(robot, options.seeds.front()).coeffs().head(n);
    es_.emplace(x0_, c);
  }

  const RobotSearchOptions<double>& options() const noexcept { return options_; }
  /// The score's buffers (after a search: those of the last evaluation, not of the best).
  ChainReachWorkspace& reach() noexcept { return reach_; }

  /// A seed moved into the search box: θ wrapped into [−π, π), the lift clamped into its limits,
  /// the coordinates the mount does not search set to 0.
  static RobotBasePose<double> clamp_seed(const ChainRobot& robot, const RobotBasePose<double>& c) noexcept {
    const int n = robot.search_dimension();
    RobotBasePose<double> s;
    if (n == 0) return s;
    s[0] = c[0];
    s[1] = c[1];
    s[2] = std::remainder(c[2], 2 * kPi);
    if (s[2] >= kPi) s[2] -= 2 * kPi;
    if (n == 4)
      s[3] = std::clamp(c[3], robot.limits().lower[robot.lift_joint()], robot.limits().upper[robot.lift_joint()]);
    return s;
  }

 private:
  friend RobotSearchResult<double> chain_robot_search(const ChainRobot&, const std::vector<RobotGoal<double>>&,
                                                      const ChainRobotEnvironment&, ChainRobotSearchWorkspace&);
  RobotSearchOptions<double> options_;
  ChainReachWorkspace reach_;
  std::optional<Cmaes<double, Eigen::Dynamic>> es_;  ///< none for a fixed robot
  VecX<double> x0_;                                  ///< a seed's searched coordinates
  std::vector<RobotReachScore<double>> scores_;      ///< per population slot, of the current iteration
};

/// The minimized value of one configuration (robot_search_penalty's rules), with its score.
/// Allocation: as chain_reach_score. Complexity: one generic robot score.
inline double chain_robot_search_penalty(const ChainRobot& robot, const std::vector<RobotGoal<double>>& goals,
                                         const RobotBasePose<double>& c, const ChainRobotEnvironment& env,
                                         ChainReachWorkspace& ws, const RobotSearchOptions<double>& o,
                                         RobotReachScore<double>& score) {
  const Iso3<double> X_WB = robot.mount().base_pose(c);
  const double lift = robot.lift_joint() >= 0 ? c[3] : 0.0;
  score = chain_reach_score(robot, goals, X_WB, lift, env, ws, o.reach);
  if (score.depth > 0) return -(o.alpha * score.reach + o.beta * score.manipulability);
  if (goals.empty()) return 1;
  return detail::unreached_penalty<double>(score.status, goals.front().X_WG.translation(), X_WB,
                                           robot.arm_origin_B(robot.reference_config(lift)), robot.arm_reach());
}

/// Runs the robot search for `goals` (see the file comment): one CMA-ES run per seed, each
/// iterations × population evaluations, serially (parallelize over callers, one workspace each);
/// for a fixed robot a single score.
/// Deterministic: the same inputs give the same result bit for bit.
/// Allocation: chain_reach_score's per evaluation. Complexity: seeds × iterations × population
/// generic robot scores (1 for a fixed robot).
inline RobotSearchResult<double> chain_robot_search(const ChainRobot& robot,
                                                    const std::vector<RobotGoal<double>>& goals,
                                                    const ChainRobotEnvironment& env, ChainRobotSearchWorkspace& ws) {
  const RobotSearchOptions<double>& o = ws.options_;
  const int n = robot.search_dimension();
  RobotSearchResult<double> best;
  best.penalty = std::numeric_limits<double>::infinity();
  auto configuration = [n](const auto& x) {
    RobotBasePose<double> c;
    for (int i = 0; i < n; ++i) c[i] = x[i];
    return c;
  };
  if (!ws.es_) {
    best.penalty = chain_robot_search_penalty(robot, goals, best.config, env, ws.reach_, o, best.score);
    best.evaluations = 1;
  }
  for (std::size_t s = 0; ws.es_ && s < o.seeds.size(); ++s) {
    ws.x0_ = ChainRobotSearchWorkspace::clamp_seed(robot, o.seeds[s]).coeffs().head(n);  // within its size
    ws.es_->reset(ws.x0_);
    run_cmaes(
        *ws.es_, nullptr,
        [&](std::size_t k, const auto& x) {
          return chain_robot_search_penalty(robot, goals, configuration(x), env, ws.reach_, o, ws.scores_[k]);
        },
        [&](const auto& population, const VecX<double>& fitness) {
          for (Eigen::Index k = 0; k < fitness.size(); ++k) {
            ++best.evaluations;
            if (fitness[k] < best.penalty) {
              best.penalty = fitness[k];
              best.config = configuration(population.col(k));
              best.score = ws.scores_[static_cast<std::size_t>(k)];
            }
          }
        });
  }
  best.value = best.score.depth > 0 ? o.alpha * best.score.reach + o.beta * best.score.manipulability : 0.0;
  return best;
}

}  // namespace toorad
