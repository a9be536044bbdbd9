#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <toorad/body/arm_kinematics.hpp>
#include <toorad/body/gravity_torque.hpp>
#include <toorad/body/human_model.hpp>
#include <toorad/body/range_of_motion.hpp>
#include <toorad/body/self_collision.hpp>
#include <toorad/body/subtask.hpp>
#include <toorad/body/wheelchair.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/parallel.hpp>
#include <toorad/core/progress.hpp>
#include <toorad/core/types.hpp>
#include <toorad/dressing/arm_feasibility.hpp>
#include <toorad/dressing/arm_grid.hpp>
#include <toorad/dressing/arm_seeds.hpp>
#include <toorad/dressing/dressing_scene.hpp>
#include <toorad/dressing/objective.hpp>
#include <toorad/dressing/planner.hpp>
#include <toorad/dressing/planner_problem.hpp>
#include <toorad/dressing/robot_reach_score.hpp>
#include <toorad/dressing/robot_search.hpp>
#include <toorad/dressing/stretch.hpp>
#include <toorad/dressing/trajectory_policy.hpp>
#include <toorad/io/profile_json.hpp>
#include <toorad/optim/cmaes.hpp>
#include <toorad/robot/robot_base_pose.hpp>

#include "body/body_test_support.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::deg;
using toorad::test::kArmForward;
using A = ArmAngles<double>;
using V3 = Vec<double, 3>;

namespace {

PlannerProblem default_problem() { return planner_problem(default_profile()); }

// A budget small enough for debug and sanitizer builds.
PlannerOptions tiny_budget() {
  PlannerOptions b = PlannerOptions::fast();
  b.name = "tiny";
  b.grid_step = deg(10);
  b.arm_population = 4;
  b.arm_iterations = 2;
  b.seeds.k = 2;
  b.search.population = 6;
  b.search.iterations = 3;
  b.search.seeds.resize(3);
  b.refinement.population = 6;
  b.refinement.iterations = 4;
  return b;
}

ArmFeasibilityContext<double> context(const PlannerProblem& p, Side side) {
  ArmFeasibilityContext<double> ctx;
  ctx.human = &p.human;
  ctx.rom = &p.rom(side);
  ctx.wheelchair = &*p.wheelchair;
  return ctx;
}

}  // namespace

TEST_CASE("dressing: graded penalties rank the failed checks and grow with the violation", "[dressing]") {
  const ArmCheck order[] = {ArmCheck::RangeOfMotion, ArmCheck::SelfCollision, ArmCheck::Wheelchair,
                            ArmCheck::ToolPath,      ArmCheck::Stretch,       ArmCheck::SleeveMap};
  for (std::size_t k = 0; k + 1 < std::size(order); ++k) {
    // Failing an earlier check is worse than failing a later one by any amount.
    CHECK(human_check_penalty(order[k], 0.0) > human_check_penalty(order[k + 1], 1e9));
  }
  for (ArmCheck c : order) {
    CHECK(human_check_penalty(c, 0.01) < human_check_penalty(c, 0.02));
    CHECK(human_check_penalty(c, 1e9) < human_check_penalty(c, 0.0) + 1);
    CHECK(human_check_penalty(c, 0.0) > 20);
  }
}

TEST_CASE("dressing: robot search penalties are graded where no goal is reached", "[dressing]") {
  const PlannerProblem p = default_problem();
  const DressingScene<double> scene(p.human, p.wheelchair);
  RobotSearchOptions<double> o;
  RobotReachWorkspace<double> ws(8);
  ArmPose<double> pose;
  arm_forward_kinematics(p.human, pose, Side::Left, kArmForward);
  std::vector<Iso3<double>> tool;
  std::vector<RobotGoal<double>> goals;
  const SubtaskPath<double> path = subtask_path(pose, SubtaskKind::WholeArm);
  sample_goals(path, GoalSampling::optimizing(), tool);
  gripper_goals(path, GoalSampling::optimizing(), tool, goals);
  RobotReachScore<double> score;
  // The base on the wheelchair: in collision, better farther from the goals.
  const double in_chair =
      robot_search_penalty(p.robot, goals, RobotBasePose<double>(0, 0, 0, 0.1), scene.environment(), ws, o, score);
  CHECK(score.status == RobotReachStatus::BaseInCollision);
  CHECK(in_chair > 3);
  CHECK(in_chair <= 4);
  // Far away: nothing in reach, better closer.
  const double far = robot_search_penalty(p.robot, goals, RobotBasePose<double>(3, 0, toorad::kPi, 0.1),
                                          scene.environment(), ws, o, score);
  const double nearer = robot_search_penalty(p.robot, goals, RobotBasePose<double>(2.5, 0, toorad::kPi, 0.1),
                                             scene.environment(), ws, o, score);
  CHECK(far >= 1);
  CHECK(far < 2);
  CHECK(nearer < far);
}

