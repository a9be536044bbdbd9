#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <toorad/body/profile.hpp>
#include <toorad/cloth/sleeve_outcome.hpp>
#include <toorad/control/chain_arm.hpp>
#include <toorad/control/dressing_run.hpp>
#include <toorad/control/executor.hpp>
#include <toorad/control/fault_plan.hpp>
#include <toorad/control/hardware_component.hpp>
#include <toorad/control/mock_robot.hpp>
#include <toorad/control/mock_sleeve.hpp>
#include <toorad/control/person_motion.hpp>
#include <toorad/control/plan_execution.hpp>
#include <toorad/control/plan_validation.hpp>
#include <toorad/control/pr2_arm.hpp>
#include <toorad/core/constants.hpp>
#include <toorad/core/parallel.hpp>
#include <toorad/core/random.hpp>
#include <toorad/core/types.hpp>
#include <toorad/dressing/executable_plan.hpp>
#include <toorad/robot/pr2_ik.hpp>
#include <toorad/robot/pr2_model.hpp>
#include <toorad/robot/robot_base_pose.hpp>

#include "control/control_test_support.hpp"
#include "support/alloc_guard.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::control_plan;
using toorad::test::control_problem;
using toorad::test::invalid_argument_message;

namespace {

// What must hold on every run, judged from its trace (ground truth and what the executor saw).
void check_invariants(const SubtaskResult& r, const std::vector<TickRecord>& trace, const ExecutorOptions& options) {
  const double force_limit = options.force_limit_n;
  REQUIRE(!trace.empty());
  // Never more than one consecutive tick above the limit (ground truth).
  CHECK(r.max_consecutive_ticks_over_limit <= 1);
  // The retreat is bounded, and only after the stops that call for one.
  CHECK(r.retreat_m <= options.retreat_distance_m + 1e-12);
  if (r.retreat_m > 0) CHECK((r.status == ExecutorStatus::ForceLimit || r.status == ExecutorStatus::CapacitiveLost));
  bool triggered = false, stopped = false, over_seen = false, retreat_over = false;
  int stale_run = 0;
  for (std::size_t k = 0; k < trace.size(); ++k) {
    const TickRecord& t = trace[k];
    INFO("tick " << k << " at " << t.t_s << " s, phase " << to_string(t.phase) << ", stop " << to_string(t.status));
    const bool ended = t.phase == ExecutorPhase::Stopped || t.phase == ExecutorPhase::Done;
    // The stop is commanded in the first tick a valid reading is over the threshold.
    if (!over_seen && t.ft_valid && t.force_n > force_limit) {
      over_seen = true;
      CHECK(ended);
      CHECK(t.command_norm == 0);
    }
    // No motion while the capacitive reading is invalid (so never toward the arm blind), but the
    // retreat's, which moves away from it.
    if (!t.capacitive_valid && !t.retreating) CHECK(t.command_norm == 0);
    // Retreat steps: only after a stop, all in one run, never with an invalid force reading.
    if (t.retreating) {
      CHECK(stopped);
      CHECK_FALSE(retreat_over);
      CHECK(t.ft_valid);
    }
    if (stopped && !t.retreating) retreat_over = true;
    // Stale data: hold; stop by the third stale tick. A failed read stops at once.
    stale_run = t.stale ? stale_run + 1 : 0;
    if (t.stale) CHECK(t.command_norm == 0);
    if (t.stale) CHECK_FALSE(t.retreating);
    if (stale_run >= 3) CHECK(ended);
    if (!t.read_ok) CHECK(ended);
    // No motion before the trigger.
    if (t.phase == ExecutorPhase::Tracking || t.phase == ExecutorPhase::Reconfiguring) triggered = true;
    if (!triggered && !ended) CHECK(t.command_norm == 0);
    // Zero command after a latched stop (no reset here) but for its retreat.
    if (stopped && !t.retreating) CHECK(t.command_norm == 0);
    stopped = stopped || ended;
  }
}

}  // namespace

