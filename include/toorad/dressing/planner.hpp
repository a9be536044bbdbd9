#pragma once
/// @file
/// The TOORAD planner: the three levels of the method (docs/dressing.md) over a person's profile.
///
/// Per distinct subtask (a side, a part, how its sleeve goes on — pulled, or held out for the
/// forearm, dressing/held_sleeve.hpp —, and where the other sleeve's armhole is: none, that
/// shoulder's top, or where that arm's forearm subtask left it — stretch_anchor_for):
///  1. grid: every arm configuration at `grid_step` over the range-of-motion box through the
///     person's checks (arm_feasibility.hpp, with the subtask's sleeve map) → the feasible set;
///  2. seeds: K-means (K = 3) centres of the feasible set, snapped to feasible members;
///  3. mid level: one CMA-ES run over a from each seed (bounded by the box), each candidate scored
///     by the objective (objective.hpp), whose low level is a robot search per candidate; the best
///     evaluations of all runs are kept (those the refinement may try: detail::refinement_ranking);
///  4. refinement: the best of them with a fixed, one robot search from its robot configuration
///     with the finer goal sampling and the refinement's budget; the plan's joint path is the best
///     path there. When that path misses a goal the finer sampling added (a goal between the mid
///     level's, in collision), the next best evaluation is refined, and so on, then evaluations
///     PlannerOptions::refinement_spacing apart: the first complete refinement is the plan (the
///     paper refined only the best, TOORAD §4.3).
/// Top level: every candidate sequence scores −ψ·N + mean F of its subtasks (ψ = 0.1), a sequence
/// with a subtask that has no complete plan (R_reach < 1 after refinement, or no feasible
/// configuration) is infeasible; the best feasible sequence wins.
///
/// Determinism: every CMA-ES draws from its own seeded stream and each candidate's score is a pure
/// function of the candidate, so the plan is bit-identical for any thread count and any run.
///
/// With a ProcessGroup (the ranks of an MPI job: mpi/mpi_process_group.hpp), every process plans
/// the whole problem, but the mid level's population slots are split over the processes and
/// their evaluations shared (run_cmaes with a group), so each process goes on with every
/// evaluation: the same plan, bit for bit, on every process and for any process count. The grid
/// and the refinement run on every process.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "toorad/body/human_model.hpp"
#include "toorad/body/range_of_motion.hpp"
#include "toorad/body/subtask.hpp"
#include "toorad/body/wheelchair.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"
#include "toorad/core/parallel.hpp"
#include "toorad/core/progress.hpp"
#include "toorad/dressing/arm_feasibility.hpp"
#include "toorad/dressing/arm_grid.hpp"
#include "toorad/dressing/arm_seeds.hpp"
#include "toorad/dressing/chain_robot_search.hpp"
#include "toorad/dressing/dressing_scene.hpp"
#include "toorad/dressing/objective.hpp"
#include "toorad/dressing/plan.hpp"
#include "toorad/dressing/planner_options.hpp"
#include "toorad/dressing/planner_problem.hpp"
#include "toorad/dressing/robot_search.hpp"
#include "toorad/dressing/sleeve_maps.hpp"
#include "toorad/dressing/trajectory_policy.hpp"
#include "toorad/neighbors/radius_classifier.hpp"
#include "toorad/optim/cmaes.hpp"
#include "toorad/optim/run_cmaes.hpp"
#include "toorad/robot/chain_robot.hpp"
#include "toorad/robot/pr2_model.hpp"
#include "toorad/robot/robot_chain.hpp"

namespace toorad {

namespace detail {
/// An objective evaluator for p's robot (the built-in PR2 or p.chain_robot).
inline std::unique_ptr<SubtaskEvaluator<double>> subtask_evaluator(const PlannerProblem& p,
                                                                   const DressingScene<double>& scene,
                                                                   const RobotSearchOptions<double>& search,
                                                                   const GoalSampling& sampling) {
  if (p.chain_robot)
    return std::make_unique<SubtaskEvaluator<double>>(*p.chain_robot, scene, search, sampling, p.weights);
  return std::make_unique<SubtaskEvaluator<double>>(p.robot, scene, search, sampling, p.weights);
}
inline std::string degrees_text(double rad) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", rad * 180 / kPi);
  return text;
}
}  // namespace detail

