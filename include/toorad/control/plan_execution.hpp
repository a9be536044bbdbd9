#pragma once
/// @file
/// From a planned subtask to a run on the mock PR2: the goals in base_footprint, the mock's
/// scenario (the plan's base, spine, first joint vector and arm configuration, the person's motion
/// and the faults), and execute_subtask() that runs it.

#include <cstdint>
#include <vector>

#include "toorad/control/dressing_run.hpp"
#include "toorad/control/executor.hpp"
#include "toorad/control/mock_pr2.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/random.hpp"
#include "toorad/dressing/executable_subtask.hpp"
#include "toorad/robot/robot_placement.hpp"

namespace toorad {

/// The subtask's gripper goals X_BG in base_footprint, for the base the plan parks.
/// Allocation: the vector. Complexity: O(goals).
inline std::vector<Iso3<double>> gripper_goals_in_base(const ExecutableSubtask& s) {
  const Iso3<double> X_BW = robot_base_pose(s.robot).inverse();
  std::vector<Iso3<double>> goals;
  goals.reserve(s.gripper_W.size());
  for (const Iso3<double>& X_WG : s.gripper_W) goals.push_back(X_BW * X_WG);
  return goals;
}

/// How a planned subtask is run.
struct ExecutionSettings {
  PersonMotionOptions motion;  ///< the person's arm motion
  FaultPlan faults;            ///< what goes wrong
  std::uint64_t seed = 1;      ///< the motion's, the sensors' and the clock's streams derive from it
  RunOptions run;
};

namespace detail {
/// The seed of one random stream (`salt`) of subtask `index` of a run seeded `seed`.
inline std::uint64_t subtask_stream_seed(std::uint64_t seed, int index, std::uint64_t salt) noexcept {
  return mix64(seed ^ mix64(static_cast<std::uint64_t>(index) + salt));
}
}  // namespace detail

/// The mock's scenario for subtask `index` of a plan.
/// @throws InvalidArgument if the plan has no joint vector for the first goal.
inline MockScenario mock_scenario(const ExecutableSubtask& s, int index, const ExecutionSettings& settings) {
  TOORAD_CHECK(!s.joint_path.empty(), "subtask ", to_string(s.subtask), ": the plan has no joint path to start from");
  MockScenario scenario;
  scenario.robot = s.robot;
  scenario.arm = s.joint_path.front();
  scenario.side = s.subtask.side;
  scenario.a = s.a;
  scenario.motion = settings.motion;
  scenario.motion_seed = detail::subtask_stream_seed(settings.seed, index, 1);
  scenario.sensor_seed = detail::subtask_stream_seed(settings.seed, index, 51);
  scenario.faults = settings.faults;
  return scenario;
}

/// Runs subtask `index` of a plan on `mock` with `executor` (see run_subtask).
/// @throws InvalidArgument from mock_scenario, MockPr2::set_scenario, DressingExecutor::start or
///         run_subtask.
inline SubtaskReport execute_subtask(MockPr2& mock, DressingExecutor& executor, const ExecutableSubtask& s, int index,
                                     const ExecutionSettings& settings, std::vector<TickRecord>* trace = nullptr) {
  mock.set_scenario(mock_scenario(s, index, settings));
  executor.start(gripper_goals_in_base(s), s.joint_path);
  RunOptions run = settings.run;
  run.seed = detail::subtask_stream_seed(settings.seed, index, 101);
  return run_subtask(mock, executor, run, trace);
}

}  // namespace toorad