TEST_CASE("control: the plan's subtasks become mock scenarios", "[control]") {
  const ExecutableSubtask& p = control_plan().subtasks[1];
  ExecutionOptions settings;
  settings.seed = 5;
  const MockScenario s = mock_scenario(p, 1, settings);
  CHECK(s.robot == p.robot);
  CHECK(s.arm == p.joint_path.front());
  CHECK(s.side == p.subtask.side);
  CHECK(s.a == p.a);
  CHECK(s.motion_seed != mock_scenario(p, 0, settings).motion_seed);
  CHECK(s.sensor_seed != s.motion_seed);
  // The goals in base_footprint are the plan's gripper goals seen from the parked base, and the
  // plan's first joint vector reaches the first of them.
  const std::vector<Iso3<double>> goals = gripper_goals_in_base(p, Pr2Arm(control_problem().robot));
  REQUIRE(goals.size() == p.gripper_W.size());
  const Iso3<double> X_BG0 =
      pr2_tool_pose(control_problem().robot, pr2_full_config(p.robot[3], Vec<double, 7>(p.joint_path[0])));
  CHECK((X_BG0.translation() - goals[0].translation()).norm() < 1e-6);
  CHECK((base_footprint_pose(p.robot) * goals.back()).isApprox(p.gripper_W.back(), 1e-12));
  ExecutableSubtask empty = p;
  empty.joint_path.clear();
  CHECK(invalid_argument_message([&] { mock_scenario(empty, 0, settings); }).find("no joint path") !=
        std::string::npos);
}

TEST_CASE("control: a gently moving person is dressed along the whole plan", "[control]") {
  MockRobot mock(control_problem().robot, control_problem().human, control_problem().wheelchair);
  auto executor = std::make_unique<DressingExecutor>(control_problem().robot);
  std::vector<TickRecord> trace;
  for (PersonMotionKind kind :
       {PersonMotionKind::Still, PersonMotionKind::Drift, PersonMotionKind::Tremor, PersonMotionKind::Step}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      for (int i = 0; i < static_cast<int>(control_plan().subtasks.size()); ++i) {
        ExecutionOptions settings;
        settings.motion.kind = kind;
        settings.seed = seed;
        const SubtaskResult r =
            execute_subtask(mock, *executor, control_plan().subtasks[static_cast<std::size_t>(i)], i, settings, &trace);
        INFO(to_string(kind) << " seed " << seed << " subtask " << i << ": " << to_string(r.status));
        CHECK(r.success);
        check_invariants(r, trace, executor->options());
      }
    }
  }
}

TEST_CASE("control: executing a plan runs every subtask and sums them up", "[control]") {
  MockRobot mock(control_problem().robot, control_problem().human, control_problem().wheelchair);
  auto executor = std::make_unique<DressingExecutor>(control_problem().robot);
  ExecutionOptions settings;
  settings.motion.kind = PersonMotionKind::Tremor;
  std::vector<std::vector<TickRecord>> traces;
  const ExecutionResult report = execute_plan(control_plan(), mock, *executor, settings, &traces);
  REQUIRE(report.subtasks.size() == control_plan().subtasks.size());
  REQUIRE(traces.size() == report.subtasks.size());
  double duration = 0;
  for (std::size_t i = 0; i < report.subtasks.size(); ++i) {
    // Each subtask as execute_subtask runs it alone.
    const SubtaskResult alone =
        execute_subtask(mock, *executor, control_plan().subtasks[i], static_cast<int>(i), settings);
    CHECK(report.subtasks[i].subtask == control_plan().subtasks[i].subtask);
    CHECK(report.subtasks[i].report.duration_s == alone.duration_s);
    CHECK(report.subtasks[i].report.peak_force_n == alone.peak_force_n);
    CHECK(static_cast<int>(traces[i].size()) == alone.ticks);
    duration += alone.duration_s;
  }
  CHECK(report.success);
  CHECK(report.status == ExecutorStatus::Completed);
  CHECK(report.duration_s == duration);
  ExecutablePlan infeasible = control_plan();
  infeasible.feasible = false;
  CHECK(toorad::test::invalid_argument_message([&] {
          execute_plan(infeasible, mock, *executor, settings);
        }).find("holds no feasible plan") != std::string::npos);
}