/// Where the garment is held on the other arm when subtask `index` of `sequence` starts — the
/// top of the other sleeve's armhole, which the stretch constraint measures from (docs/dressing.md,
/// "Alternating arms"):
///  - the other arm is not dressed by the robot (its sleeve is on already), or its last subtask
///    before `index` was its whole arm or its upper arm: that shoulder's top (TOORAD's anchor);
///  - its last subtask before `index` was its forearm alone: where that subtask's refined path left
///    the armhole (its last tool goal: just past the elbow, above the forearm; a held sleeve's
///    held pose), the person holding that arm as planned; `earlier[k]` is the plan of sequence[k]
///    for k < index, and such an anchor needs that plan complete;
///  - the other arm has not been started: none.
/// @return none in `anchor` when there is none; false if the anchor is a forearm subtask's whose
///         plan is missing or incomplete (the sequence cannot go on).
inline bool stretch_anchor_for(const PlannerProblem& p, const std::vector<Subtask>& sequence, std::size_t index,
                               const std::vector<const SubtaskPlan*>& earlier, std::optional<Vec<double, 3>>& anchor) {
  const Side side = sequence[index].side;
  const Side other = side == Side::Left ? Side::Right : Side::Left;
  anchor.reset();
  if (std::find(p.dress.begin(), p.dress.end(), other) == p.dress.end()) {
    anchor = shoulder_top(p.human, other, p.checks.policy);
    return true;
  }
  for (std::size_t k = index; k-- > 0;) {
    if (sequence[k].side != other) continue;
    if (sequence[k].kind != SubtaskKind::Forearm) {
      anchor = shoulder_top(p.human, other, p.checks.policy);
      return true;
    }
    const SubtaskPlan* forearm = k < earlier.size() ? earlier[k] : nullptr;
    if (forearm == nullptr || !forearm->complete || forearm->tool_goals.empty()) return false;
    anchor = forearm->tool_goals.back().translation();
    return true;
  }
  return true;
}

/// The person's checks for `subtask` of `p` with the stretch anchor `anchor`: the context every
/// level of plan_subtask evaluates arm configurations in (it points into `p`).
/// @throws InvalidArgument for an invalid context (validate_arm_feasibility).
inline ArmFeasibilityContext<double> subtask_feasibility_context(const PlannerProblem& p, const Subtask& subtask,
                                                                 const std::optional<Vec<double, 3>>& anchor) {
  ArmFeasibilityContext<double> ctx;
  ctx.human = &p.human;
  ctx.rom = &p.rom(subtask.side);
  ctx.wheelchair = p.wheelchair ? &*p.wheelchair : nullptr;
  ctx.sleeve_map = p.sleeve_maps.get(subtask.kind, subtask.assistance);
  ctx.stretch_anchor = anchor;
  ctx.assistance = subtask.assistance;
  TOORAD_CHECK(subtask.assistance == Assistance::Pull || subtask.kind == SubtaskKind::Forearm, to_string(subtask),
               ": only the forearm's sleeve can be held out");
  validate_arm_feasibility(ctx, p.checks);
  return ctx;
}

