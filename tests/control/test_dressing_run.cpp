#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include <toorad/cloth/xpbd_cloth.hpp>
#include <toorad/control/dressing_run.hpp>
#include <toorad/control/executor.hpp>
#include <toorad/control/fault_plan.hpp>
#include <toorad/control/hardware_component.hpp>
#include <toorad/control/hardware_interface.hpp>
#include <toorad/control/mock_robot.hpp>
#include <toorad/control/person_motion.hpp>
#include <toorad/control/plan_execution.hpp>
#include <toorad/core/types.hpp>
#include <toorad/dressing/executable_plan.hpp>
#include <toorad/dressing/trajectory_policy.hpp>

#include "control/control_test_support.hpp"
#include "support/alloc_guard.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::control_plan;
using toorad::test::control_problem;
using toorad::test::invalid_argument_message;

namespace {

struct Setup {
  MockRobot mock{control_problem().robot, control_problem().human, control_problem().wheelchair};
  std::unique_ptr<DressingExecutor> executor = std::make_unique<DressingExecutor>(control_problem().robot);
  std::vector<TickRecord> trace;

  SubtaskResult run(const ExecutionOptions& settings, int subtask = 0) {
    return execute_subtask(mock, *executor, control_plan().subtasks[static_cast<std::size_t>(subtask)], subtask,
                           settings, &trace);
  }
};

}  // namespace

TEST_CASE("control: a still person is dressed along the whole plan", "[control]") {
  Setup s;
  for (int i = 0; i < static_cast<int>(control_plan().subtasks.size()); ++i) {
    const SubtaskResult r = s.run(ExecutionOptions{}, i);
    INFO("subtask " << i << ": " << to_string(r.status));
    CHECK(r.success);
    CHECK(r.status == ExecutorStatus::Completed);
    CHECK(r.goals_reached == r.goal_count);
    CHECK(r.goal_count == static_cast<int>(control_plan().subtasks[static_cast<std::size_t>(i)].gripper_W.size()));
    CHECK(r.trigger_s > 0.5);  // the person presented the arm first
    CHECK(r.peak_force_n < 5);
    CHECK(r.max_consecutive_ticks_over_limit == 0);
    // The capacitive servo held 5 cm within ±1.5 cm, and the tool never touched the arm.
    CHECK(r.min_distance_m > 0.035);
    CHECK(r.max_distance_m < 0.065);
    CHECK(r.min_true_distance_m > 0.02);
    CHECK(r.ticks == static_cast<int>(s.trace.size()));
    CHECK(r.duration_s == s.trace.back().t_s);
    // The tool travelled at least the straight line between the first and last goals.
    const auto& goals = control_plan().subtasks[static_cast<std::size_t>(i)].gripper_W;
    CHECK(r.path_m > 0.8 * (goals.back().translation() - goals.front().translation()).norm());
  }
}

TEST_CASE("control: a run times out when its budget ends", "[control]") {
  Setup s;
  ExecutionOptions settings;
  settings.run.max_duration_s = 3;
  const SubtaskResult r = s.run(settings);
  CHECK_FALSE(r.success);
  CHECK(r.status == ExecutorStatus::Timeout);
  CHECK(r.duration_s == Approx(3));
  CHECK(s.trace.back().stopped_this_tick);
  CHECK(s.trace.back().command_norm == 0);
}

TEST_CASE("control: after a force stop the gripper backs away and then holds still", "[control]") {
  Setup s;
  ExecutionOptions settings;
  settings.faults.add({FaultKind::FtSpike, 4.0, 4.1, 40});
  settings.run.ticks_after_stop = 50;
  const SubtaskResult r = s.run(settings);
  CHECK(r.status == ExecutorStatus::ForceLimit);
  REQUIRE(s.trace.size() == static_cast<std::size_t>(r.ticks + 50));
  const auto stop_tick = static_cast<std::size_t>(r.ticks - 1);
  const TickRecord& stop = s.trace[stop_tick];
  CHECK(stop.stopped_this_tick);
  CHECK(stop.t_s == Approx(4.0));
  CHECK(stop.command_norm == 0);
  // Backing away right after the stop, in one run of ticks (2 cm at up to 2 cm/s: at least 20, at
  // most max_retreat_ticks), along the path it came (so no nearer the arm), then nothing.
  const ExecutorOptions& o = s.executor->options();
  CHECK(r.retreat_m == Approx(o.retreat_distance_m));
  std::size_t end = stop_tick + 1;
  while (end < s.trace.size() && s.trace[end].retreating) ++end;
  const std::size_t steps = end - stop_tick - 1;
  CHECK(steps >= static_cast<std::size_t>(std::lround(o.retreat_distance_m / o.retreat_speed_m_s * o.rate_hz)));
  CHECK(steps <= static_cast<std::size_t>(s.executor->max_retreat_ticks()));
  REQUIRE(end + 2 < s.trace.size());
  for (std::size_t k = stop_tick + 1; k < s.trace.size(); ++k) {
    CAPTURE(k - stop_tick);
    CHECK(s.trace[k].retreating == (k < end));
    CHECK((s.trace[k].command_norm > 0) == (k < end));
    CHECK_FALSE(s.trace[k].stopped_this_tick);
    if (k > end) CHECK(s.trace[k].p_WS == s.trace[k - 1].p_WS);  // it holds
  }
  const double moved = (s.trace.back().p_WS - stop.p_WS).norm();
  CHECK(moved == Approx(o.retreat_distance_m).margin(0.004));
  CHECK(s.trace.back().true_distance_m > stop.true_distance_m - 0.001);
  // The spike is a sensor fault: the true force stayed low.
  CHECK(r.peak_force_n > 39);
  CHECK(r.peak_true_force_n < 5);
}