TEST_CASE("dressing: the objective of an arm held forward combines its parts", "[dressing]") {
  const PlannerProblem p = default_problem();
  const DressingScene<double> scene(p.human, p.wheelchair);
  SubtaskEvaluator<double> ev(p.robot, scene, RobotSearchOptions<double>{}, GoalSampling::optimizing());
  const ArmFeasibilityContext<double> ctx = context(p, Side::Left);
  const SubtaskEvaluation<double> e = ev.evaluate(ctx, Side::Left, SubtaskKind::WholeArm, kArmForward, {});
  REQUIRE(e.human.feasible);
  REQUIRE(e.robot_searched);
  CHECK(e.robot.score.complete);  // the robot reaches all 8 goals from one of its seeds' searches
  CHECK(e.complete());
  const double r = 10 * e.robot.score.reach + e.robot.score.manipulability;
  CHECK(e.robot.value == Approx(r).epsilon(1e-14));
  CHECK(e.objective == Approx(-0.5 * e.human.torque_cost - 5 * e.human.stretch_excess + r).epsilon(1e-14));
  CHECK(e.cost == -e.objective);
  CHECK(ev.robot_goals().size() == 8);
  // Deterministic: a second evaluation gives the same bits.
  const SubtaskEvaluation<double> again = ev.evaluate(ctx, Side::Left, SubtaskKind::WholeArm, kArmForward, {});
  CHECK(again.cost == e.cost);
  CHECK(again.robot.config == e.robot.config);
  // A configuration the person cannot hold is never searched.
  const SubtaskEvaluation<double> bad = ev.evaluate(ctx, Side::Left, SubtaskKind::WholeArm, A(0, 0, 0, 0), {});
  CHECK_FALSE(bad.robot_searched);
  CHECK(bad.cost == human_check_penalty(ArmCheck::RangeOfMotion, bad.human.violation));
}

TEST_CASE("dressing: graded penalties steer CMA-ES back to feasible arm configurations", "[dressing]") {
  const PlannerProblem p = default_problem();
  const DressingScene<double> scene(p.human, p.wheelchair);
  RobotSearchOptions<double> search;
  search.population = 4;
  search.iterations = 2;
  search.seeds.resize(1);
  SubtaskEvaluator<double> ev(p.robot, scene, search, GoalSampling::optimizing());
  const ArmFeasibilityContext<double> ctx = context(p, Side::Left);
  CmaesOptions<double> o;
  o.sigma0 = deg(10);
  o.lambda = 8;
  o.max_iterations = 25;
  o.lower = p.left_rom.lower.coeffs();
  o.upper = p.left_rom.upper.coeffs();
  o.seed = 3;
  const A start(deg(10), deg(10), deg(10), deg(10));  // forearm far below horizontal: outside the window
  REQUIRE_FALSE(check_arm_configuration(ctx, Side::Left, SubtaskKind::WholeArm, start).feasible);
  int first_feasible = -1, evaluations = 0;
  const auto result = cmaes_minimize(
      [&](const Vec<double, 4>& a) {
        const SubtaskEvaluation<double> e = ev.evaluate(ctx, Side::Left, SubtaskKind::WholeArm, A(a), {});
        if (e.human.feasible && first_feasible < 0) first_feasible = evaluations;
        ++evaluations;
        return e.cost;
      },
      start.coeffs(), o);
  INFO("first feasible evaluation " << first_feasible << " of " << evaluations);
  CHECK(first_feasible >= 0);
  CHECK(result.f < 20);  // the best is a configuration the person can hold
  CHECK(check_arm_configuration(ctx, Side::Left, SubtaskKind::WholeArm, A(result.x)).feasible);
}