/// The grid of `side`'s range-of-motion box at budget.grid_step.
/// @throws InvalidArgument if it has more than budget.max_grid_points points, naming the arm, the
///         box [deg], the step and the count.
inline ArmGrid<double> planner_arm_grid(const PlannerProblem& p, Side side, const PlannerOptions& budget) {
  const RangeOfMotion<double>& rom = p.rom(side);
  const ArmGrid<double> grid = make_arm_grid(rom.lower, rom.upper, budget.grid_step);
  if (grid.size() > budget.max_grid_points) {
    std::string box;
    for (int d = 0; d < 4; ++d)
      box += (d ? ", " : "") + detail::degrees_text(rom.lower[d]) + ".." + detail::degrees_text(rom.upper[d]);
    throw InvalidArgument("the " + std::string(to_string(side)) + " arm's range of motion (" + box + " deg) at " +
                          detail::degrees_text(budget.grid_step) + " deg is a grid of " + std::to_string(grid.size()) +
                          " points, more than PlannerOptions.max_grid_points = " +
                          std::to_string(budget.max_grid_points) + ": narrow the ranges or coarsen the grid");
  }
  return grid;
}

/// Steps 1–2 of the file comment for `plan.subtask`: the grid through the person's checks, then
/// the K-means seeds. Sets the plan's grid counts, seeds and seconds_grid.
/// @return false, with plan.reason, when no grid point is feasible.
inline bool plan_grid_and_seeds(const PlannerProblem& p, const ArmFeasibilityContext<double>& ctx,
                                const PlannerOptions& budget, SubtaskPlan& plan, ThreadPool* pool = nullptr,
                                const ProgressCallback& progress = {}) {
  const auto t0 = std::chrono::steady_clock::now();
  const ArmGrid<double> grid = planner_arm_grid(p, plan.subtask.side, budget);
  const FeasibleSet<double> set =
      feasible_grid(ctx, plan.subtask.side, plan.subtask.kind, grid, p.checks, pool, progress);
  plan.grid_points = set.evaluated;
  plan.grid_feasible = set.size();
  plan.grid_rejected = set.rejected;
  plan.seconds_grid = detail::seconds_since(t0);
  if (set.size() == 0) {
    plan.reason =
        "no feasible arm configuration among the " + std::to_string(set.evaluated) + " grid points (rejected:";
    for (int c = 1; c < kArmCheckCount; ++c)
      if (set.rejected[static_cast<std::size_t>(c)] > 0)
        plan.reason += " " + std::string(to_string(static_cast<ArmCheck>(c))) + " " +
                       std::to_string(set.rejected[static_cast<std::size_t>(c)]);
    plan.reason += ")";
    return false;
  }
  plan.seeds = feasible_seeds(set, budget.seeds);
  return true;
}

namespace detail {
/// The refinement's candidates (step 3 of the file comment) from `feasible`, the mid level's
/// evaluations that passed the person's checks in the order they were made, sorted by cost (an
/// equal cost keeps that order): first the best `keep` distinct arm configurations; then, for when
/// those (often near one another) all refine alike, the best `keep` taken greedily `spacing` [rad]
/// apart (each differing from every better one of them by at least that in one of its four angles)
/// that are not among the first — at most 2·keep − 1 in all, the first the mid level's best. With
/// the first `keep` what a ranking without spacing gives, the spaced ones can only add complete
/// refinements.
/// Allocation: sorts a copy of `feasible`. Complexity: O(n log n + n · keep), n = feasible.size().
inline std::vector<SubtaskEvaluation<double>> refinement_ranking(std::vector<SubtaskEvaluation<double>> feasible,
                                                                 int keep, double spacing) {
  using Evaluation = SubtaskEvaluation<double>;
  std::stable_sort(feasible.begin(), feasible.end(),
                   [](const Evaluation& x, const Evaluation& y) { return x.cost < y.cost; });
  // e lies `apart` from every member of `set` (apart = 0: differs from each).
  auto lies_apart = [](const Evaluation& e, const std::vector<Evaluation>& set, double apart) {
    return std::all_of(set.begin(), set.end(), [&](const Evaluation& r) {
      const double d = (r.a.coeffs() - e.a.coeffs()).cwiseAbs().maxCoeff();
      return apart > 0 ? d >= apart : d > 0;
    });
  };
  const auto k = static_cast<std::size_t>(std::max(keep, 0));
  std::vector<Evaluation> nearest, spaced;
  for (const Evaluation& e : feasible) {
    if (nearest.size() == k && spaced.size() == k) break;
    if (nearest.size() < k && lies_apart(e, nearest, 0)) nearest.push_back(e);
    if (spaced.size() < k && lies_apart(e, spaced, spacing)) spaced.push_back(e);
  }
  std::vector<Evaluation> ranked = nearest;
  for (const Evaluation& e : spaced)
    if (lies_apart(e, nearest, 0)) ranked.push_back(e);
  return ranked;
}
}  // namespace detail