TEST_CASE("control: a lost capacitive reading stops the run and the gripper backs away blind but no nearer",
          "[control]") {
  Setup s;
  ExecutionOptions settings;
  settings.faults.add({FaultKind::CapacitiveDropout, 4.0, 100, 0});
  settings.run.ticks_after_stop = 50;
  const SubtaskResult r = s.run(settings);
  CHECK(r.status == ExecutorStatus::CapacitiveLost);
  CHECK(r.retreat_m == Approx(s.executor->options().retreat_distance_m));
  const TickRecord& stop = s.trace[static_cast<std::size_t>(r.ticks - 1)];
  CHECK(stop.t_s == Approx(4.0 + 0.05 * (s.executor->options().capacitive_timeout_ticks - 1)).margin(0.06));
  double nearest = stop.true_distance_m;
  for (const TickRecord& t : s.trace)
    if (t.retreating) nearest = std::min(nearest, t.true_distance_m);
  CHECK(nearest > stop.true_distance_m - 0.001);
}

TEST_CASE("control: without retreat the arm holds still after a stop", "[control]") {
  ExecutorOptions hold;
  hold.retreat_distance_m = 0;
  Setup s;
  s.executor = std::make_unique<DressingExecutor>(control_problem().robot, hold);
  ExecutionOptions settings;
  settings.faults.add({FaultKind::FtSpike, 4.0, 4.1, 40});
  settings.run.ticks_after_stop = 20;
  const SubtaskResult r = s.run(settings);
  CHECK(r.status == ExecutorStatus::ForceLimit);
  CHECK(r.retreat_m == 0);
  REQUIRE(s.trace.size() == static_cast<std::size_t>(r.ticks + 20));
  for (std::size_t k = static_cast<std::size_t>(r.ticks); k < s.trace.size(); ++k) {
    CHECK(s.trace[k].command_norm == 0);
    CHECK(s.trace[k].p_WS == s.trace[static_cast<std::size_t>(r.ticks)].p_WS);  // it does not move
  }
}

TEST_CASE("control: the retreat ends when backing away raises the force or a reading turns bad", "[control]") {
  // A run-stop or an invalid F/T reading during the retreat ends it at once; so does a force that
  // rises by more than retreat_force_rise_n.
  for (int variant = 0; variant < 3; ++variant) {
    CAPTURE(variant);
    Setup s;
    ExecutionOptions settings;
    settings.faults.add({FaultKind::FtSpike, 4.0, 4.1, 40});
    if (variant == 0) settings.faults.add({FaultKind::EmergencyStop, 4.3, 100, 0});
    if (variant == 1) settings.faults.add({FaultKind::FtDropout, 4.3, 100, 0});
    if (variant == 2) settings.faults.add({FaultKind::FtSpike, 4.3, 100, 3});  // +3 N: raised by backing away
    settings.run.ticks_after_stop = 30;
    const SubtaskResult r = s.run(settings);
    CHECK(r.status == ExecutorStatus::ForceLimit);
    CHECK(r.retreat_m > 0);
    CHECK(r.retreat_m < s.executor->options().retreat_distance_m);
    for (const TickRecord& t : s.trace)
      if (t.t_s > 4.3 + 1e-9) CHECK_FALSE(t.retreating);
  }
}

TEST_CASE("control: a stop before the trigger leaves the run untriggered", "[control]") {
  Setup s;
  ExecutionOptions settings;
  settings.faults.add({FaultKind::EmergencyStop, 0.2});
  const SubtaskResult r = s.run(settings);
  CHECK(r.status == ExecutorStatus::EmergencyStop);
  CHECK(std::isnan(r.trigger_s));
  CHECK(r.tracking_s == 0);
  CHECK(std::isnan(r.min_distance_m));
  CHECK(r.duration_s == Approx(0.2));
}