namespace {
/// stretch_anchor_for's anchor for subtask `index` of `sequence` with no earlier plans (it must be
/// computable without them).
std::optional<Vec<double, 3>> anchor_without_plans(const PlannerProblem& p, const std::vector<Subtask>& sequence,
                                                   std::size_t index) {
  std::optional<Vec<double, 3>> anchor;
  REQUIRE(stretch_anchor_for(p, sequence, index, {}, anchor));
  return anchor;
}
}  // namespace

TEST_CASE("dressing: the stretch anchor follows the dressing order", "[dressing]") {
  PlannerProblem p = default_problem();
  const std::vector<Subtask> whole = {{Side::Left, SubtaskKind::WholeArm}, {Side::Right, SubtaskKind::WholeArm}};
  CHECK_FALSE(anchor_without_plans(p, whole, 0).has_value());
  REQUIRE(anchor_without_plans(p, whole, 1).has_value());
  CHECK((*anchor_without_plans(p, whole, 1) - shoulder_top(p.human, Side::Left)).norm() == 0);
  const std::vector<Subtask> split = {{Side::Left, SubtaskKind::Forearm},
                                      {Side::Left, SubtaskKind::UpperArm},
                                      {Side::Right, SubtaskKind::Forearm},
                                      {Side::Right, SubtaskKind::UpperArm}};
  CHECK_FALSE(anchor_without_plans(p, split, 1).has_value());  // the left arm is not done yet
  CHECK(anchor_without_plans(p, split, 2).has_value());
  CHECK((*anchor_without_plans(p, split, 3) - shoulder_top(p.human, Side::Left)).norm() == 0);
  // One arm only: the other sleeve is already on, so the anchor is on that shoulder from the start.
  p.dress = {Side::Left};
  const std::vector<Subtask> one = {{Side::Left, SubtaskKind::WholeArm}};
  REQUIRE(anchor_without_plans(p, one, 0).has_value());
  CHECK((*anchor_without_plans(p, one, 0) - shoulder_top(p.human, Side::Right)).norm() == 0);
}

TEST_CASE("dressing: where the arms alternate the anchor is where the other forearm's plan left the armhole",
          "[dressing]") {
  const PlannerProblem p = default_problem();
  const std::vector<Subtask> alternating = {{Side::Left, SubtaskKind::Forearm},
                                            {Side::Right, SubtaskKind::Forearm},
                                            {Side::Left, SubtaskKind::UpperArm},
                                            {Side::Right, SubtaskKind::UpperArm}};
  SubtaskPlan left_forearm, right_forearm, left_upper;
  left_forearm.complete = right_forearm.complete = left_upper.complete = true;
  Iso3<double> goal = Iso3<double>::Identity();
  goal.translation() = Vec<double, 3>(0.4, 0.2, 0.8);
  left_forearm.tool_goals = {Iso3<double>::Identity(), goal};
  goal.translation() = Vec<double, 3>(0.4, -0.2, 0.7);
  right_forearm.tool_goals = {goal};
  std::optional<Vec<double, 3>> anchor;
  REQUIRE(stretch_anchor_for(p, alternating, 1, {&left_forearm}, anchor));
  REQUIRE(anchor.has_value());
  CHECK(*anchor == Vec<double, 3>(0.4, 0.2, 0.8));  // the left forearm's last goal, not its shoulder
  REQUIRE(stretch_anchor_for(p, alternating, 2, {&left_forearm, &right_forearm}, anchor));
  CHECK(*anchor == Vec<double, 3>(0.4, -0.2, 0.7));  // the right sleeve is on its forearm only
  REQUIRE(stretch_anchor_for(p, alternating, 3, {&left_forearm, &right_forearm, &left_upper}, anchor));
  CHECK((*anchor - shoulder_top(p.human, Side::Left)).norm() == 0);  // the left sleeve is on
  // Without the forearm's complete plan there is nothing to anchor to: the sequence stops.
  left_forearm.complete = false;
  CHECK_FALSE(stretch_anchor_for(p, alternating, 1, {&left_forearm}, anchor));
  CHECK_FALSE(stretch_anchor_for(p, alternating, 1, {}, anchor));
}