TEST_CASE("control: a sleeve held out is held still while the person reaches in and it goes on",
          "[control][held][alloc]") {
  const ExecutablePlan plan = load_plan(TOORAD_TEST_DATA_DIR "/plan-holds-sleeve-out-left-fast.json");
  validate_executable_plan(plan, default_profile(), Pr2Arm(control_problem().robot));
  REQUIRE(plan.subtasks.size() == 2);
  const ExecutableSubtask& held = plan.subtasks[0];
  REQUIRE(held.subtask == Subtask{Side::Left, SubtaskKind::Forearm, Assistance::HoldOut});
  REQUIRE(held.reach);
  MockRobotOptions cloth;
  cloth.sleeve = MockSleeveOptions{};
  MockRobot mock(control_problem().robot, control_problem().human, control_problem().wheelchair, cloth);
  DressingExecutor executor(control_problem().robot);
  ExecutionOptions settings;
  settings.motion.kind = PersonMotionKind::Tremor;
  std::vector<TickRecord> trace;
  const SubtaskResult r = execute_subtask(mock, executor, held, 0, settings, &trace);
  REQUIRE(mock.reach());
  CHECK(mock.reach()->travel == Approx(held.reach->travel_m).margin(1e-6));  // the planned reach
  CHECK(r.success);
  CHECK(r.status == ExecutorStatus::Completed);
  CHECK(r.duration_s == Approx(held.reach->duration_s + settings.hold_after_reach_s).margin(0.06));
  CHECK(r.path_m < 1e-6);  // the robot held still
  int commanded = 0;
  for (const TickRecord& t : trace) commanded += t.command_norm > 0;
  CHECK(commanded == 0);
  const std::optional<MockSleeveState> sleeve = mock.sleeve_state();
  REQUIRE(sleeve);
  CHECK(sleeve->verdict.outcome == SleeveOutcome::Success);  // the moving arm went into the sleeve
  CHECK(sleeve->verdict.peak_tool_force < 5);

  // Supervised while it holds: with a stand-off the reaching arm comes inside, the hold stops
  // (too_close) and the gripper backs away.
  ExecutorOptions careful;
  careful.hold_min_distance_m = 0.06;
  DressingExecutor wary(control_problem().robot, careful);
  const SubtaskResult close = execute_subtask(mock, wary, held, 0, settings);
  CHECK_FALSE(close.success);
  CHECK(close.status == ExecutorStatus::TooClose);
  CHECK(close.retreat_m > 0);

  // The loop allocates nothing: the held run (the person reaching in, the cloth carried) makes as
  // many allocations as a run of its first tick only — the sleeve's set-up at configure.
  {
    auto count = [&](double max_duration_s) {
      mock.set_scenario(mock_scenario(held, 0, settings));
      DressingExecutor quiet(control_problem().robot);
      quiet.start(gripper_goals_in_base(held, quiet.arm()), held.joint_path,
                  mock.reach()->duration + settings.hold_after_reach_s);
      RunOptions run = settings.run;
      run.max_duration_s = max_duration_s;
      long allocations = -1;
      (void)toorad::test::run_counting_allocations(mock, quiet, run, allocations);
      return allocations;
    };
    const long whole = count(RunOptions{}.max_duration_s), first = count(0.05);  // 0.05 s: one tick
    CHECK(whole == first);
  }

  // The whole plan: the robot pulls the upper arm after the person put the forearm in.
  const ExecutionResult whole = execute_plan(plan, mock, executor, settings);
  CHECK(whole.success);
  REQUIRE(whole.arms_dressed);
  CHECK(*whole.arms_dressed == 1);
}

