#pragma once
/// @file
/// Runs one subtask of a plan on the mock PR2: the control loop of ros2_control's controller
/// manager on a simulated clock (read → executor → write, at the nominal rate, with the fault
/// plan's jitter on the period), a per-tick trace, and a report that judges the run with the
/// mock's ground truth.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "toorad/control/executor.hpp"
#include "toorad/control/mock_pr2.hpp"
#include "toorad/core/check.hpp"
#include "toorad/core/random.hpp"

namespace toorad {

/// The runner's clock and budget.
struct RunOptions {
  double max_duration_s = 120;  ///< the subtask stops with Timeout after this [s]
  int ticks_after_stop = 0;     ///< keep ticking this long after a stop (to watch the hold)
  std::uint64_t seed = 1;       ///< the jitter stream

  /// @throws InvalidArgument naming the field unless 0 < max_duration_s < 1e6 and
  ///         0 ≤ ticks_after_stop ≤ 100000.
  void validate() const {
    TOORAD_CHECK(std::isfinite(max_duration_s) && max_duration_s > 0 && max_duration_s < 1e6,
                 "RunOptions.max_duration_s = ", max_duration_s, ": must be finite, > 0 and < 1e6");
    TOORAD_CHECK(ticks_after_stop >= 0 && ticks_after_stop <= 100000,
                 "RunOptions.ticks_after_stop = ", ticks_after_stop, ": must be in [0, 100000]");
  }
};

/// One tick of a run.
struct TickRecord {
  double t_s = 0;
  ExecutorPhase phase = ExecutorPhase::Idle;
  StopReason stop = StopReason::None;
  int goal = 0;
  bool read_ok = true;
  bool stale = false;
  bool stopped_this_tick = false;
  bool capacitive_valid = false;
  double capacitive_m = kNaN;  ///< reading (NaN if invalid)
  bool ft_valid = false;
  double force_n = kNaN;                         ///< |F| read (NaN if invalid)
  double true_distance_m = 0;                    ///< electrode → arm surface, ground truth
  double true_force_n = 0;                       ///< |F| on the tool, ground truth
  double command_norm = 0;                       ///< max |joint velocity| commanded [rad/s]
  Vec<double, 3> p_WS = Vec<double, 3>::Zero();  ///< electrode in W (ground truth)
};

/// The outcome of one subtask.
struct SubtaskReport {
  bool success = false;
  StopReason stop_reason = StopReason::None;
  double duration_s = 0;         ///< start → end
  double trigger_s = kNaN;       ///< when the start trigger fired (NaN if never)
  double tracking_s = 0;         ///< trigger → end
  double peak_force_n = 0;       ///< largest valid |F| read
  double peak_true_force_n = 0;  ///< largest |F| on the tool (ground truth)
  /// Longest run of consecutive ticks with the ground-truth |F| above the executor's force limit
  /// (the ticks watched after the end included).
  int max_consecutive_ticks_over_limit = 0;
  double min_distance_m = kNaN;  ///< smallest / largest valid capacitive reading while tracking
  double max_distance_m = kNaN;
  double min_true_distance_m = kNaN;  ///< electrode → arm surface while tracking (ground truth)
  int ticks = 0;
  int goals_reached = 0;
  int goal_count = 0;
  double path_m = 0;  ///< electrode path length
};

/// Runs the subtask the mock's scenario and the executor's goals describe: configures and
/// activates the mock, ticks at the executor's rate until it stops, succeeds or runs out of time,
/// then deactivates it. `trace` (if given) gets one record per tick; its capacity is reserved
/// before the loop, so the loop itself never allocates.
/// @throws InvalidArgument from RunOptions::validate, or if the executor has no goals or the mock
///         refuses to configure or activate.
inline SubtaskReport run_subtask(MockPr2& mock, DressingExecutor& executor, const RunOptions& options,
                                 std::vector<TickRecord>* trace = nullptr) {
  options.validate();
  TOORAD_CHECK(executor.phase() == ExecutorPhase::WaitingForTrigger, "run_subtask: start() the executor first");
  TOORAD_CHECK(mock.on_configure() == CallbackReturn::Success, "run_subtask: the mock did not configure (",
               to_string(mock.lifecycle()), ")");
  TOORAD_CHECK(mock.on_activate() == CallbackReturn::Success, "run_subtask: the mock did not activate");
  const double rate = executor.options().rate_hz;
  const std::int64_t nominal_ns = static_cast<std::int64_t>(std::llround(1e9 / rate));
  const std::int64_t max_ticks = static_cast<std::int64_t>(std::ceil(options.max_duration_s * rate));
  if (trace) {
    trace->clear();
    trace->reserve(static_cast<std::size_t>(max_ticks + 1 + options.ticks_after_stop));
  }
  const FaultPlan& faults = mock.scenario().faults;
  const double limit = executor.options().force_limit_n;
  Rng jitter_rng(options.seed, 3);
  SubtaskReport report;
  report.goal_count = executor.goal_count();
  State state;
  Command command;
  Time previous{0};
  int over = 0;
  bool hardware_error = false;
  std::int64_t end_tick = -1;  // the tick the subtask ended in (-1: running)
  for (std::int64_t k = 0; end_tick < 0 || k <= end_tick + options.ticks_after_stop; ++k) {
    std::int64_t t_ns = k * nominal_ns;
    const double u = jitter_rng.uniform(-1, 1);  // drawn every tick: faults never shift the stream
    if (const Fault* f = faults.active(FaultKind::Jitter, static_cast<double>(t_ns) * 1e-9))
      t_ns += static_cast<std::int64_t>(std::llround(u * f->magnitude * 1e9));
    const Time now{std::max(t_ns, previous.ns)};
    const Duration period{now.ns - previous.ns};
    previous = now;
    TickRecord record;
    record.t_s = now.seconds();
    const ReturnType read = mock.read(now, period, state);
    record.read_ok = read == ReturnType::Ok;
    ExecutorTick tick;
    if (read != ReturnType::Ok) {
      const bool was_running =
          executor.phase() == ExecutorPhase::WaitingForTrigger || executor.phase() == ExecutorPhase::Tracking;
      executor.stop(StopReason::HardwareError);
      command.arm_velocity.setZero();
      tick.phase = executor.phase();
      tick.stop = executor.stop_reason();
      tick.goal = executor.goal();
      tick.stopped_this_tick = was_running;
    } else {
      const ExecutorPhase before = executor.phase();
      tick = executor.update(now, period, state, command);
      const bool moved_on = tick.phase == ExecutorPhase::Tracking || tick.phase == ExecutorPhase::Done;
      if (before == ExecutorPhase::WaitingForTrigger && moved_on && std::isnan(report.trigger_s))
        report.trigger_s = record.t_s;
    }
    if (k == max_ticks && executor.phase() != ExecutorPhase::Done && executor.phase() != ExecutorPhase::Stopped) {
      executor.stop(StopReason::Timeout);
      command.arm_velocity.setZero();
      tick.stopped_this_tick = true;
      tick.phase = executor.phase();
      tick.stop = executor.stop_reason();
    }
    if (read != ReturnType::Ok || mock.write(now, period, command) != ReturnType::Ok) {
      hardware_error = true;
      executor.stop(StopReason::HardwareError);
    }

    const MockTruth& truth = mock.truth();
    record.phase = tick.phase;
    record.stop = tick.stop;
    record.goal = tick.goal;
    record.stale = tick.stale;
    record.stopped_this_tick = tick.stopped_this_tick;
    record.capacitive_valid = read == ReturnType::Ok && state.capacitive.valid;
    record.capacitive_m = record.capacitive_valid ? state.capacitive.distance_m : kNaN;
    record.ft_valid = read == ReturnType::Ok && state.ft.valid;
    record.force_n = record.ft_valid ? state.ft.force.norm() : kNaN;
    record.true_distance_m = truth.distance_m;
    record.true_force_n = truth.force_n;
    record.command_norm = command.arm_velocity.cwiseAbs().maxCoeff();
    record.p_WS = truth.p_WS;
    if (trace) trace->push_back(record);

    // The ticks after the end only watch the hold: they count toward the force limit, not the rest.
    over = truth.force_n > limit ? over + 1 : 0;
    report.max_consecutive_ticks_over_limit = std::max(report.max_consecutive_ticks_over_limit, over);
    if (end_tick >= 0) continue;
    ++report.ticks;
    report.duration_s = record.t_s;
    report.peak_true_force_n = std::max(report.peak_true_force_n, truth.force_n);
    if (record.ft_valid) report.peak_force_n = std::max(report.peak_force_n, record.force_n);
    if (!std::isnan(report.trigger_s)) {
      if (record.capacitive_valid) {
        report.min_distance_m = std::isnan(report.min_distance_m)
                                    ? record.capacitive_m
                                    : std::min(report.min_distance_m, record.capacitive_m);
        report.max_distance_m = std::isnan(report.max_distance_m)
                                    ? record.capacitive_m
                                    : std::max(report.max_distance_m, record.capacitive_m);
      }
      report.min_true_distance_m = std::isnan(report.min_true_distance_m)
                                       ? truth.distance_m
                                       : std::min(report.min_true_distance_m, truth.distance_m);
    }
    if (executor.phase() == ExecutorPhase::Done || executor.phase() == ExecutorPhase::Stopped) end_tick = k;
  }
  report.success = executor.phase() == ExecutorPhase::Done;
  report.stop_reason = executor.stop_reason();
  report.goals_reached = executor.goal() + (report.success ? 1 : 0);
  report.tracking_s = std::isnan(report.trigger_s) ? 0 : report.duration_s - report.trigger_s;
  report.path_m = mock.truth().path_travelled_m;
  if (hardware_error) {
    mock.on_error();  // as ros2_control does after a read/write Error
  } else {
    mock.on_deactivate();
  }
  return report;
}

}  // namespace toorad