TEST_CASE("dressing: alternating sequences plan the second forearm for where the first left the garment",
          "[dressing]") {
  PlannerProblem p = default_problem();
  const Subtask lf{Side::Left, SubtaskKind::Forearm}, lu{Side::Left, SubtaskKind::UpperArm};
  const Subtask rf{Side::Right, SubtaskKind::Forearm}, ru{Side::Right, SubtaskKind::UpperArm};
  p.sequences = {{lf, rf, lu, ru}, {lf, rf, ru, lu}};
  PlannerOptions budget = PlannerOptions::fast();  // enough to complete the left forearm
  budget.grid_step = deg(10);
  const Plan plan = plan_dressing(p, budget);
  REQUIRE(plan.sequences.size() == 2);
  const SubtaskPlan& first = plan.subtasks[static_cast<std::size_t>(plan.sequences[0].plans[0])];
  CHECK(plan.sequences[1].plans[0] == plan.sequences[0].plans[0]);  // one left forearm for both
  INFO(first.reason);
  REQUIRE(first.complete);
  REQUIRE(plan.sequences[0].plans.size() >= 2);
  const SubtaskPlan& second = plan.subtasks[static_cast<std::size_t>(plan.sequences[0].plans[1])];
  REQUIRE(second.stretch_anchor.has_value());
  CHECK(*second.stretch_anchor == first.tool_goals.back().translation());  // not the left shoulder's top
  CHECK(plan.sequences[1].plans[1] == plan.sequences[0].plans[1]);         // and one right forearm
  // The same plan on two threads, anchors and scores bit for bit.
  ThreadPool pool(2);
  const Plan parallel = plan_dressing(p, budget, &pool);
  REQUIRE(parallel.subtasks.size() == plan.subtasks.size());
  for (std::size_t k = 0; k < plan.subtasks.size(); ++k) {
    CHECK(parallel.subtasks[k].stretch_anchor == plan.subtasks[k].stretch_anchor);
    CHECK(parallel.subtasks[k].objective == plan.subtasks[k].objective);
  }
  CHECK(parallel.best == plan.best);
  // A first forearm that cannot be planned stops the sequence before the other arm.
  p.left_rom.lower = p.left_rom.upper = A(deg(10), deg(10), deg(10), deg(10));
  const Plan stopped = plan_dressing(p, budget);
  CHECK_FALSE(stopped.feasible());
  CHECK(stopped.subtasks.size() == 1);
  CHECK(stopped.sequences[0].plans.size() == 1);
  CHECK(stopped.sequences[0].reason.find("left_forearm: ") == 0);
}

TEST_CASE("dressing: plans are identical for any thread count and repeated runs", "[dressing]") {
  PlannerProblem p = default_problem();
  p.sequences = {{{Side::Left, SubtaskKind::WholeArm}, {Side::Right, SubtaskKind::WholeArm}}};
  const PlannerOptions budget = tiny_budget();
  const Plan serial = plan_dressing(p, budget);
  ThreadPool pool(2);
  int reports = 0;
  const Plan parallel = plan_dressing(p, budget, &pool, [&](const ProgressEvent&) { ++reports; });
  CHECK(reports > 0);
  REQUIRE(serial.subtasks.size() == 2);
  REQUIRE(parallel.subtasks.size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    const SubtaskPlan& a = serial.subtasks[k];
    const SubtaskPlan& b = parallel.subtasks[k];
    INFO(to_string(a.subtask) << ": " << a.reason);
    CHECK(a.grid_feasible == b.grid_feasible);
    CHECK(a.grid_feasible > 0);
    CHECK(a.best.a == b.best.a);
    CHECK(a.best.cost == b.best.cost);
    CHECK(a.refined.config == b.refined.config);
    CHECK(a.objective == b.objective);
    REQUIRE(a.joint_path.size() == b.joint_path.size());
    for (std::size_t g = 0; g < a.joint_path.size(); ++g) CHECK((a.joint_path[g] - b.joint_path[g]).norm() == 0);
    CHECK(a.tool_goals.size() == 20);  // the refinement's sampling
    CHECK(a.arm_evaluations == budget.arm_population * budget.arm_iterations * budget.seeds.k);
  }
  CHECK(serial.subtasks[1].stretch_anchor.has_value());
  CHECK(serial.best == parallel.best);
  if (serial.feasible()) CHECK(serial.sequences[0].score == parallel.sequences[0].score);
}