/// Step 3 of the file comment: one CMA-ES run over a from each of plan.seeds, every candidate
/// scored by the objective with its own robot search; keeps the best evaluation of all runs in
/// plan.best, the refinement's candidates among those that passed the person's checks (best
/// first: detail::refinement_ranking) in plan.ranked, and counts the evaluations. Each population
/// slot has its own evaluator, so a candidate's score is a pure function of the candidate and the
/// result is the same for any thread count and any `group` (its processes score the slots between
/// them; collective).
/// @return false, with plan.reason, when no candidate passed the person's checks.
inline bool optimize_arm_configuration(const PlannerProblem& p, const ArmFeasibilityContext<double>& ctx,
                                       const DressingScene<double>& scene, const PlannerOptions& budget,
                                       SubtaskPlan& plan, ThreadPool* pool = nullptr,
                                       const ProgressCallback& progress = {}, const ProcessGroup* group = nullptr) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string name = to_string(plan.subtask);
  std::vector<std::unique_ptr<SubtaskEvaluator<double>>> evaluators;
  for (int k = 0; k < budget.arm_population; ++k)
    evaluators.push_back(detail::subtask_evaluator(p, scene, budget.search, budget.sampling));
  CmaesOptions<double> arm;
  arm.sigma0 = budget.arm_sigma;
  arm.lambda = budget.arm_population;
  arm.c_mean = budget.arm_c_mean;
  arm.lower = ctx.rom->lower.coeffs();
  arm.upper = ctx.rom->upper.coeffs();
  arm.max_iterations = budget.arm_iterations;
  budget.arm_stopping.apply(arm);
  std::vector<SubtaskEvaluation<double>> results(static_cast<std::size_t>(budget.arm_population));
  plan.best = SubtaskEvaluation<double>{};
  plan.best.cost = std::numeric_limits<double>::infinity();
  plan.ranked.clear();
  std::vector<SubtaskEvaluation<double>> feasible;  // every evaluation that passed the person's checks, in order
  const std::int64_t total_iterations = static_cast<std::int64_t>(plan.seeds.size()) * budget.arm_iterations;
  std::int64_t iterations_done = 0;
  for (std::size_t s = 0; s < plan.seeds.size(); ++s) {
    arm.seed = budget.arm_seed + s;
    Cmaes<double, 4> es(plan.seeds[s].coeffs(), arm);
    run_cmaes(
        es, pool, group, results,
        [&](std::size_t k, const auto& a) {
          return evaluators[k]->evaluate(ctx, plan.subtask.side, plan.subtask.kind, ArmAngles<double>(a), p.checks);
        },
        [](const SubtaskEvaluation<double>& r) { return r.cost; },
        [&](const auto&, const std::vector<SubtaskEvaluation<double>>&) {
          for (const SubtaskEvaluation<double>& r : results) {
            ++plan.arm_evaluations;
            plan.robot_evaluations += r.robot.evaluations;
            if (r.cost < plan.best.cost) plan.best = r;
            if (r.human.feasible) feasible.push_back(r);
          }
          ++iterations_done;
          report_progress(progress, ProgressEvent{"optimize", name, iterations_done, total_iterations, -plan.best.cost,
                                                  detail::seconds_since(t0)});
        });
    iterations_done = static_cast<std::int64_t>(s + 1) * budget.arm_iterations;
  }
  plan.ranked =
      detail::refinement_ranking(std::move(feasible), budget.refinement_candidates, budget.refinement_spacing);
  plan.seconds_optimize = detail::seconds_since(t0);
  if (!plan.best.human.feasible) {
    plan.reason = std::string("the arm search found no configuration passing the person's checks (best failed ") +
                  to_string(plan.best.human.failed) + ")";
    return false;
  }
  return true;
}