TEST_CASE("control: a communication failure stops the run and sends the hardware to error", "[control]") {
  Setup s;
  ExecutionOptions settings;
  settings.faults.add({FaultKind::CommunicationFailure, 5.0});
  const ExecutableSubtask& p = control_plan().subtasks[0];
  s.mock.set_scenario(mock_scenario(p, 0, settings));
  s.executor->start(gripper_goals_in_base(p, s.executor->arm()), p.joint_path);
  HardwareComponent hardware(s.mock);
  const SubtaskResult r = run_subtask(hardware, *s.executor, settings.run, &s.trace, &s.mock);
  CHECK(r.status == ExecutorStatus::HardwareError);
  CHECK(s.trace.back().t_s == Approx(5.0));
  CHECK_FALSE(s.trace.back().read_ok);
  CHECK(hardware.state() == LifecycleState::Unconfigured);
  // It can be set up again.
  const SubtaskResult again = s.run(ExecutionOptions{});
  CHECK(again.success);
}

TEST_CASE("control: runs are deterministic for a seed", "[control]") {
  ExecutionOptions settings;
  settings.motion.kind = PersonMotionKind::Jerks;
  settings.faults.add({FaultKind::CapacitiveNoise, 2, 6, 0.005}).add({FaultKind::Jitter, 0, 100, 0.01});
  settings.seed = 77;
  Setup a, b, c;
  a.run(settings);
  b.run(settings);
  settings.seed = 78;
  c.run(settings);
  REQUIRE(a.trace.size() == b.trace.size());
  bool differs = a.trace.size() != c.trace.size();
  for (std::size_t k = 0; k < a.trace.size(); ++k) {
    const TickRecord &x = a.trace[k], &y = b.trace[k];
    REQUIRE(x.t_s == y.t_s);
    REQUIRE(x.p_WS == y.p_WS);
    REQUIRE(x.true_force_n == y.true_force_n);
    REQUIRE((x.capacitive_m == y.capacitive_m || (std::isnan(x.capacitive_m) && std::isnan(y.capacitive_m))));
    REQUIRE(x.command_norm == y.command_norm);
    if (!differs && k < c.trace.size()) differs = x.p_WS != c.trace[k].p_WS;
  }
  CHECK(differs);
}

TEST_CASE("control: jitter moves the ticks but keeps them in order", "[control]") {
  Setup s;
  ExecutionOptions settings;
  settings.faults.add({FaultKind::Jitter, 0, 1000, 0.02});
  const SubtaskResult r = s.run(settings);
  CHECK(r.success);
  bool off_grid = false;
  for (std::size_t k = 1; k < s.trace.size(); ++k) {
    CHECK(s.trace[k].t_s >= s.trace[k - 1].t_s);
    off_grid = off_grid || std::abs(s.trace[k].t_s - 0.05 * static_cast<double>(k)) > 1e-6;
  }
  CHECK(off_grid);
}

TEST_CASE("control: a run allocates nothing after set-up", "[control][alloc]") {
  Setup s;
  ExecutionOptions settings;
  settings.motion.kind = PersonMotionKind::Tremor;
  settings.faults.add({FaultKind::CapacitiveDropout, 3, 3.2}).add({FaultKind::MissedTicks, 5, 5.1});
  const ExecutableSubtask& p = control_plan().subtasks[0];
  s.mock.set_scenario(mock_scenario(p, 0, settings));
  s.executor->start(gripper_goals_in_base(p, s.executor->arm()), p.joint_path);
  long allocations = -1;
  SubtaskResult r;
  {
    toorad::test::AllocScope scope;
    HardwareComponent hardware(s.mock);
    r = run_subtask(hardware, *s.executor, settings.run, nullptr, &s.mock);
    allocations = scope.count();
  }
  CHECK(allocations == 0);
  CHECK(r.ticks > 100);
  CHECK(r.success);
  // A force stop and its retreat, traced. The trace's reserve before the loop counts the retreat's
  // ticks (a push beyond it would have grown the capacity), and a second run into the same trace
  // allocates nothing at all.
  std::vector<TickRecord> trace;
  ExecutionOptions spike;
  spike.faults.add({FaultKind::FtSpike, 4.0, 4.1, 40});
  RunOptions run = spike.run;
  run.ticks_after_stop = 5;
  for (int pass = 0; pass < 2; ++pass) {
    s.mock.set_scenario(mock_scenario(p, 0, spike));
    s.executor->start(gripper_goals_in_base(p, s.executor->arm()), p.joint_path);
    toorad::test::AllocScope scope;
    HardwareComponent hardware(s.mock);
    r = run_subtask(hardware, *s.executor, run, &trace, &s.mock);
    allocations = scope.count();
  }
  const double rate = s.executor->options().rate_hz;
  CHECK(trace.capacity() == static_cast<std::size_t>(std::ceil(run.max_duration_s * rate)) + 1 +
                                static_cast<std::size_t>(run.ticks_after_stop + s.executor->max_retreat_ticks()));
  CHECK(allocations == 0);
  CHECK(r.status == ExecutorStatus::ForceLimit);
  CHECK(r.retreat_m > 0);
}

