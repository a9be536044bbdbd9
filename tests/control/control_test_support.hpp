#pragma once
// Shared by the control tests: the person and robot of the default profile, and a plan of it made
// by `toorad_plan --budget fast` (tests/data/plan-50th-percentile-fast.json), read once.

#include <cstdint>

#include <toorad/control/dressing_run.hpp>
#include <toorad/control/executor.hpp>
#include <toorad/control/hardware_component.hpp>
#include <toorad/control/mock_robot.hpp>
#include <toorad/dressing/planner_problem.hpp>
#include <toorad/dressing/trajectory_policy.hpp>
#include <toorad/io/plan_json.hpp>
#include <toorad/io/profile_json.hpp>
#include <toorad/robot/chain_robot.hpp>

#include "robot/robot_test_support.hpp"
#include "support/alloc_guard.hpp"

#ifndef TOORAD_TEST_DATA_DIR
#error "TOORAD_TEST_DATA_DIR must name tests/data"
#endif

namespace toorad::test {

/// One control period at 20 Hz [ns].
inline constexpr std::int64_t kTick = 50000000;

inline const PlannerProblem& control_problem() {
  static const PlannerProblem problem = planner_problem(default_profile());
  return problem;
}

inline const ExecutablePlan& control_plan() {
  static const ExecutablePlan plan = load_plan(TOORAD_TEST_DATA_DIR "/plan-50th-percentile-fast.json");
  return plan;
}

/// The built-in PR2 as a robot file's robot would be: its chain, limits and primitives through the
/// generic path, with the PR2's grasp (TrajectoryPolicy's p_GT, Rz(90°)).
inline ChainRobot pr2_chain_with_grasp(const RobotMounting& mount = {}) {
  const ChainRobot bare = pr2_as_chain_robot(control_problem().robot, mount);
  Iso3<double> grasp = bare.X_GT_right();
  grasp.translation() = TrajectoryPolicy<double>().p_GT;
  return ChainRobot(bare.chain(), bare.limits(), bare.collision(), grasp, bare.lift_joint(), mount);
}

/// run_subtask of the started `executor` on `mock` (its scenario set), counting the allocations
/// of the whole run into `allocations`.
inline SubtaskResult run_counting_allocations(MockRobot& mock, DressingExecutor& executor, const RunOptions& run,
                                              long& allocations) {
  AllocScope scope;
  HardwareComponent hardware(mock);
  SubtaskResult r = run_subtask(hardware, executor, run, nullptr, &mock);
  allocations = scope.count();
  return r;
}

}  // namespace toorad::test
