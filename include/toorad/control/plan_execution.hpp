#pragma once
/// @file
/// From a plan to runs on the mock robot: the goals in the robot's base frame, the mock's scenario
/// (the plan's base, lift, first joint vector and arm configuration, the person's motion and the
/// faults), execute_subtask() that runs one subtask, and execute_plan() that runs them all and
/// sums them up in an ExecutionResult — with the sleeve's verdict per subtask and the arms it
/// dressed when the mock simulates the cloth in the loop (MockRobotOptions::sleeve).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "toorad/control/dressing_run.hpp"
#include "toorad/control/executor.hpp"
#include "toorad/control/hardware_component.hpp"
#include "toorad/control/mock_robot.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/random.hpp"
#include "toorad/dressing/executable_plan.hpp"
#include "toorad/robot/robot_base_pose.hpp"

namespace toorad {

/// The subtask's tool-link goals X_BG in the base frame of `robot` (the PR2's base_footprint),
/// for the base the plan parks.
/// Allocation: the vector. Complexity: O(goals).
inline std::vector<Iso3<double>> gripper_goals_in_base(const ExecutableSubtask& s, const RobotArm& robot) {
  const Iso3<double> X_BW = robot.base_pose(s.robot).inverse();
  std::vector<Iso3<double>> goals;
  goals.reserve(s.gripper_W.size());
  for (const Iso3<double>& X_WG : s.gripper_W) goals.push_back(X_BW * X_WG);
  return goals;
}

/// How a planned subtask is run.
struct ExecutionOptions {
  PersonMotionOptions motion;  ///< the person's arm motion
  FaultPlan faults;            ///< what goes wrong
  std::uint64_t seed = 1;      ///< the motion's, the sensors' and the clock's streams derive from it
  RunOptions run;
  /// A sleeve held out: the person's reach (the planner's options), and how long the robot keeps
  /// holding after the reach's planned end [s].
  HoldOutOptions<double> hold_out;
  double hold_after_reach_s = 0.5;
};

namespace detail {
/// The seed of one random stream (`salt`) of subtask `index` of a run seeded `seed`.
inline std::uint64_t subtask_stream_seed(std::uint64_t seed, int index, std::uint64_t salt) noexcept {
  return mix64(seed ^ mix64(static_cast<std::uint64_t>(index) + salt));
}
}  // namespace detail

/// The mock's scenario for subtask `index` of a plan.
/// @throws InvalidArgument if the plan has no joint vector for the first goal.
inline MockScenario mock_scenario(const ExecutableSubtask& s, int index, const ExecutionOptions& settings) {
  TOORAD_CHECK(!s.joint_path.empty(), "subtask ", to_string(s.subtask), ": the plan has no joint path to start from");
  MockScenario scenario;
  scenario.robot = s.robot;
  scenario.arm = s.joint_path.front();
  scenario.side = s.subtask.side;
  scenario.a = s.a;
  scenario.kind = s.subtask.kind;
  scenario.motion = settings.motion;
  scenario.motion_seed = detail::subtask_stream_seed(settings.seed, index, 1);
  scenario.sensor_seed = detail::subtask_stream_seed(settings.seed, index, 51);
  scenario.faults = settings.faults;
  scenario.hold_out = s.subtask.assistance == Assistance::HoldOut;
  scenario.hold_out_options = settings.hold_out;
  return scenario;
}

/// Runs subtask `index` of a plan on `mock` with `executor` (see run_subtask); a held sleeve's
/// subtask (<arm>_forearm_held) holds its one goal while the mock's person reaches in
/// (DressingExecutor::start with the reach's time and hold_after_reach_s). With a sleeve in
/// the loop the run watches at least the sleeve trials' hold time after the end (the tool still, the
/// cloth settling) before the verdict, as a trial does.
/// @throws InvalidArgument from mock_scenario, MockRobot::set_scenario, DressingExecutor::start or
///         run_subtask.
inline SubtaskResult execute_subtask(MockRobot& mock, DressingExecutor& executor, const ExecutableSubtask& s, int index,
                                     const ExecutionOptions& settings, std::vector<TickRecord>* trace = nullptr) {
  mock.set_scenario(mock_scenario(s, index, settings));
  // A sleeve held out: the robot holds still through the person's reach and a little after.
  const double hold_s = mock.reach() ? mock.reach()->duration + settings.hold_after_reach_s : 0.0;
  executor.start(gripper_goals_in_base(s, mock.robot()), s.joint_path, hold_s);
  RunOptions run = settings.run;
  run.seed = detail::subtask_stream_seed(settings.seed, index, 101);
  run.clock_faults = settings.faults;
  if (const MockSleeve* sleeve = mock.sleeve())
    run.ticks_after_stop =
        std::max(run.ticks_after_stop,
                 static_cast<int>(
                     std::min(1e5, std::ceil(sleeve->options().trial.hold_time * executor.options().rate_hz - 1e-9))));
  HardwareComponent hardware(mock);
  return run_subtask(hardware, executor, run, trace, &mock);
}

/// One executed subtask.
struct ExecutedSubtask {
  Subtask subtask;
  SubtaskResult report;
  std::optional<MockSleeveState> cloth;  ///< the sleeve at the end (with the cloth in the loop)
};

/// The outcome of a whole plan's execution: every subtask's report, and the run as a whole.
struct ExecutionResult {
  std::vector<ExecutedSubtask> subtasks;
  bool success = false;                          ///< every subtask succeeded (false when there are none)
  ExecutorStatus status = ExecutorStatus::None;  ///< the first failed subtask's, Completed on success
  double duration_s = 0;                         ///< summed over the subtasks
  double peak_force_n = 0;                       ///< largest valid |F| read in any subtask
  int max_consecutive_ticks_over_limit = 0;      ///< the largest of any subtask
  double min_distance_m = kNaN;                  ///< smallest / largest valid capacitive reading while
  double max_distance_m = kNaN;                  ///< tracking, over every subtask (NaN: none)
  int arms = 0;                                  ///< distinct arms the subtasks dress
  /// Arms whose every subtask's sleeve ended in Success (only when every subtask ran with the
  /// cloth in the loop).
  std::optional<int> arms_dressed;
};

/// The report of `subtasks` run in order (see ExecutionResult).
/// Allocation: the copy of `subtasks`. Complexity: O(subtasks).
inline ExecutionResult summarize_execution(std::vector<ExecutedSubtask> subtasks) {
  ExecutionResult out;
  out.success = !subtasks.empty();
  out.status = subtasks.empty() ? ExecutorStatus::None : ExecutorStatus::Completed;
  double min_d = std::numeric_limits<double>::infinity(), max_d = -std::numeric_limits<double>::infinity();
  std::set<Side> sides, undressed;
  bool cloth = !subtasks.empty();
  for (const ExecutedSubtask& run : subtasks) {
    sides.insert(run.subtask.side);
    cloth = cloth && run.cloth.has_value();
    if (!run.cloth || run.cloth->verdict.outcome != SleeveOutcome::Success) undressed.insert(run.subtask.side);
    const SubtaskResult& r = run.report;
    if (!r.success && out.success) out.status = r.status;
    out.success = out.success && r.success;
    out.duration_s += r.duration_s;
    out.peak_force_n = std::max(out.peak_force_n, r.peak_force_n);
    out.max_consecutive_ticks_over_limit =
        std::max(out.max_consecutive_ticks_over_limit, r.max_consecutive_ticks_over_limit);
    if (std::isfinite(r.min_distance_m)) min_d = std::min(min_d, r.min_distance_m);
    if (std::isfinite(r.max_distance_m)) max_d = std::max(max_d, r.max_distance_m);
  }
  out.min_distance_m = std::isfinite(min_d) ? min_d : kNaN;
  out.max_distance_m = std::isfinite(max_d) ? max_d : kNaN;
  out.arms = static_cast<int>(sides.size());
  if (cloth) out.arms_dressed = static_cast<int>(sides.size() - undressed.size());
  out.subtasks = std::move(subtasks);
  return out;
}

/// Executes every subtask of `plan` in order on `mock` with `executor` (execute_subtask with the
/// subtask's index), each to its end whatever the previous one did, as the person would be
/// dressed arm after arm. `traces`, if given, gets one trace per subtask.
/// @throws InvalidArgument if the plan is not feasible or has no subtasks, if it was made for
///         another robot than the mock's or the executor's (name and arm joints), or from
///         execute_subtask.
inline ExecutionResult execute_plan(const ExecutablePlan& plan, MockRobot& mock, DressingExecutor& executor,
                                    const ExecutionOptions& settings,
                                    std::vector<std::vector<TickRecord>>* traces = nullptr) {
  TOORAD_CHECK(plan.feasible && !plan.subtasks.empty(), "execute_plan: the plan (", plan.profile,
               ") holds no feasible plan: nothing to execute");
  for (const RobotArm* arm : {&mock.robot(), &executor.arm()}) {
    const char* whose = arm == &mock.robot() ? "mock's" : "executor's";
    TOORAD_CHECK(plan.robot.name == arm->name(), "execute_plan: the plan (", plan.profile, ") was made for robot '",
                 plan.robot.name, "', the ", whose, " robot is '", arm->name(), "'");
    TOORAD_CHECK(plan.robot.joints == arm->arm_joint_names(), "execute_plan: the plan (", plan.profile,
                 ") lists other arm joints than ", "the ", whose, " robot '", arm->name(), "'");
  }
  if (traces) traces->assign(plan.subtasks.size(), {});
  std::vector<ExecutedSubtask> runs;
  for (std::size_t i = 0; i < plan.subtasks.size(); ++i) {
    const ExecutableSubtask& s = plan.subtasks[i];
    const SubtaskResult report =
        execute_subtask(mock, executor, s, static_cast<int>(i), settings, traces ? &(*traces)[i] : nullptr);
    runs.push_back({s.subtask, report, mock.sleeve_state()});
  }
  return summarize_execution(std::move(runs));
}

}  // namespace toorad