TEST_CASE("dressing: the refinement's candidates are the best a spacing apart", "[dressing]") {
  // (a, cost) in evaluation order; a's angles in degrees.
  auto eval = [](double a0, double a1, double cost) {
    SubtaskEvaluation<double> e;
    e.a = ArmAngles<double>(deg(a0), deg(a1), 0, deg(90));
    e.human.feasible = true;
    e.cost = cost;
    return e;
  };
  const std::vector<SubtaskEvaluation<double>> feasible = {
      eval(60, 0, -9.0),   // 0
      eval(61, 0, -9.5),   // 1: the best
      eval(62, 1, -9.4),   // 2: within 5° of 1
      eval(70, 0, -9.0),   // 3: ties 0, comes after it
      eval(66, 0, -8.0),   // 4: 5° from 1, 4° from 3
      eval(61, 0, -9.5),   // 5: the best again (a later, equal evaluation)
      eval(40, -20, -7.0)  // 6
  };
  auto order = [&](int keep, double spacing) {
    std::vector<int> out;
    for (const SubtaskEvaluation<double>& r : detail::refinement_ranking(feasible, keep, spacing))
      for (std::size_t i = 0; i < feasible.size(); ++i)
        if (feasible[i].a == r.a && feasible[i].cost == r.cost) {
          out.push_back(static_cast<int>(i));
          break;
        }
    return out;
  };
  // The best distinct ones first (5 repeats 1), then the best 5° apart not among them: 1, 3, 6 (2, 0
  // and 5 lie within 5° of 1, 4 within 5° of 3).
  CHECK(order(5, deg(5)) == std::vector<int>{1, 2, 0, 3, 4, 6});
  CHECK(order(2, deg(5)) == std::vector<int>{1, 2, 3});
  CHECK(order(1, deg(5)) == std::vector<int>{1});
  CHECK(order(3, deg(3.5)) == std::vector<int>{1, 2, 0, 3, 4});  // 4 is 4° from 3 and 5° from 1
  CHECK(order(10, 0) == std::vector<int>{1, 2, 0, 3, 4, 6});     // no spacing: the distinct ones alone
  CHECK(detail::refinement_ranking({}, 5, deg(5)).empty());
  PlannerOptions bad = PlannerOptions::fast();
  for (const double spacing : {-0.1, 4.0, std::numeric_limits<double>::infinity()}) {
    bad.refinement_spacing = spacing;
    CHECK_THROWS_WITH(validate_planner_options(bad), Catch::Contains("PlannerOptions.refinement_spacing = "));
  }
}

TEST_CASE("dressing: an incomplete refinement falls back to the next best arm configurations", "[dressing]") {
  const PlannerProblem p = default_problem();
  PlannerOptions one = tiny_budget();
  one.refinement.population = 2;  // a weak refinement, so that some of the best's miss a goal
  one.refinement.iterations = 1;
  one.refinement_candidates = 1;
  PlannerOptions five = one;
  five.refinement_candidates = 5;
  int fell_back = 0, complete_first = 0;
  for (const Side side : {Side::Left, Side::Right}) {
    for (const SubtaskKind kind : {SubtaskKind::WholeArm, SubtaskKind::Forearm, SubtaskKind::UpperArm}) {
      const Subtask subtask{side, kind};
      INFO(to_string(subtask));
      const SubtaskPlan a = plan_subtask(p, subtask, std::nullopt, one);
      const SubtaskPlan b = plan_subtask(p, subtask, std::nullopt, five);
      REQUIRE_FALSE(b.ranked.empty());
      // The ranked evaluations passed the person's checks; the first (up to five) are the best
      // distinct ones, best first, the first the mid level's best (what a single refinement refines);
      // those after them lie the spacing apart from one another and from the best.
      CHECK(b.ranked.size() <= 9);
      CHECK(a.ranked.size() == 1);
      CHECK(b.ranked.front().a == a.best.a);
      auto distance = [&](std::size_t i, std::size_t j) {
        return (b.ranked[i].a.coeffs() - b.ranked[j].a.coeffs()).cwiseAbs().maxCoeff();
      };
      for (std::size_t i = 0; i < b.ranked.size(); ++i) {
        CHECK(b.ranked[i].human.feasible);
        for (std::size_t j = 0; j < i; ++j) CHECK(distance(i, j) > 0);
        if (i > 0 && i < 5) CHECK(b.ranked[i - 1].cost <= b.ranked[i].cost);
        if (i >= 5) {
          CHECK(b.ranked[i].cost >= b.ranked[0].cost);
          CHECK(distance(i, 0) >= five.refinement_spacing);
          for (std::size_t j = 5; j < i; ++j) CHECK(distance(i, j) >= five.refinement_spacing);
        }
      }
      CHECK(a.refined_rank == 0);
      if (a.complete) {  // a complete first refinement is the plan, as with one candidate
        ++complete_first;
        CHECK(b.refined_rank == 0);
        CHECK(b.objective == a.objective);
        CHECK(b.refined.config == a.refined.config);
        continue;
      }
      if (b.complete) {
        // The plan is the first complete refinement: the evaluation at its rank, refined alone.
        ++fell_back;
        REQUIRE(b.refined_rank >= 1);
        CHECK(b.best.a == b.ranked[static_cast<std::size_t>(b.refined_rank)].a);
        SubtaskPlan alone = b;
        alone.ranked = {b.ranked[static_cast<std::size_t>(b.refined_rank)]};
        refine_subtask_plan(p, subtask_feasibility_context(p, subtask, std::nullopt),
                            DressingScene<double>(p.human, p.wheelchair), five, alone);
        CHECK(alone.complete);
        CHECK(alone.objective == b.objective);
        CHECK(alone.refined.config == b.refined.config);
        CHECK(b.robot_evaluations > a.robot_evaluations);
      } else {
        CHECK(b.refined_rank == 0);
        CHECK(b.reason.find(a.reason) == 0);
        CHECK(b.reason.find("refinements of the next " + std::to_string(b.ranked.size() - 1)) != std::string::npos);
      }
    }
  }
  CHECK(complete_first > 0);
  CHECK(fell_back > 0);
}