namespace {

// One run of the fault matrix: its case, seed and fault, and what came of it.
struct MatrixRun {
  int c = 0;
  std::uint64_t seed = 0;
  Fault fault;
  ExecutionOptions settings;
  int subtask = 0;
  SubtaskResult result;
  std::vector<TickRecord> trace;
  std::optional<SleeveVerdict<double>> cloth;
};

// Every fault kind, then the two person motions that are faults of their own (jerks, a step).
constexpr int kMatrixCases = kFaultKindCount + 2;

// The case and seed's fault, motion and subtask (drawn from their own stream: the matrix is the
// same whatever runs it, and wherever).
MatrixRun matrix_setup(int c, std::uint64_t seed) {
  MatrixRun run;
  run.c = c;
  run.seed = seed;
  Rng rng(seed, static_cast<std::uint64_t>(c));
  ExecutionOptions& settings = run.settings;
  settings.seed = mix64(seed * 131 + static_cast<std::uint64_t>(c));
  settings.run.ticks_after_stop = 10;
  const PersonMotionKind gentle[] = {PersonMotionKind::Still, PersonMotionKind::Drift, PersonMotionKind::Tremor};
  settings.motion.kind = gentle[rng.uniform_int(3)];
  Fault& f = run.fault;
  f.start_s = rng.uniform(1.5, 9.0);
  f.end_s = f.start_s + rng.uniform(0.05, 1.5);
  if (c < kFaultKindCount) {
    f.kind = static_cast<FaultKind>(c);
    switch (f.kind) {
      case FaultKind::CapacitiveNoise:
        f.magnitude = rng.uniform(0.001, 0.02);
        break;
      case FaultKind::CapacitiveBias:
        f.magnitude = rng.uniform(-0.03, 0.03);
        break;
      case FaultKind::FtSpike:
        f.magnitude = rng.uniform(5, 60);
        break;
      case FaultKind::FtSaturation:
        f.magnitude = rng.uniform(0.5, 10);
        break;
      case FaultKind::Jitter:
        f.start_s = 0;
        f.end_s = 1000;
        f.magnitude = rng.uniform(0.001, 0.02);
        break;
      case FaultKind::EmergencyStop:
      case FaultKind::CommunicationFailure:
        f.end_s = std::numeric_limits<double>::infinity();
        break;
      default:
        break;
    }
    settings.faults.add(f);
  } else {
    settings.motion.kind = c == kMatrixCases - 2 ? PersonMotionKind::Jerks : PersonMotionKind::Step;
    settings.motion.jerk_rate_hz = 0.5;
    settings.motion.jerk_amplitude_rad = 8 * toorad::kPi / 180;
    settings.motion.step_time_s = f.start_s;
    settings.motion.step_amplitude_rad = rng.uniform(2, 10) * toorad::kPi / 180;
  }
  run.subtask = static_cast<int>(rng.uniform_int(control_plan().subtasks.size()));
  return run;
}

// Every case × seeds 1..seeds on mocks built with `mock_options`, on two threads (each with its
// own mock and executor; every run is independent, so the results do not depend on the split).
std::vector<MatrixRun> run_fault_matrix(const MockRobotOptions& mock_options, std::uint64_t seeds) {
  std::vector<MatrixRun> runs;
  for (int c = 0; c < kMatrixCases; ++c)
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) runs.push_back(matrix_setup(c, seed));
  constexpr std::size_t kThreads = 2;
  ThreadPool pool(static_cast<int>(kThreads));
  pool.run(kThreads, [&](std::size_t thread) {
    MockRobot mock(control_problem().robot, control_problem().human, control_problem().wheelchair, mock_options);
    auto executor = std::make_unique<DressingExecutor>(control_problem().robot);
    for (std::size_t i = thread; i < runs.size(); i += kThreads) {
      MatrixRun& run = runs[i];
      run.result = execute_subtask(mock, *executor, control_plan().subtasks[static_cast<std::size_t>(run.subtask)],
                                   run.subtask, run.settings, &run.trace);
      if (const auto state = mock.sleeve_state()) run.cloth = state->verdict;
    }
  });
  return runs;
}