TEST_CASE("control: the loop runs any hardware and without ground truth reports only what it read", "[control]") {
  Setup s;
  const SubtaskResult with_truth = s.run(ExecutionOptions{});
  const ExecutableSubtask& p = control_plan().subtasks[0];
  s.mock.set_scenario(mock_scenario(p, 0, ExecutionOptions{}));
  s.executor->start(gripper_goals_in_base(p, s.executor->arm()), p.joint_path);
  HardwareComponent hardware(s.mock);
  RunOptions run;
  run.seed = detail::subtask_stream_seed(ExecutionOptions{}.seed, 0, 101);  // execute_subtask's clock stream
  const SubtaskResult blind = run_subtask(hardware, *s.executor, run, &s.trace);
  // The same run, judged from the readings only.
  CHECK(blind.success == with_truth.success);
  CHECK(blind.ticks == with_truth.ticks);
  CHECK(blind.peak_force_n == with_truth.peak_force_n);
  CHECK(std::isnan(blind.peak_true_force_n));
  CHECK(std::isnan(blind.min_true_distance_m));
  CHECK(std::isnan(blind.path_m));
  CHECK(std::isnan(s.trace.back().true_force_n));
  CHECK(hardware.state() == LifecycleState::Unconfigured);
}

TEST_CASE("control: bad run options name their field", "[control]") {
  RunOptions o;
  o.max_duration_s = 0;
  CHECK(invalid_argument_message([&] { validate_run_options(o); }).find("RunOptions.max_duration_s = 0") !=
        std::string::npos);
  o = RunOptions{};
  o.ticks_after_stop = -2;
  CHECK(invalid_argument_message([&] { validate_run_options(o); }).find("ticks_after_stop = -2") != std::string::npos);
  Setup s;
  HardwareComponent hardware(s.mock);
  CHECK(invalid_argument_message([&] {
          run_subtask(hardware, *s.executor, RunOptions{});
        }).find("start() the executor first") != std::string::npos);
}

TEST_CASE("control: after a reset the executor resumes from the measured pose and completes", "[control]") {
  Setup s;
  ExecutionOptions settings;
  settings.faults.add({FaultKind::FtSpike, 4.0, 4.1, 40});
  const ExecutableSubtask& p = control_plan().subtasks[0];
  s.mock.set_scenario(mock_scenario(p, 0, settings));
  s.executor->start(gripper_goals_in_base(p, s.executor->arm()), p.joint_path);
  HardwareComponent hardware(s.mock);
  REQUIRE(hardware.configure() == CallbackReturn::Success);
  REQUIRE(hardware.activate() == CallbackReturn::Success);
  State state;
  Command command;
  int goal_at_stop = -1;
  bool reset_done = false;
  Vec<double, 8> q_held = Vec<double, 8>::Zero();
  bool held = false;
  for (std::int64_t k = 0; k < 2400 && s.executor->phase() != ExecutorPhase::Done; ++k) {
    const Time t{k * 50000000};
    REQUIRE(s.mock.read(t, Duration{k == 0 ? 0 : 50000000}, state) == ReturnType::Ok);
    const ExecutorTick tick = s.executor->update(t, Duration{50000000}, state, command);
    if (tick.stopped_this_tick) {
      CHECK(tick.status == ExecutorStatus::ForceLimit);
      goal_at_stop = tick.goal;
    }
    if (s.executor->phase() == ExecutorPhase::Stopped && !tick.retreating) {
      CHECK(command.arm_velocity.isZero(0));
      if (!held && t.seconds() >= 6.5) {  // the retreat long over
        q_held = state.position;
        held = true;
      }
      if (t.seconds() >= 7.0) {  // the operator resets three seconds later
        s.executor->reset();
        reset_done = true;
        CHECK(state.position == q_held);  // the arm held where its retreat ended
      }
    }
    REQUIRE(s.mock.write(t, Duration{50000000}, command) == ReturnType::Ok);
  }
  CHECK(reset_done);
  REQUIRE(goal_at_stop > 0);
  CHECK(s.executor->phase() == ExecutorPhase::Done);
  CHECK(s.executor->status() == ExecutorStatus::Completed);
}