namespace detail {
/// One refinement (step 4 of the file comment) of the mid level's evaluation plan.best: at its a,
/// the finer goal sampling and one robot search from its robot configuration with the
/// refinement's budget; sets the refined score, the objective, the goals, the joint path and
/// whether the plan is complete (with plan.reason when not); adds its robot scores and seconds.
inline void refine_at(const PlannerProblem& p, const ArmFeasibilityContext<double>& ctx,
                      const DressingScene<double>& scene, const PlannerOptions& budget, SubtaskPlan& plan) {
  const auto t0 = std::chrono::steady_clock::now();
  RobotSearchOptions<double> refine = budget.refinement;
  refine.seeds = {plan.best.robot.config};
  const std::unique_ptr<SubtaskEvaluator<double>> fine =
      detail::subtask_evaluator(p, scene, refine, budget.refinement_sampling);
  const SubtaskEvaluation<double> final_eval =
      fine->evaluate(ctx, plan.subtask.side, plan.subtask.kind, plan.best.a, p.checks);
  plan.refined = final_eval.robot;
  plan.objective = final_eval.objective;
  plan.tool_goals = fine->tool_goals();
  plan.gripper_goals = fine->robot_goals();
  plan.robot_evaluations += final_eval.robot.evaluations;
  // The path at the refined configuration (the workspace holds the last evaluation's).
  plan.joint_path.clear();
  plan.path_values.clear();
  RobotReachScore<double> again;
  GoalOutcome stop = GoalOutcome::OnPath;  // of the first goal off the path
  if (p.chain_robot) {
    const ChainRobot& robot = *p.chain_robot;
    ChainReachWorkspace& reach = fine->chain_search().reach();
    again = chain_reach_score(robot, plan.gripper_goals, robot.mount().base_pose(plan.refined.config),
                              robot.lift_joint() >= 0 ? plan.refined.config[3] : 0.0, fine->chain_environment(), reach,
                              refine.reach);
    for (int g = 0; g < again.depth; ++g) {
      plan.joint_path.push_back(reach.path_config(g).segment(robot.first_arm_joint(), robot.arm_joints()));
      plan.path_values.push_back(reach.path_value(g));
    }
    if (!again.complete && again.status == RobotReachStatus::Ok) stop = reach.outcome(again.depth);
  } else {
    RobotReachWorkspace<double>& reach = fine->search().reach();
    again = robot_reach_score(p.robot, plan.gripper_goals, plan.refined.config, fine->scene().environment(), reach,
                              refine.reach);
    for (int g = 0; g < again.depth; ++g) {
      plan.joint_path.push_back(reach.path_config(g));
      plan.path_values.push_back(reach.path_value(g));
    }
    if (!again.complete && again.status == RobotReachStatus::Ok) stop = reach.outcome(again.depth);
  }
  plan.seconds_refine += detail::seconds_since(t0);
  plan.complete = again.complete;
  plan.reason.clear();
  if (!plan.complete) {
    plan.reason = "the refined robot configuration reaches " + std::to_string(again.depth) + " of " +
                  std::to_string(plan.gripper_goals.size()) + " goals";
    if (again.status == RobotReachStatus::BaseInCollision) plan.reason += " (its base is in collision)";
    else if (stop != GoalOutcome::OnPath)
      plan.reason += " (goal " + std::to_string(again.depth + 1) + ": " + to_string(stop) + ")";
  }
}
}  // namespace detail