// Checks every run's invariants and what each fault must end in, and prints the table (one line
// per case: completed runs, stop reasons, retreats, and with the cloth the sleeves' outcomes).
void check_fault_matrix(const std::vector<MatrixRun>& runs, std::uint64_t seeds) {
  const ExecutorOptions options;
  std::array<int, kMatrixCases> successes{}, counts{}, retreats{};
  std::array<double, kMatrixCases> retreat_m{};
  std::array<std::array<int, 10>, kMatrixCases> reasons{};
  std::array<std::array<int, 3>, kMatrixCases> outcomes{};
  std::array<std::array<int, 3>, kMatrixCases> recoveries{};  // attempts by RecoveryKind
  for (const MatrixRun& run : runs) {
    const SubtaskResult& r = run.result;
    const Fault& f = run.fault;
    const auto c = static_cast<std::size_t>(run.c);
    INFO("case " << run.c << " (" << (run.c < kFaultKindCount ? to_string(f.kind) : "motion") << ") seed " << run.seed
                 << ": fault " << f.start_s << " to " << f.end_s << " s, magnitude " << f.magnitude << ", motion "
                 << to_string(run.settings.motion.kind) << ", stop " << to_string(r.status));
    check_invariants(r, run.trace, options);
    ++counts[c];
    successes[c] += r.success ? 1 : 0;
    retreats[c] += r.retreat_m > 0 ? 1 : 0;
    retreat_m[c] += r.retreat_m;
    for (const ExecutorRecovery& a : r.recoveries) ++recoveries[c][static_cast<std::size_t>(a.by)];
    ++reasons[c][static_cast<std::size_t>(r.status)];
    if (run.cloth) {
      const SleeveVerdict<double>& v = *run.cloth;
      ++outcomes[c][static_cast<std::size_t>(v.outcome)];
      // A stopped subtask's sleeve is not on: it stopped short of the goal.
      if (!r.success) CHECK(v.outcome != SleeveOutcome::Success);
      if (r.success && v.outcome != SleeveOutcome::Success)
        WARN("case " << run.c << " seed " << run.seed << " (" << to_string(run.settings.motion.kind) << ", subtask "
                     << run.subtask << ") completed with the sleeve " << to_string(v.outcome) << ": reached goal "
                     << v.reached_goal << ", final rim " << v.final_rim_progress << " m, final extra lag "
                     << v.final_extra_lag << " m, peak force " << v.peak_tool_force << " N");
    }
    // What a fault that struck while the robot was still working must end in.
    const bool struck = f.start_s < r.duration_s;
    if (run.c < kFaultKindCount && struck) {
      switch (f.kind) {
        case FaultKind::EmergencyStop:
          CHECK(r.status == ExecutorStatus::EmergencyStop);
          break;
        case FaultKind::CommunicationFailure:
          CHECK(r.status == ExecutorStatus::HardwareError);
          break;
        case FaultKind::FtDropout:
          CHECK(r.status == ExecutorStatus::ForceSensorInvalid);
          break;
        case FaultKind::FtSpike:
          if (f.magnitude > 20) CHECK(r.status == ExecutorStatus::ForceLimit);
          if (f.magnitude < 10) CHECK(r.success);
          break;
        case FaultKind::MissedTicks:
        case FaultKind::CapacitiveStuck:
          if (f.end_s - f.start_s > 0.16) CHECK(r.status == ExecutorStatus::StaleData);
          break;
        case FaultKind::Jitter:
          CHECK(r.success);
          break;
        default:
          break;
      }
    }
  }
  int total = 0;
  for (std::size_t c = 0; c < static_cast<std::size_t>(kMatrixCases); ++c) {
    total += counts[c];
    const int ci = static_cast<int>(c);
    std::string line = std::string(ci < kFaultKindCount     ? to_string(static_cast<FaultKind>(ci))
                                   : ci == kMatrixCases - 2 ? "jerks"
                                                            : "step") +
                       ": " + std::to_string(successes[c]) + "/" + std::to_string(counts[c]) + " completed;";
    for (std::size_t k = 0; k < 10; ++k)
      if (reasons[c][k] > 0)
        line += std::string(" ") + to_string(static_cast<ExecutorStatus>(k)) + " " + std::to_string(reasons[c][k]);
    if (retreats[c] > 0)
      line += "; retreated " + std::to_string(retreats[c]) + " (mean " +
              std::to_string(std::lround(1000 * retreat_m[c] / retreats[c])) + " mm)";
    if (recoveries[c][0] + recoveries[c][1] + recoveries[c][2] > 0)
      line += "; recoveries: ik_solution " + std::to_string(recoveries[c][0]) + ", replan " +
              std::to_string(recoveries[c][1]) + ", none " + std::to_string(recoveries[c][2]);
    if (outcomes[c][0] + outcomes[c][1] + outcomes[c][2] > 0)
      line += "; sleeve success " + std::to_string(outcomes[c][0]) + ", caught " + std::to_string(outcomes[c][1]) +
              ", missed " + std::to_string(outcomes[c][2]);
    WARN(line);
  }
  CHECK(total == static_cast<int>(kMatrixCases * seeds));
}

