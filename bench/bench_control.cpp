// Execution benchmarks: whole subtasks of the 50th-percentile fast plan on the mock PR2 (still and
// trembling person; and still with the sleeve's cloth in the loop, with its real-time factor), one
// control tick each counted as an item; the executor's tick on its own.
// Run:
//   build/release/bench/bench_control --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include <toorad/cloth/sleeve_outcome.hpp>
#include <toorad/control/dressing_run.hpp>
#include <toorad/control/executor.hpp>
#include <toorad/control/hardware_interface.hpp>
#include <toorad/control/mock_robot.hpp>
#include <toorad/control/mock_sleeve.hpp>
#include <toorad/control/person_motion.hpp>
#include <toorad/control/plan_execution.hpp>
#include <toorad/core/types.hpp>
#include <toorad/dressing/executable_plan.hpp>
#include <toorad/dressing/planner_problem.hpp>
#include <toorad/dressing/sleeve_labeller.hpp>
#include <toorad/io/plan_json.hpp>
#include <toorad/io/profile_json.hpp>

#ifndef TOORAD_TEST_DATA_DIR
#error "TOORAD_TEST_DATA_DIR must name tests/data"
#endif

namespace {

toorad::MockRobotOptions mock_options(bool cloth) {
  toorad::MockRobotOptions options;
  if (cloth) options.sleeve = toorad::MockSleeveOptions{};
  return options;
}

struct Rig {
  explicit Rig(bool cloth = false) : mock(problem.robot, problem.human, problem.wheelchair, mock_options(cloth)) {}
  toorad::ExecutablePlan plan = toorad::load_plan(TOORAD_TEST_DATA_DIR "/plan-50th-percentile-fast.json");
  toorad::PlannerProblem problem = toorad::planner_problem(toorad::default_profile());
  toorad::MockRobot mock;
  std::unique_ptr<toorad::DressingExecutor> executor = std::make_unique<toorad::DressingExecutor>(problem.robot);
};

void run_subtasks(benchmark::State& state, toorad::PersonMotionKind motion, bool cloth = false) {
  Rig rig(cloth);
  toorad::ExecutionOptions settings;
  settings.motion.kind = motion;
  std::int64_t ticks = 0, runs = 0;
  double simulated = 0;
  for (auto _ : state) {
    const int i = static_cast<int>(runs++ % static_cast<std::int64_t>(rig.plan.subtasks.size()));
    const toorad::SubtaskResult r =
        toorad::execute_subtask(rig.mock, *rig.executor, rig.plan.subtasks[static_cast<std::size_t>(i)], i, settings);
    if (!r.success) state.SkipWithError("a subtask did not complete");
    const toorad::MockSleeve* sleeve = rig.mock.sleeve();
    if (sleeve != nullptr && sleeve->verdict().outcome != toorad::SleeveOutcome::Success)
      state.SkipWithError("a sleeve did not go on");
    ticks += r.ticks;
    simulated += r.duration_s;
  }
  state.SetItemsProcessed(ticks);
  state.counters["simulated_s_per_run"] = simulated / static_cast<double>(runs);
  // Simulated seconds per second of wall time: > 1 is faster than real time.
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

void BM_SubtaskStill(benchmark::State& state) { run_subtasks(state, toorad::PersonMotionKind::Still); }
BENCHMARK(BM_SubtaskStill)->Unit(benchmark::kMillisecond);

void BM_SubtaskTremor(benchmark::State& state) { run_subtasks(state, toorad::PersonMotionKind::Tremor); }
BENCHMARK(BM_SubtaskTremor)->Unit(benchmark::kMillisecond);

// With the cloth: every cloth frame (60 per simulated second, 15 substeps of 1,150 particles) and
// the settling before the subtask (1 s of cloth) are in the time.
void BM_SubtaskStillCloth(benchmark::State& state) { run_subtasks(state, toorad::PersonMotionKind::Still, true); }
BENCHMARK(BM_SubtaskStillCloth)->Unit(benchmark::kMillisecond);

// One executor tick while tracking (supervisor, PD step, IK at five upper-arm rolls), on a fixed
// hardware state in the middle of the plan's first subtask.
void BM_ExecutorTick(benchmark::State& state) {
  Rig rig;
  const toorad::ExecutableSubtask& p = rig.plan.subtasks[0];
  rig.executor->start(toorad::gripper_goals_in_base(p, rig.executor->arm()), p.joint_path);
  toorad::State s;
  s.position[0] = p.robot[3];
  s.position.tail<7>() = p.joint_path[10];
  s.velocity.setZero();
  s.capacitive.distance_m = 0.05;
  s.capacitive.valid = true;
  s.ft.force = toorad::Vec<double, 3>(0, 0, 1);
  s.ft.torque.setZero();
  s.ft.valid = true;
  toorad::Command command;
  std::int64_t t = 0;
  for (auto _ : state) {
    t += 50000000;
    s.stamp = s.capacitive.stamp = s.ft.stamp = toorad::Time{t};
    ++s.sequence;
    const toorad::ExecutorTick tick = rig.executor->update(s.stamp, toorad::Duration{50000000}, s, command);
    benchmark::DoNotOptimize(command.arm_velocity.data());
    if (tick.phase != toorad::ExecutorPhase::Tracking) state.SkipWithError("the executor left tracking");
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ExecutorTick);

}  // namespace
