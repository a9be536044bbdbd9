#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include <toorad/cloth/sleeve_outcome.hpp>
#include <toorad/control/dressing_run.hpp>
#include <toorad/control/executor.hpp>
#include <toorad/control/fault_plan.hpp>
#include <toorad/control/hardware_component.hpp>
#include <toorad/control/mock_robot.hpp>
#include <toorad/control/mock_sleeve.hpp>
#include <toorad/control/plan_execution.hpp>
#include <toorad/core/types.hpp>

#include "control/control_test_support.hpp"
#include "support/alloc_guard.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::control_plan;
using toorad::test::control_problem;
using toorad::test::invalid_argument_message;
using toorad::test::kTick;

namespace {

MockRobotOptions with_sleeve() {
  MockRobotOptions options;
  options.sleeve = MockSleeveOptions{};
  return options;
}

}  // namespace

TEST_CASE("control: with the sleeve in the loop the plan dresses both arms and the F/T feels the cloth",
          "[control][cloth]") {
  MockRobot mock(control_problem().robot, control_problem().human, control_problem().wheelchair, with_sleeve());
  auto executor = std::make_unique<DressingExecutor>(control_problem().robot);
  std::vector<std::vector<TickRecord>> traces;
  const ExecutionResult r = execute_plan(control_plan(), mock, *executor, ExecutionOptions{}, &traces);
  REQUIRE(r.subtasks.size() == control_plan().subtasks.size());
  CHECK(r.success);
  CHECK(r.arms == 2);
  REQUIRE(r.arms_dressed.has_value());
  CHECK(*r.arms_dressed == 2);
  for (std::size_t i = 0; i < r.subtasks.size(); ++i) {
    const ExecutedSubtask& run = r.subtasks[i];
    REQUIRE(run.cloth.has_value());
    const SleeveVerdict<double>& v = run.cloth->verdict;
    INFO("subtask " << to_string(run.subtask) << ": " << to_string(v.outcome));
    CHECK(v.outcome == SleeveOutcome::Success);
    CHECK(v.passed_hand);
    CHECK(v.encircled_at_hand);
    CHECK(v.reached_goal);
    CHECK(v.peak_tool_force > 0);
    // The force on the tool is the cloth's (the electrode never touches the arm here), traced.
    bool moved = false;
    double last_progress = -1;
    for (const TickRecord& t : traces[i]) {
      REQUIRE(std::isfinite(t.cloth_force_n));
      CHECK(t.true_force_n == Approx(t.cloth_force_n).margin(1e-12));
      if (std::isfinite(t.rim_progress_m)) last_progress = t.rim_progress_m;
      moved = moved || t.command_norm > 0;
    }
    CHECK(moved);
    CHECK(last_progress == Approx(v.final_rim_progress));
  }
}

TEST_CASE("control: a subtask stopped early with the sleeve in the loop is not reported dressed", "[control][cloth]") {
  MockRobot mock(control_problem().robot, control_problem().human, control_problem().wheelchair, with_sleeve());
  auto executor = std::make_unique<DressingExecutor>(control_problem().robot);
  ExecutionOptions settings;
  settings.faults.add({FaultKind::FtSpike, 4.0, 4.1, 40});  // a force stop a few seconds into tracking
  const ExecutableSubtask& p = control_plan().subtasks[0];
  std::vector<TickRecord> first, second;
  const SubtaskResult a = execute_subtask(mock, *executor, p, 0, settings, &first);
  const std::optional<MockSleeveState> state = mock.sleeve_state();
  REQUIRE(state.has_value());
  CHECK_FALSE(a.success);
  CHECK(a.status == ExecutorStatus::ForceLimit);
  CHECK(state->verdict.outcome != SleeveOutcome::Success);
  CHECK_FALSE(state->verdict.reached_goal);
  // The run is deterministic: again, bit for bit.
  const SubtaskResult b = execute_subtask(mock, *executor, p, 0, settings, &second);
  REQUIRE(first.size() == second.size());
  for (std::size_t k = 0; k < first.size(); ++k) {
    CHECK(first[k].cloth_force_n == second[k].cloth_force_n);
    if (std::isfinite(first[k].rim_progress_m)) CHECK(first[k].rim_progress_m == second[k].rim_progress_m);
  }
  CHECK(mock.sleeve_state()->verdict.final_rim_progress == state->verdict.final_rim_progress);
  CHECK(b.retreat_m == a.retreat_m);
  // Without the cloth, the report says nothing about arms dressed.
  std::vector<ExecutedSubtask> without = {{p.subtask, a, std::nullopt}};
  CHECK_FALSE(summarize_execution(without).arms_dressed.has_value());
  std::vector<ExecutedSubtask> with = {{p.subtask, a, state}};
  CHECK(summarize_execution(with).arms_dressed == 0);
}

TEST_CASE("control: the mock's cycle with the sleeve in the loop allocates nothing", "[control][cloth][alloc]") {
  MockRobot mock(control_problem().robot, control_problem().human, control_problem().wheelchair, with_sleeve());
  ExecutionOptions settings;
  settings.motion.kind = PersonMotionKind::Tremor;
  mock.set_scenario(mock_scenario(control_plan().subtasks[0], 0, settings));
  HardwareComponent hardware(mock);
  REQUIRE(hardware.configure() == CallbackReturn::Success);  // the sleeve settles here (allocates the arm)
  REQUIRE(hardware.activate() == CallbackReturn::Success);
  Command command;
  command.arm_velocity.setConstant(0.05);
  State state;
  long allocations = -1;
  {
    toorad::test::AllocScope scope;
    for (std::int64_t t = 0; t <= 40 * kTick; t += kTick) {
      REQUIRE(hardware.read(Time{t}, Duration{t == 0 ? 0 : kTick}, state) == ReturnType::Ok);
      REQUIRE(hardware.write(Time{t}, Duration{kTick}, command) == ReturnType::Ok);
    }
    allocations = scope.count();
  }
  CHECK(allocations == 0);
  CHECK(mock.sleeve()->frames() == 120);  // 2 s at 60 frames/s
  CHECK(std::isfinite(mock.truth().rim_progress_m));
  CHECK(mock.truth().force_n > 0);
}

TEST_CASE("control: the sleeve in the loop refuses bad settings by name", "[control][cloth]") {
  MockRobotOptions options = with_sleeve();
  options.sleeve->trial.hold_time = -1;
  CHECK(invalid_argument_message([&] {
          MockRobot mock(control_problem().robot, control_problem().human, control_problem().wheelchair, options);
        }).find("SleeveTrialOptions.hold_time") != std::string::npos);
  options = with_sleeve();
  options.sleeve->trial.settle_time = 1e9;  // would simulate for ever before the first tick
  CHECK(invalid_argument_message([&] {
          MockRobot mock(control_problem().robot, control_problem().human, control_problem().wheelchair, options);
        }).find("MockSleeveOptions.trial.settle_time = 1e+09: must be <= 60 s") != std::string::npos);
  options = with_sleeve();
  options.sleeve->sleeve.around = 7;
  CHECK(invalid_argument_message([&] {
          MockRobot mock(control_problem().robot, control_problem().human, control_problem().wheelchair, options);
        }).find("SleeveOptions.around") != std::string::npos);
}