TEST_CASE("dressing: the planner's levels run one at a time compose into plan_subtask", "[dressing]") {
  const PlannerProblem p = default_problem();
  const PlannerOptions budget = tiny_budget();
  const Subtask subtask{Side::Left, SubtaskKind::Forearm};
  const SubtaskPlan whole = plan_subtask(p, subtask, std::nullopt, budget);
  REQUIRE(whole.grid_feasible > 0);

  SubtaskPlan plan;
  plan.subtask = subtask;
  const ArmFeasibilityContext<double> ctx = subtask_feasibility_context(p, subtask, std::nullopt);
  // Level 1–2: every grid point is counted once, feasible or rejected by one check; the seeds are
  // feasible grid members.
  REQUIRE(plan_grid_and_seeds(p, ctx, budget, plan));
  std::int64_t rejected = 0;
  for (std::int64_t r : plan.grid_rejected) rejected += r;
  CHECK(plan.grid_points == plan.grid_feasible + rejected);
  REQUIRE(plan.seeds.size() == static_cast<std::size_t>(budget.seeds.k));
  for (const A& seed : plan.seeds) CHECK(check_arm_configuration(ctx, subtask.side, subtask.kind, seed).feasible);
  // Level 3: the best of every evaluation, found by the counted evaluations.
  const DressingScene<double> scene(p.human, p.wheelchair);
  REQUIRE(optimize_arm_configuration(p, ctx, scene, budget, plan));
  CHECK(plan.arm_evaluations == budget.arm_population * budget.arm_iterations * budget.seeds.k);
  CHECK(plan.best.human.feasible);
  // Level 4 alone, from the same best, gives plan_subtask's refinement bit for bit.
  refine_subtask_plan(p, ctx, scene, budget, plan);
  CHECK(plan.best.a == whole.best.a);
  CHECK(plan.refined.config == whole.refined.config);
  CHECK(plan.objective == whole.objective);
  CHECK(plan.complete == whole.complete);
  CHECK(plan.joint_path.size() == whole.joint_path.size());
  CHECK(plan.robot_evaluations == whole.robot_evaluations);

  // A level that finds nothing says why and stops the subtask there.
  PlannerProblem narrow = default_problem();
  narrow.left_rom.lower = narrow.left_rom.upper = A(deg(10), deg(10), deg(10), deg(10));  // one infeasible point
  SubtaskPlan none;
  none.subtask = subtask;
  CHECK_FALSE(plan_grid_and_seeds(narrow, subtask_feasibility_context(narrow, subtask, std::nullopt), budget, none));
  CHECK(none.reason.find("no feasible arm configuration among the 1 grid points") == 0);
  CHECK(plan_subtask(narrow, subtask, std::nullopt, budget).reason == none.reason);
}