/// Step 4 of the file comment: refines plan.ranked's evaluations in order (plan.best alone when
/// plan.ranked is empty) until one is complete; that one becomes plan.best, its rank
/// plan.refined_rank. When none is, the plan is the best one's refinement, and its reason says how
/// many more were tried.
inline void refine_subtask_plan(const PlannerProblem& p, const ArmFeasibilityContext<double>& ctx,
                                const DressingScene<double>& scene, const PlannerOptions& budget, SubtaskPlan& plan,
                                const ProgressCallback& progress = {}) {
  const std::string name = to_string(plan.subtask);
  const int count = std::max(1, static_cast<int>(plan.ranked.size()));
  if (!plan.ranked.empty()) plan.best = plan.ranked.front();
  plan.refined_rank = 0;
  plan.seconds_refine = 0;
  detail::refine_at(p, ctx, scene, budget, plan);
  report_progress(progress, ProgressEvent{"refine", name, 1, count, plan.objective, plan.seconds_refine});
  for (int rank = 1; rank < count && !plan.complete; ++rank) {
    SubtaskPlan attempt = plan;
    attempt.best = plan.ranked[static_cast<std::size_t>(rank)];
    detail::refine_at(p, ctx, scene, budget, attempt);
    report_progress(progress,
                    ProgressEvent{"refine", name, rank + 1, count, attempt.objective, attempt.seconds_refine});
    plan.robot_evaluations = attempt.robot_evaluations;
    plan.seconds_refine = attempt.seconds_refine;
    if (attempt.complete) {
      attempt.refined_rank = rank;
      plan = std::move(attempt);
    } else if (rank == count - 1) {
      plan.reason +=
          "; the refinements of the next " + std::to_string(count - 1) + " best arm configurations miss goals too";
    }
  }
}

/// The person's reach into the sleeve held at X_WT for the arm of `side` ending in `target` (a
/// configuration that passed the held sleeve's checks, whose C_t — the reach's effort — is
/// `effort`).
inline PlannedReach planned_reach(const PlannerProblem& p, Side side, const ArmAngles<double>& target,
                                  const Iso3<double>& X_WT, double effort) {
  const ArmReach<double> reach = held_sleeve_reach(p.human, side, target, X_WT, p.checks.hold_out);
  PlannedReach out;
  ArmPose<double> pose;
  if (!arm_reach_pose(p.human, reach, 0.0, pose, out.start)) out.start = target;  // checked: never
  out.travel_m = reach.travel;
  out.duration_s = reach.duration;
  out.effort = effort;
  return out;
}

/// Plans one subtask: the levels above in order (steps 1–4 of the file comment), stopping at the
/// first that finds nothing. `group`: see the file comment (collective).
/// @throws InvalidArgument for an invalid budget or problem.
inline SubtaskPlan plan_subtask(const PlannerProblem& p, const Subtask& subtask,
                                const std::optional<Vec<double, 3>>& anchor, const PlannerOptions& budget,
                                ThreadPool* pool = nullptr, const ProgressCallback& progress = {},
                                const ProcessGroup* group = nullptr) {
  validate_planner_options(budget);
  SubtaskPlan plan;
  plan.subtask = subtask;
  plan.stretch_anchor = anchor;
  const ArmFeasibilityContext<double> ctx = subtask_feasibility_context(p, subtask, anchor);
  if (!plan_grid_and_seeds(p, ctx, budget, plan, pool, progress)) return plan;
  const DressingScene<double> scene(p.human, p.wheelchair);
  if (!optimize_arm_configuration(p, ctx, scene, budget, plan, pool, progress, group)) return plan;
  refine_subtask_plan(p, ctx, scene, budget, plan, progress);
  if (subtask.assistance == Assistance::HoldOut && !plan.tool_goals.empty())
    plan.reach = planned_reach(p, subtask.side, plan.best.a, plan.tool_goals.front(), plan.best.human.torque_cost);
  return plan;
}