// Seeds per case: `fallback`, or the environment's TOORAD_FAULT_MATRIX_SEEDS (for measuring the
// whole matrix; docs/validation.md).
std::uint64_t matrix_seeds(std::uint64_t fallback) {
  const char* text = std::getenv("TOORAD_FAULT_MATRIX_SEEDS");
  if (text == nullptr) return fallback;
  const long long n = std::atoll(text);
  REQUIRE(n >= 1);
  REQUIRE(n <= 100000);
  return static_cast<std::uint64_t>(n);
}

}  // namespace

TEST_CASE("control: a step that takes a goal out of reach is recovered and never skipped", "[control]") {
  // The fault matrix's step case whose 7.5° step drives the shoulder pan and lift to their limits
  // at goal 9 of 20 (an ik_failure stop without recovery).
  const MatrixRun setup = matrix_setup(kMatrixCases - 1, 11);
  const ExecutableSubtask& p = control_plan().subtasks[static_cast<std::size_t>(setup.subtask)];
  MockRobot mock(control_problem().robot, control_problem().human, control_problem().wheelchair);
  struct Case {
    bool solutions, replan;
    RecoveryKind first;
  };
  for (const Case& c : {Case{true, true, RecoveryKind::IkSolution}, Case{false, true, RecoveryKind::Replan},
                        Case{false, false, RecoveryKind::None}}) {
    INFO("recover with IK solutions " << c.solutions << ", with a re-plan " << c.replan);
    ExecutorOptions options;
    options.recover_with_ik_solutions = c.solutions;
    options.recover_with_replan = c.replan;
    auto executor = std::make_unique<DressingExecutor>(control_problem().robot, options);
    std::vector<TickRecord> trace;
    const SubtaskResult r = execute_subtask(mock, *executor, p, setup.subtask, setup.settings, &trace);
    check_invariants(r, trace, options);
    if (!c.solutions && !c.replan) {
      CHECK(r.status == ExecutorStatus::IkFailure);
      CHECK(r.goals_reached < r.goal_count);
      CHECK(r.recoveries.empty());
      continue;
    }
    CHECK(r.success);
    CHECK(r.goals_reached == r.goal_count);
    REQUIRE_FALSE(r.recoveries.empty());
    CHECK(r.recoveries.front().by == c.first);
    int previous_goal = -1;
    for (const ExecutorRecovery& a : r.recoveries) {
      CHECK(a.by != RecoveryKind::None);
      CHECK(a.goal >= previous_goal);
      CHECK(a.joint_change_rad > 0);
      CHECK(a.joint_change_rad <= options.max_recovery_joint_step + 1e-12);
      CHECK((a.by == RecoveryKind::Replan) == (a.replanned_goals > 0));
      previous_goal = a.goal;
    }
    // The reconfiguration: at the joint speed limit at most, clear of the person all the way.
    int reconfiguring = 0;
    for (const TickRecord& t : trace) {
      if (t.phase != ExecutorPhase::Reconfiguring) continue;
      ++reconfiguring;
      CHECK(t.command_norm <= options.joint_speed_limit + 1e-12);
      CHECK(t.true_distance_m > MockRobotOptions{}.tool_radius_m);
    }
    CHECK(reconfiguring > 0);
  }
}