TEST_CASE("dressing: planner input validation names the field", "[dressing]") {
  using toorad::test::invalid_argument_message;
  PlannerOptions b = PlannerOptions::fast();
  b.arm_population = 1;
  CHECK(invalid_argument_message([&] { validate_planner_options(b); }).find("PlannerOptions.arm_population = 1") !=
        std::string::npos);
  b = PlannerOptions::fast();
  b.search.sigma[2] = 0;
  CHECK(invalid_argument_message([&] { validate_planner_options(b); }).find("RobotSearchOptions.sigma[2] = 0") !=
        std::string::npos);
  b = PlannerOptions::fast();
  b.arm_stopping.max_std = 0;
  CHECK(invalid_argument_message([&] {
          validate_planner_options(b);
        }).find("PlannerOptions.arm_stopping.max_std = 0") != std::string::npos);
  b = PlannerOptions::fast();
  b.search.stopping.tol_x = -1;
  CHECK(invalid_argument_message([&] {
          validate_planner_options(b);
        }).find("RobotSearchOptions.stopping.tol_x = -1: must be finite and >= 0") != std::string::npos);
  b = PlannerOptions::fast();
  b.refinement_sampling.per_limb_segment = 0;
  CHECK(invalid_argument_message([&] { validate_planner_options(b); }).find("GoalSampling.per_limb_segment = 0") !=
        std::string::npos);
  PlannerProblem p = default_problem();
  p.sequences.clear();
  CHECK(invalid_argument_message([&] {
          plan_dressing(p, PlannerOptions::fast());
        }).find("PlannerProblem.sequences is empty") != std::string::npos);
  // A box wide enough to hang the grid search is refused before any work, naming the arm and box.
  PlannerProblem wide = default_problem();
  wide.right_rom.lower = ArmAngles<double>(deg(-360), deg(-360), deg(-360), deg(-360));
  wide.right_rom.upper = ArmAngles<double>(deg(360), deg(360), deg(360), deg(360));
  CHECK(invalid_argument_message([&] { plan_dressing(wide, PlannerOptions::paper()); }) ==
        "the right arm's range of motion (-360..360, -360..360, -360..360, -360..360 deg) at 2.5 deg is a grid of " +
            std::to_string(289LL * 289 * 289 * 289) +
            " points, more than PlannerOptions.max_grid_points = 50000000: narrow the ranges or coarsen the grid");
  CHECK(planner_arm_grid(default_problem(), Side::Left, PlannerOptions::paper()).size() == 4789125);
  // The paper's numbers.
  const PlannerOptions paper = PlannerOptions::paper();
  CHECK(paper.arm_population == 20);
  CHECK(paper.arm_iterations == 50);
  CHECK(paper.search.population == 20);
  CHECK(paper.search.iterations == 20);
  CHECK(paper.search.seeds.size() == 5);
  CHECK(paper.refinement.iterations == 80);
  CHECK(paper.grid_step == Approx(deg(2.5)));
  PlannerProblem one = default_problem();
  CHECK(one.psi == 0.1);
  CHECK(one.weights.zeta == 0.5);
  CHECK(one.weights.eta == 5);
}

TEST_CASE("dressing: the scene moves the dressed arm in place", "[dressing]") {
  const PlannerProblem p = default_problem();
  DressingScene<double> scene(p.human, p.wheelchair);
  CHECK(scene.obstacles().size() == kBodyPartCount + Wheelchair<double>::kBoxCount + 2);
  CHECK(scene.gown_obstacles().size() == Wheelchair<double>::kBoxCount + 2);
  ArmPose<double> pose;
  arm_forward_kinematics(p.human, pose, Side::Left, kArmForward);
  scene.pose_arm(pose);
  const int forearm = static_cast<int>(arm_parts(Side::Left)[1]);
  CHECK((scene.obstacles().shape(forearm).capsule.p1 - pose.wrist).norm() == 0);
  CHECK((scene.obstacles().bound_center(forearm) - (pose.elbow + pose.wrist) / 2).norm() < 1e-15);
  const int right_forearm = static_cast<int>(arm_parts(Side::Right)[1]);
  CHECK(
      (scene.obstacles().shape(right_forearm).capsule.p1 - p.human.rest_capsule(arm_parts(Side::Right)[1]).p1).norm() ==
      0);
  const DressingScene<double> no_chair(p.human, std::nullopt);
  CHECK(no_chair.environment().gown_obstacles == nullptr);
}