/// Plans every candidate sequence of `p` (see the file comment); each distinct subtask (side,
/// part, anchor) is planned once and shared between the sequences that contain it. `group`: the
/// processes that share the mid level's work (see the file comment; collective), null for this
/// process alone.
/// @throws InvalidArgument for an invalid budget or problem (no sequences, a sequence dressing an
///         arm twice, …).
inline Plan plan_dressing(const PlannerProblem& p, const PlannerOptions& budget, ThreadPool* pool = nullptr,
                          const ProgressCallback& progress = {}, const ProcessGroup* group = nullptr) {
  validate_planner_options(budget);
  TOORAD_CHECK(!p.sequences.empty(), "PlannerProblem.sequences is empty");
  for (std::size_t s = 0; s < p.sequences.size(); ++s)
    TOORAD_CHECK(!p.sequences[s].empty(), "PlannerProblem.sequences[", s, "] is empty");
  TOORAD_CHECK(std::isfinite(p.psi) && p.psi >= 0, "PlannerProblem.psi = ", p.psi, ": must be finite and >= 0");
  for (const std::vector<Subtask>& sequence : p.sequences)  // every grid bounded before any work
    for (const Subtask& s : sequence) planner_arm_grid(p, s.side, budget);
  const auto t0 = std::chrono::steady_clock::now();
  Plan plan;
  plan.budget = budget.name;
  plan.seed = budget.arm_seed;
  // (side, kind, assistance, anchored, anchor) → plan: a shoulder's anchor is the same in every
  // sequence, a forearm's the same wherever that forearm's plan is.
  std::map<std::tuple<int, int, int, bool, double, double, double>, int> index;
  for (const std::vector<Subtask>& sequence : p.sequences) {
    SequencePlan sp;
    sp.subtasks = sequence;
    double sum = 0;
    sp.feasible = true;
    for (std::size_t k = 0; k < sequence.size(); ++k) {
      std::vector<const SubtaskPlan*> earlier;  // sequence[0..k)'s plans (plan.subtasks may have grown)
      for (int i : sp.plans) earlier.push_back(&plan.subtasks[static_cast<std::size_t>(i)]);
      std::optional<Vec<double, 3>> anchor;
      if (!stretch_anchor_for(p, sequence, k, earlier, anchor)) {  // only where the arms alternate
        if (sp.feasible) {
          sp.feasible = false;
          sp.reason = to_string(sequence[k]) +
                      ": not planned: the other arm's forearm has no complete plan to "
                      "hold the garment";
        }
        break;
      }
      const Vec<double, 3> at = anchor.value_or(Vec<double, 3>::Zero());
      const auto key =
          std::make_tuple(static_cast<int>(sequence[k].side), static_cast<int>(sequence[k].kind),
                          static_cast<int>(sequence[k].assistance), anchor.has_value(), at.x(), at.y(), at.z());
      auto it = index.find(key);
      if (it == index.end()) {
        plan.subtasks.push_back(plan_subtask(p, sequence[k], anchor, budget, pool, progress, group));
        it = index.emplace(key, static_cast<int>(plan.subtasks.size()) - 1).first;
      }
      sp.plans.push_back(it->second);
      const SubtaskPlan& sub = plan.subtasks[static_cast<std::size_t>(it->second)];
      if (!sub.complete && sp.feasible) {
        sp.feasible = false;
        sp.reason = to_string(sub.subtask) + ": " + sub.reason;
      }
      sum += sub.objective;
    }
    if (sp.feasible)
      sp.score = -p.psi * static_cast<double>(sequence.size()) + sum / static_cast<double>(sequence.size());
    plan.sequences.push_back(sp);
    const int s = static_cast<int>(plan.sequences.size()) - 1;
    if (sp.feasible && (plan.best < 0 || sp.score > plan.sequences[static_cast<std::size_t>(plan.best)].score))
      plan.best = s;
  }
  plan.seconds = detail::seconds_since(t0);
  return plan;
}

}  // namespace toorad