TEST_CASE("control: a recovery allocates nothing in the loop", "[control][alloc]") {
  const MatrixRun setup = matrix_setup(kMatrixCases - 1, 11);
  const ExecutableSubtask& p = control_plan().subtasks[static_cast<std::size_t>(setup.subtask)];
  // The built-in PR2 (closed-form IK) and the same robot through a robot file's path (ChainArm:
  // the generic IK's Newton steps and its full sweep).
  const Pr2Arm pr2(control_problem().robot);
  const ChainArm chain(toorad::test::pr2_chain_with_grasp());
  for (const RobotArm* arm : {static_cast<const RobotArm*>(&pr2), static_cast<const RobotArm*>(&chain)}) {
    CAPTURE(arm == &pr2 ? "Pr2Arm" : "ChainArm");
    MockRobot mock(*arm, control_problem().human, control_problem().wheelchair);
    ExecutorOptions options;
    options.recover_with_ik_solutions = false;  // the re-plan: the layered graph's search included
    auto executor = std::make_unique<DressingExecutor>(*arm, options);
    mock.set_scenario(mock_scenario(p, setup.subtask, setup.settings));
    executor->start(gripper_goals_in_base(p, executor->arm()), p.joint_path);
    RunOptions run = setup.settings.run;
    run.seed = detail::subtask_stream_seed(setup.settings.seed, setup.subtask, 101);  // execute_subtask's
    run.clock_faults = setup.settings.faults;
    long allocations = -1;
    const SubtaskResult r = toorad::test::run_counting_allocations(mock, *executor, run, allocations);
    // What one allocation of the report's list of recoveries (after the loop) counts in this build.
    long list = -1;
    {
      toorad::test::AllocScope scope;
      std::vector<ExecutorRecovery> recoveries;
      recoveries.reserve(2);
      list = scope.count();
    }
    CHECK(r.success);
    REQUIRE_FALSE(r.recoveries.empty());
    CHECK(r.recoveries.front().by == RecoveryKind::Replan);
    CHECK(allocations == list);
  }
}

TEST_CASE("control: the fault matrix keeps every safety invariant", "[control][faults]") {
#ifdef NDEBUG
  const std::uint64_t seeds = matrix_seeds(80);
#else
  const std::uint64_t seeds = matrix_seeds(8);  // unoptimized builds: a smaller matrix, the same checks
#endif
  check_fault_matrix(run_fault_matrix(MockRobotOptions{}, seeds), seeds);
}

// Optimized builds only: under the sanitizers (-O1, ASan) its 13 runs of cloth take two minutes of a
// core, while the same cloth-in-the-loop code runs there in the other [cloth] tests.
#ifdef NDEBUG
TEST_CASE("control: the fault matrix with the sleeve in the loop keeps every safety invariant",
          "[control][faults][cloth]") {
  // The cloth costs ~1.5 s of a core per run: 2 seeds per case here, the whole matrix measured
  // with TOORAD_FAULT_MATRIX_SEEDS=80 (docs/validation.md).
  const std::uint64_t seeds = matrix_seeds(2);
  MockRobotOptions cloth;
  cloth.sleeve = MockSleeveOptions{};
  check_fault_matrix(run_fault_matrix(cloth, seeds), seeds);
}
#endif
